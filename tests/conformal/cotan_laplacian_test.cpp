// Cotan Laplacian: fixed pattern layout, analytic weights, and that it is the Jacobian of −Θ(u).
#include "ricciquad/conformal/cotan_laplacian.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "ricciquad/conformal/conformal_lengths.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {
namespace {

/// The full symmetric matrix of `values` on `p`.
Eigen::MatrixXd dense(const LaplacianPattern& p, const std::vector<double>& values) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(p.size, p.size);
  for (int j = 0; j < p.size; ++j)
    for (int s = p.column_start[j]; s < p.column_start[j + 1]; ++s) {
      A(p.row_index[s], j) += values[s];
      if (p.row_index[s] != j) A(j, p.row_index[s]) += values[s];
    }
  return A;
}

TEST(CotanLaplacian, PatternIsSortedLowerTriangleWithDiagonalFirst) {
  const TriangleArrays g = torus(6, 5, 2.0, 0.7);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  const LaplacianPattern p = laplacian_pattern(m, {4});
  EXPECT_EQ(p.nonzeros(), m.nVertices() + m.nEdges() - m.degree(Vertex{4}));
  for (int j = 0; j < p.size; ++j) {
    EXPECT_EQ(p.diagonal_slot[j], p.column_start[j]);
    EXPECT_EQ(p.row_index[p.column_start[j]], j);
    for (int s = p.column_start[j] + 1; s < p.column_start[j + 1]; ++s) EXPECT_LT(p.row_index[s - 1], p.row_index[s]);
  }
  for (int e = 0; e < m.nEdges(); ++e) {
    const Halfedge h = m.halfedge(Edge{e});
    const int a = m.tail(h).idx, b = m.head(h).idx;
    if (a == 4 || b == 4) {
      EXPECT_EQ(p.edge_slot[e], -1);
      continue;
    }
    const int s = p.edge_slot[e], lo = std::min(a, b);
    EXPECT_EQ(p.row_index[s], std::max(a, b));
    EXPECT_TRUE(s >= p.column_start[lo] && s < p.column_start[lo + 1]);
  }
}

TEST(CotanLaplacian, RightTriangleWeights) {
  // Legs 3 (0→1) and 4 (0→2), right angle at vertex 0: the angle at 1 has cot 3/4, at 2 cot 4/3.
  Eigen::MatrixXd V(3, 3);
  V << 0, 0, 0, 3, 0, 0, 0, 4, 0;
  Eigen::MatrixXi F(1, 3);
  F << 0, 1, 2;
  const Mesh m(3, F);
  const LaplacianPattern p = laplacian_pattern(m, {});
  std::vector<double> values;
  assemble_cotan_laplacian(m, p, corner_cotans(m, edge_lengths(m, V)), values);
  const Eigen::MatrixXd L = dense(p, values);
  EXPECT_NEAR(L(1, 2), 0.0, 1e-15);            // opposite the right angle
  EXPECT_NEAR(L(0, 1), -0.5 * 4.0 / 3.0, 1e-14);   // opposite vertex 2, cot = 4/3
  EXPECT_NEAR(L(0, 2), -0.5 * 3.0 / 4.0, 1e-14);   // opposite vertex 1, cot = 3/4
  EXPECT_NEAR(L.rowwise().sum().norm(), 0.0, 1e-14);
}

TEST(CotanLaplacian, IsTheJacobianOfMinusAngleSums) {
  const TriangleArrays g = cube_surface(3, true);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  const EdgeData<double> l0 = edge_lengths(m, g.V);
  Eigen::VectorXd u = 0.1 * Eigen::VectorXd::Random(m.nVertices());
  const LaplacianPattern p = laplacian_pattern(m, {});
  std::vector<double> values;
  assemble_cotan_laplacian(m, p, corner_cotans(m, conformal_lengths(m, l0, u)), values);
  const Eigen::MatrixXd L = dense(p, values);
  const double h = 1e-6;
  for (int j : {0, 7, 20}) {
    Eigen::VectorXd up = u, down = u;
    up[j] += h;
    down[j] -= h;
    const VertexData<double> sp = angle_sums(m, corner_angles(m, conformal_lengths(m, l0, up)));
    const VertexData<double> sd = angle_sums(m, corner_angles(m, conformal_lengths(m, l0, down)));
    for (int i = 0; i < m.nVertices(); ++i) EXPECT_NEAR(-(sp[i] - sd[i]) / (2 * h), L(i, j), 1e-7) << i << "," << j;
  }
}

TEST(CotanLaplacian, PinnedVerticesKeepOnlyAUnitDiagonal) {
  const TriangleArrays g = torus(5, 4, 2.0, 0.7);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  const LaplacianPattern free = laplacian_pattern(m, {}), pinned = laplacian_pattern(m, {0});
  const CornerData<double> cot = corner_cotans(m, edge_lengths(m, g.V));
  std::vector<double> a, b;
  assemble_cotan_laplacian(m, free, cot, a);
  assemble_cotan_laplacian(m, pinned, cot, b);
  const Eigen::MatrixXd A = dense(free, a), B = dense(pinned, b);
  EXPECT_EQ(B(0, 0), 1.0);
  EXPECT_EQ(B.row(0).tail(m.nVertices() - 1).norm(), 0.0);
  EXPECT_NEAR((A.bottomRightCorner(m.nVertices() - 1, m.nVertices() - 1) -
               B.bottomRightCorner(m.nVertices() - 1, m.nVertices() - 1)).norm(), 0.0, 1e-13);
}

}  // namespace
}  // namespace rq
