// Angles from lengths: exact values, extended angles on degenerate triangles, flat grids.
#include "ricciquad/mesh/intrinsic_geometry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ricciquad/mesh/generators.h"

namespace rq {
namespace {

TEST(IntrinsicGeometry, RightTriangleAngles) {
  EXPECT_NEAR(triangle_angle(5, 3, 4), M_PI / 2, 1e-15);
  EXPECT_NEAR(triangle_angle(3, 4, 5), std::asin(0.6), 1e-15);
  EXPECT_NEAR(triangle_cotan(5, 3, 4), 0.0, 1e-15);
  EXPECT_NEAR(triangle_cotan(3, 4, 5), 4.0 / 3.0, 1e-14);
}

TEST(IntrinsicGeometry, DegenerateTrianglesGetExtendedAngles) {
  EXPECT_EQ(triangle_angle(3, 1, 1), M_PI);
  EXPECT_EQ(triangle_angle(1, 3, 1), 0.0);
  EXPECT_EQ(triangle_cotan(3, 1, 1), 0.0);
  EXPECT_NEAR(triangle_angle(2, 1, 1), M_PI, 1e-15);
  EXPECT_FALSE(std::isnan(triangle_angle(1e-300, 1, 1)));
}

TEST(IntrinsicGeometry, FlatGridAngleSums) {
  const TriangleArrays g = grid_rectangle(4, 3, 2.0, 1.5);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  const VertexData<double> sums = angle_sums(m, corner_angles(m, edge_lengths(m, g.V)));
  int corners = 0;
  for (int v = 0; v < m.nVertices(); ++v) {
    const double s = sums[v];
    if (std::abs(s - M_PI / 2) < 1e-12) ++corners;
    else if (m.isBoundary(Vertex{v})) EXPECT_NEAR(s, M_PI, 1e-12);
    else EXPECT_NEAR(s, 2 * M_PI, 1e-12);
  }
  EXPECT_EQ(corners, 4);
}

}  // namespace
}  // namespace rq
