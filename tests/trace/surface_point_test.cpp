// Tests of surface points and barycentric coordinates.
#include "ricciquad/trace/surface_point.h"

#include <gtest/gtest.h>

namespace rq {
namespace {

TEST(SurfacePoint, BarycentricReproducesThePoint) {
  const Eigen::Vector2d a(0, 0), b(2, 0), c(0, 1), p(0.5, 0.25);
  const Eigen::Vector3d w = barycentric(a, b, c, p);
  EXPECT_NEAR(w.sum(), 1.0, 1e-15);
  EXPECT_LT(((w[0] * a + w[1] * b + w[2] * c) - p).norm(), 1e-15);
  EXPECT_NEAR(barycentric(a, b, c, b)[1], 1.0, 1e-15);
}

TEST(SurfacePoint, PositionOfVertexAndFacePoints) {
  Eigen::MatrixXd V(3, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 1;
  EXPECT_EQ(surface_position(vertex_point(2), V), Eigen::Vector3d(0, 1, 1));
  const SurfacePoint p = face_point(0, Eigen::Vector3i(0, 1, 2), Eigen::Vector3d(0.5, 0.25, 0.25));
  EXPECT_LT((surface_position(p, V) - Eigen::Vector3d(0.25, 0.25, 0.25)).norm(), 1e-15);
  EXPECT_EQ(p.vertex, -1);
}

}  // namespace
}  // namespace rq
