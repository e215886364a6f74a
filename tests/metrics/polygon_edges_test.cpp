#include "ricciquad/metrics/polygon_edges.h"

#include <gtest/gtest.h>

#include "quad_fixtures.h"
#include "ricciquad/metrics/quad_generators.h"

namespace rq {
namespace {

TEST(PolygonEdges, GridEdgesAreGroupedWithTheirMultiplicity) {
  const QuadArrays m = quad_grid(2, 2);
  const EdgeGroups groups = group_polygon_edges(m.Q);
  ASSERT_EQ(groups.size(), 12);
  int single = 0, pairs = 0;
  for (int g = 0; g < groups.size(); ++g) {
    (groups.count(g) == 1 ? single : pairs) += 1;
    const int h = groups.halfedge(g, 0);
    for (int i = 1; i < groups.count(g); ++i) {
      const int k = groups.halfedge(g, i);
      EXPECT_LT(h, k);
      // Both halfedges join the same two vertices, in opposite directions in a consistent grid.
      EXPECT_EQ(polygon_halfedge_tail(m.Q, h), polygon_halfedge_head(m.Q, k));
      EXPECT_EQ(polygon_halfedge_head(m.Q, h), polygon_halfedge_tail(m.Q, k));
    }
  }
  EXPECT_EQ(single, 8);
  EXPECT_EQ(pairs, 4);
}

TEST(PolygonEdges, HalfedgesOfARepeatedCornerAreLeftOut) {
  Eigen::MatrixXi F(1, 4);
  F << 0, 1, 2, 2;
  const EdgeGroups groups = group_polygon_edges(F);
  EXPECT_EQ(groups.size(), 3);
  EXPECT_EQ(static_cast<int>(groups.halfedges.size()), 3);
  EXPECT_EQ(polygon_halfedge_tail(F, 3), 2);
  EXPECT_EQ(polygon_halfedge_head(F, 3), 0);
}

TEST(PolygonEdges, TrianglesWorkToo) {
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 2, 1, 3;
  const EdgeGroups groups = group_polygon_edges(F);
  EXPECT_EQ(groups.size(), 5);
  EXPECT_EQ(group_polygon_edges(Eigen::MatrixXi(0, 4)).size(), 0);
}

}  // namespace
}  // namespace rq
