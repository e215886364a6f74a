// Minimal-norm steps in a diagonal norm: the pseudoinverse formula, feasibility and optimality,
// the Jacobi diagonal of the angle-change norm, dense rows by their Schur complement.
#include "ricciquad/seamless/vertex_space_step.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"
#include "ricciquad/seamless/angle_jacobian.h"

namespace rq {
namespace {

Eigen::SparseMatrix<double> random_sparse(int rows, int cols, int per_row) {
  std::vector<Eigen::Triplet<double>> t;
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < per_row; ++k) t.emplace_back(r, (r * 7 + k * 13) % cols, 1.0 + 0.1 * ((r + 3 * k) % 5));
  Eigen::SparseMatrix<double> m(rows, cols);
  m.setFromTriplets(t.begin(), t.end());
  return m;
}

/// The step of the dense KKT system [M Jᵀ; J 0]·(d, μ) = (−g, −F).
Eigen::VectorXd dense_kkt_step(const Eigen::VectorXd& m, const Eigen::VectorXd& g, const Eigen::MatrixXd& J,
                               const Eigen::VectorXd& F) {
  const Eigen::Index n = m.size(), r = J.rows();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + r, n + r);
  K.topLeftCorner(n, n) = m.asDiagonal();
  K.topRightCorner(n, r) = J.transpose();
  K.bottomLeftCorner(r, n) = J;
  Eigen::VectorXd rhs(n + r);
  rhs << -g, -F;
  return K.fullPivLu().solve(rhs).head(n);
}

TEST(VertexSpaceStep, IdentityNormGivesThePseudoinverseStep) {
  const Eigen::SparseMatrix<double> J = random_sparse(6, 20, 4);
  const Eigen::VectorXd F = Eigen::VectorXd::LinSpaced(6, -1.0, 2.0);
  VertexSpaceSolver solver;
  solver.factorize(Eigen::VectorXd::Ones(20), J);
  const Eigen::VectorXd d = solver.solve(Eigen::VectorXd::Zero(20), F);
  const Eigen::MatrixXd Jd = Eigen::MatrixXd(J);
  const Eigen::VectorXd expected = -Jd.transpose() * (Jd * Jd.transpose()).ldlt().solve(F);
  EXPECT_LT((d - expected).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(VertexSpaceStep, MatchesTheKktStepWithAGradientAndDenseRows) {
  // Trailing rows touching every unknown (like holonomy loops) go through the Schur complement.
  const TriangleArrays g = grid_rectangle(5, 5, 1.0, 1.0);
  const Mesh mesh(static_cast<int>(g.V.rows()), g.F);
  const Eigen::SparseMatrix<double> D = corner_angle_jacobian(mesh, edge_lengths(mesh, g.V));
  const Eigen::VectorXd m = diagonal_angle_change_norm(D, Eigen::VectorXd::LinSpaced(mesh.nCorners(), 1, 4), 1e-2);
  Eigen::MatrixXd Jd = Eigen::MatrixXd(random_sparse(12, mesh.nEdges(), 3));
  Jd.bottomRows(2) = Eigen::MatrixXd::Random(2, mesh.nEdges());
  const Eigen::SparseMatrix<double> J = Jd.sparseView();
  const Eigen::VectorXd F = Eigen::VectorXd::LinSpaced(12, -0.3, 0.4);
  const Eigen::VectorXd grad = Eigen::VectorXd::LinSpaced(mesh.nEdges(), 1, -1);
  for (int dense : {0, 2}) {
    VertexSpaceSolver solver;
    solver.factorize(m, J, dense);
    const Eigen::VectorXd d = solver.solve(grad, F);
    EXPECT_LT((J * d + F).cwiseAbs().maxCoeff(), 1e-10) << dense;
    EXPECT_LT((d - dense_kkt_step(m, grad, Jd, F)).cwiseAbs().maxCoeff(), 1e-9) << dense;
  }
}

TEST(VertexSpaceStep, DiagonalNormIsTheDiagonalOfTheAngleChangeNorm) {
  const TriangleArrays g = grid_rectangle(3, 2, 1.0, 1.0);
  const Mesh mesh(static_cast<int>(g.V.rows()), g.F);
  const Eigen::SparseMatrix<double> D = corner_angle_jacobian(mesh, edge_lengths(mesh, g.V));
  const Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(mesh.nCorners(), 1.0, 3.0);
  const Eigen::MatrixXd full = Eigen::MatrixXd(D).transpose() * w.asDiagonal() * Eigen::MatrixXd(D);
  const Eigen::VectorXd m = diagonal_angle_change_norm(D, w, 0.25);
  for (int e = 0; e < mesh.nEdges(); ++e) EXPECT_NEAR(m[e], full(e, e) + 0.25, 1e-12) << e;
}

TEST(VertexSpaceStep, RefactorizingWithNewValuesReusesThePattern) {
  const Eigen::SparseMatrix<double> J = random_sparse(6, 20, 4);
  const Eigen::VectorXd F = Eigen::VectorXd::LinSpaced(6, 0.5, 1.5);
  VertexSpaceSolver solver;
  solver.factorize(Eigen::VectorXd::Ones(20), J);
  solver.factorize(Eigen::VectorXd::Constant(20, 2.0), 3.0 * J);
  const Eigen::VectorXd d = solver.solve(Eigen::VectorXd::Zero(20), F);
  EXPECT_LT((3.0 * J * d + F).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((d - dense_kkt_step(Eigen::VectorXd::Ones(20), Eigen::VectorXd::Zero(20), Eigen::MatrixXd(J), F) / 3.0)
                .cwiseAbs()
                .maxCoeff(),
            1e-12);
}

TEST(VertexSpaceStep, BadArgumentsAndDependentConstraintsAreRefused) {
  Eigen::SparseMatrix<double> J = random_sparse(3, 8, 2);
  VertexSpaceSolver solver;
  EXPECT_THROW(solver.factorize(Eigen::VectorXd::Ones(8), J, 4), InputError);
  EXPECT_THROW(solver.factorize(Eigen::VectorXd::Zero(8), J), InputError);
  EXPECT_THROW(solver.factorize(Eigen::VectorXd::Ones(7), J), InputError);
  Eigen::MatrixXd Jd = Eigen::MatrixXd(J);
  Jd.row(2) = Jd.row(0);
  J = Jd.sparseView();
  EXPECT_THROW(
      {
        solver.factorize(Eigen::VectorXd::Ones(8), J);
        solver.solve(Eigen::VectorXd::Zero(8), Eigen::Vector3d(1, 0, 2));
      },
      NumericalError);
}

TEST(VertexSpaceStep, DenseRowsImpliedByTheOthersAreFound) {
  // Over 4 edges: one sparse row e0 + e1, dense rows e2, e0 + e1 + e2 (the sum of the two rows
  // before it) and e3. Only the middle dense row is dependent; a full-rank system has none.
  Eigen::SparseMatrix<double> J(4, 4);
  std::vector<Eigen::Triplet<double>> t{{0, 0, 1}, {0, 1, 1}, {1, 2, 1}, {2, 0, 1}, {2, 1, 1}, {2, 2, 1}, {3, 3, 1}};
  J.setFromTriplets(t.begin(), t.end());
  VertexSpaceSolver solver;
  solver.factorize(Eigen::VectorXd::Constant(4, 2.0), J, 3);
  const std::vector<int> dependent = solver.dependent_dense_rows();
  ASSERT_EQ(dependent.size(), 1u);
  EXPECT_TRUE(dependent[0] == 0 || dependent[0] == 1);   // e2 or the sum: either one is implied by the rest
  Eigen::SparseMatrix<double> independent(3, 4);
  std::vector<Eigen::Triplet<double>> u{{0, 0, 1}, {0, 1, 1}, {1, 2, 1}, {2, 3, 1}};
  independent.setFromTriplets(u.begin(), u.end());
  VertexSpaceSolver full;
  full.factorize(Eigen::VectorXd::Constant(4, 2.0), independent, 2);
  EXPECT_TRUE(full.dependent_dense_rows().empty());
}

}  // namespace
}  // namespace rq
