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

TEST(SurfacePoint, OnTheBoundaryOnlyOnBoundaryEdgesAndVertices) {
  // Two triangles (0,1,2) and (0,2,3) of the unit square: the diagonal 0–2 is their only
  // interior edge, and every vertex is on the boundary.
  const Mesh mesh(4, (Eigen::MatrixXi(2, 3) << 0, 1, 2, 0, 2, 3).finished());
  const Eigen::Vector3i corners(0, 1, 2);
  EXPECT_FALSE(on_mesh_boundary(mesh, face_point(0, corners, Eigen::Vector3d(0.2, 0.3, 0.5))));   // inside
  EXPECT_FALSE(on_mesh_boundary(mesh, face_point(0, corners, Eigen::Vector3d(0.5, 0, 0.5))));     // on the diagonal
  EXPECT_TRUE(on_mesh_boundary(mesh, face_point(0, corners, Eigen::Vector3d(0.5, 0.5, 0))));      // on edge 0–1
  EXPECT_TRUE(on_mesh_boundary(mesh, face_point(0, corners, Eigen::Vector3d(0, 0.5, 0.5))));      // on edge 1–2
  EXPECT_TRUE(on_mesh_boundary(mesh, face_point(0, corners, Eigen::Vector3d(0, 0, 1))));          // at vertex 2
  EXPECT_TRUE(on_mesh_boundary(mesh, vertex_point(3)));
}

}  // namespace
}  // namespace rq
