// Both factorization backends solve the gauge-fixed cotan Laplacian and detect indefiniteness.
#include "ricciquad/conformal/sparse_cholesky.h"

#include <gtest/gtest.h>

#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {
namespace {

/// y = A·x for the symmetric matrix with lower-triangle `values` on `p`.
Eigen::VectorXd multiply(const LaplacianPattern& p, const std::vector<double>& values, const Eigen::VectorXd& x) {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(x.size());
  for (int j = 0; j < p.size; ++j)
    for (int s = p.column_start[j]; s < p.column_start[j + 1]; ++s) {
      const int i = p.row_index[s];
      y[i] += values[s] * x[j];
      if (i != j) y[j] += values[s] * x[i];
    }
  return y;
}

class SparseCholeskyTest : public ::testing::TestWithParam<LinearSolver> {};

TEST_P(SparseCholeskyTest, SolvesTheGaugeFixedLaplacianRepeatedly) {
  const TriangleArrays g = cube_surface(6, true);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  const LaplacianPattern p = laplacian_pattern(m, {0});
  SparseCholesky solver(p, GetParam());
  EXPECT_EQ(solver.backend(), GetParam());
  std::vector<double> values;
  for (double scale : {1.0, 2.5}) {   // a second numeric factorization on the same analysis
    assemble_cotan_laplacian(m, p, corner_cotans(m, edge_lengths(m, scale * g.V)), values);
    for (double& v : values) v *= scale;
    ASSERT_TRUE(solver.factorize(values));
    const Eigen::VectorXd b = Eigen::VectorXd::Random(m.nVertices());
    const Eigen::VectorXd x = solver.solve(b);
    EXPECT_LT((multiply(p, values, x) - b).norm(), 1e-10 * b.norm());
  }
}

TEST_P(SparseCholeskyTest, ReportsTheRowOfAZeroPivot) {
  const TriangleArrays g = torus(6, 5, 2.0, 0.7);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  const LaplacianPattern p = laplacian_pattern(m, {});   // no gauge: constants are in the kernel
  SparseCholesky solver(p, GetParam());
  std::vector<double> values;
  assemble_cotan_laplacian(m, p, corner_cotans(m, edge_lengths(m, g.V)), values);
  for (double& v : values) v = -v;   // negative definite on the complement of constants
  EXPECT_FALSE(solver.factorize(values));
  EXPECT_GE(solver.failed_row(), 0);
  EXPECT_LT(solver.failed_row(), m.nVertices());
}

INSTANTIATE_TEST_SUITE_P(Backends, SparseCholeskyTest,
                         ::testing::Values(LinearSolver::Cholmod, LinearSolver::SimplicialLDLT));

TEST(SparseCholesky, AutoPicksBySize) {
  const TriangleArrays g = torus(6, 5, 2.0, 0.7);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  const SparseCholesky solver(laplacian_pattern(m, {0}), LinearSolver::Auto);
  EXPECT_EQ(solver.backend(), m.nVertices() < auto_solver_threshold ? LinearSolver::SimplicialLDLT : LinearSolver::Cholmod);
}

}  // namespace
}  // namespace rq
