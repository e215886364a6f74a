// Constrained minimal-norm steps: feasibility, the Euclidean formula, the smoothness norm.
#include "ricciquad/seamless/min_norm_step.h"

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

Eigen::VectorXd min_norm_step(const Eigen::SparseMatrix<double>& M, const Eigen::VectorXd& g,
                              const Eigen::SparseMatrix<double>& J, const Eigen::VectorXd& F) {
  MinNormSolver solver;
  solver.factorize(M, J);
  return solver.solve(g, F);
}

TEST(MinNormStep, IdentityNormGivesThePseudoinverseStep) {
  const Eigen::SparseMatrix<double> J = random_sparse(6, 20, 4);
  Eigen::SparseMatrix<double> I(20, 20);
  I.setIdentity();
  const Eigen::VectorXd F = Eigen::VectorXd::LinSpaced(6, -1.0, 2.0);
  const Eigen::VectorXd d = min_norm_step(I, Eigen::VectorXd::Zero(20), J, F);
  const Eigen::MatrixXd Jd = Eigen::MatrixXd(J);
  const Eigen::VectorXd expected = -Jd.transpose() * (Jd * Jd.transpose()).ldlt().solve(F);
  EXPECT_LT((d - expected).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(MinNormStep, SolvesTheLinearizedConstraintsWithAGradient) {
  const TriangleArrays g = grid_rectangle(5, 5, 1.0, 1.0);
  const Mesh mesh(static_cast<int>(g.V.rows()), g.F);
  const Eigen::SparseMatrix<double> D = corner_angle_jacobian(mesh, edge_lengths(mesh, g.V));
  const Eigen::SparseMatrix<double> M = angle_change_norm(D, Eigen::VectorXd::Ones(mesh.nCorners()), 1e-3);
  const Eigen::SparseMatrix<double> J = random_sparse(10, mesh.nEdges(), 3);
  const Eigen::VectorXd F = Eigen::VectorXd::Ones(10), grad = Eigen::VectorXd::LinSpaced(mesh.nEdges(), -1, 1);
  const Eigen::VectorXd d = min_norm_step(M, grad, J, F);
  EXPECT_LT((J * d + F).cwiseAbs().maxCoeff(), 1e-10);
  // Optimality: M·d + g lies in the row space of J, i.e. is orthogonal to J's null space.
  const Eigen::MatrixXd Jd = Eigen::MatrixXd(J);
  const Eigen::VectorXd r = M * d + grad;
  const Eigen::VectorXd projected = r - Jd.transpose() * (Jd * Jd.transpose()).ldlt().solve(Jd * r);
  EXPECT_LT(projected.cwiseAbs().maxCoeff(), 1e-9);
}

TEST(MinNormStep, NormMeasuresWeightedAngleChange) {
  const TriangleArrays g = grid_rectangle(3, 2, 1.0, 1.0);
  const Mesh mesh(static_cast<int>(g.V.rows()), g.F);
  const Eigen::SparseMatrix<double> D = corner_angle_jacobian(mesh, edge_lengths(mesh, g.V));
  const Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(mesh.nCorners(), 1.0, 3.0);
  const Eigen::SparseMatrix<double> M = angle_change_norm(D, w, 0.25);
  // A uniform scaling changes no angle: only the identity term sees it.
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(mesh.nEdges());
  EXPECT_NEAR(ones.dot(M * ones), 0.25 * mesh.nEdges(), 1e-12);
  const Eigen::VectorXd d = Eigen::VectorXd::LinSpaced(mesh.nEdges(), -0.5, 0.7);
  const Eigen::VectorXd change = D * d;
  EXPECT_NEAR(d.dot(M * d), change.dot(w.asDiagonal() * change) + 0.25 * d.squaredNorm(), 1e-12);
}

TEST(MinNormStep, RefactorizingWithNewValuesReusesThePattern) {
  const Eigen::SparseMatrix<double> J = random_sparse(6, 20, 4);
  Eigen::SparseMatrix<double> I(20, 20);
  I.setIdentity();
  const Eigen::VectorXd F = Eigen::VectorXd::LinSpaced(6, 0.5, 1.5);
  MinNormSolver solver;
  solver.factorize(I, J);
  solver.factorize(2.0 * I, 3.0 * J);
  const Eigen::VectorXd d = solver.solve(Eigen::VectorXd::Zero(20), F);
  EXPECT_LT((3.0 * J * d + F).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((d - min_norm_step(I, Eigen::VectorXd::Zero(20), J, F) / 3.0).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(MinNormStep, DenseRowsByWoodburyGiveTheSameStep) {
  // Trailing rows touching every unknown (like holonomy loops) eliminated separately must not
  // change the step.
  const TriangleArrays g = grid_rectangle(5, 5, 1.0, 1.0);
  const Mesh mesh(static_cast<int>(g.V.rows()), g.F);
  const Eigen::SparseMatrix<double> D = corner_angle_jacobian(mesh, edge_lengths(mesh, g.V));
  const Eigen::SparseMatrix<double> M = angle_change_norm(D, Eigen::VectorXd::Ones(mesh.nCorners()), 1e-2);
  Eigen::MatrixXd Jd = Eigen::MatrixXd(random_sparse(12, mesh.nEdges(), 3));
  Jd.bottomRows(2) = Eigen::MatrixXd::Random(2, mesh.nEdges());
  const Eigen::SparseMatrix<double> J = Jd.sparseView();
  const Eigen::VectorXd F = Eigen::VectorXd::LinSpaced(12, -0.3, 0.4), grad = Eigen::VectorXd::LinSpaced(mesh.nEdges(), 1, -1);
  MinNormSolver split;
  split.factorize(M, J, 2);
  const Eigen::VectorXd d = split.solve(grad, F);
  EXPECT_LT((d - min_norm_step(M, grad, J, F)).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((J * d + F).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_THROW(split.factorize(M, J, 13), InputError);
}

TEST(MinNormStep, DependentConstraintsAreRefused) {
  Eigen::SparseMatrix<double> J = random_sparse(3, 8, 2);
  Eigen::SparseMatrix<double> I(8, 8);
  I.setIdentity();
  Eigen::MatrixXd Jd = Eigen::MatrixXd(J);
  Jd.row(2) = Jd.row(0);
  J = Jd.sparseView();
  EXPECT_THROW(min_norm_step(I, Eigen::VectorXd::Zero(8), J, Eigen::Vector3d(1, 0, 2)), std::exception);
}

}  // namespace
}  // namespace rq
