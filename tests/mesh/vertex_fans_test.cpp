// Fans per vertex: one on manifold meshes (with or without boundary), two at a bow-tie.
#include "ricciquad/mesh/vertex_fans.h"

#include <gtest/gtest.h>

#include "ricciquad/mesh/generators.h"

namespace rq {
namespace {

TEST(VertexFans, ManifoldMeshesHaveOneFanPerVertex) {
  for (const TriangleArrays& m : {grid_rectangle(3, 2, 1.0, 1.0), cube_surface(2, false)}) {
    const int n = static_cast<int>(m.V.rows());
    const std::vector<int> fans = vertex_fan_counts(m.F, group_halfedges_by_edge(m.F, n), n);
    for (int v = 0; v < n; ++v) EXPECT_EQ(fans[v], 1) << "vertex " << v;
  }
}

TEST(VertexFans, BowTieVertexHasTwoFansAndUnusedVertexNone) {
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 0, 3, 4;   // two triangles touching at vertex 0 only; vertex 5 unused
  const std::vector<int> fans = vertex_fan_counts(F, group_halfedges_by_edge(F, 6), 6);
  EXPECT_EQ(fans, (std::vector<int>{2, 1, 1, 1, 1, 0}));
}

TEST(VertexFans, InconsistentOrientationStillOneFan) {
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 0, 1, 3;   // both traverse edge 0→1: orientation differs but the fan is one
  const std::vector<int> fans = vertex_fan_counts(F, group_halfedges_by_edge(F, 4), 4);
  EXPECT_EQ(fans, (std::vector<int>{1, 1, 1, 1}));
}

}  // namespace
}  // namespace rq
