// Tests of the axis helpers, chart rotations and vertex fans.
#include "ricciquad/trace/uv_fan.h"

#include <gtest/gtest.h>

#include "ricciquad/core/error.h"
#include "synthetic_maps.h"

namespace rq {
namespace {

TEST(UvFan, AxisLevelAlongAndSideAreExactCoordinates) {
  const Eigen::Vector2d p(0.3, -0.7);
  EXPECT_EQ(axis_level(p, 0), -0.7);
  EXPECT_EQ(axis_level(p, 3), 0.3);
  EXPECT_EQ(axis_along(p, 2), -0.3);
  EXPECT_EQ(axis_along(p, 3), 0.7);
  EXPECT_EQ(axis_side({1, 1e-300}, 0), -1);   // +u lies to the right of a vector tilted up by 1e-300
  EXPECT_EQ(axis_side({1, 0}, 0), 0);
  EXPECT_EQ(axis_side({1, 0}, 1), 1);
}

TEST(UvFan, WedgeIsClosedAtTheFirstEdgeAndOpenAtTheSecond) {
  const Eigen::Vector2d e1(1, 0), e2(0, 1);
  EXPECT_TRUE(axis_in_wedge(e1, e2, 0));
  EXPECT_FALSE(axis_in_wedge(e1, e2, 1));
  EXPECT_FALSE(axis_in_wedge(e1, e2, 2));
  EXPECT_TRUE(axis_in_wedge({1, -1}, {1, 1}, 0));
  EXPECT_FALSE(axis_in_wedge({1, 1e-12}, {0, 1}, 0));
}

TEST(UvFan, ConeDiskFansAndTheTransitionAcrossItsCut) {
  const test::SeamlessCase c = test::cone_disk(5, 3);
  const SeamlessMap map = test::map_of(c);
  const VertexFan centre = vertex_fan(c.mesh, c.uv.uv, Vertex{0});
  EXPECT_FALSE(centre.boundary);
  EXPECT_NEAR(centre.total, 5 * M_PI / 2, 1e-12);
  int cut_halfedges = 0;
  for (int h = 0; h < c.mesh.nInteriorHalfedges(); ++h) {
    const int turn = map.quarter_turns[Halfedge{h}];
    if (!c.cut.is_cut[c.mesh.edge(Halfedge{h})]) {
      EXPECT_EQ(turn, 0);
      continue;
    }
    ++cut_halfedges;
    const int back = map.quarter_turns[c.mesh.twin(Halfedge{h})];
    EXPECT_EQ((turn + back) % 4, 0);
    EXPECT_NE(turn, 0);   // 5 quarter turns around the cone = one quarter turn
  }
  EXPECT_EQ(cut_halfedges, 2 * 3);   // the spoke of 3 edges, both sides
}

TEST(UvFan, LocatesAxisDirectionsIncludingOnesAlongEdges) {
  const test::SeamlessCase c = test::cell_domain(2, 2, 2, [](int i, int j) { return !(i == 1 && j == 1); });
  int concave = -1;
  for (int v = 0; v < c.mesh.nVertices(); ++v)
    if (c.valence[v] == 3) concave = v;
  ASSERT_GE(concave, 0);
  const VertexFan fan = vertex_fan(c.mesh, c.uv.uv, Vertex{concave});
  EXPECT_TRUE(fan.boundary);
  EXPECT_NEAR(fan.total, 3 * M_PI / 2, 1e-12);
  for (int j = 1; j < 3; ++j) {
    const FanDirection d = locate_fan_direction(c.mesh, c.uv.uv, fan, j * M_PI / 2);
    const Eigen::Vector2d e1 = c.uv.uv[c.mesh.next(d.corner).idx] - c.uv.uv[d.corner.idx];
    EXPECT_EQ(axis_side(e1, d.axis), 0);   // grid-aligned: the prong leaves along an edge
    EXPECT_GT(axis_along(e1, d.axis), 0);
  }
  EXPECT_THROW(locate_fan_direction(c.mesh, c.uv.uv, fan, 5 * M_PI / 2 + 1), NumericalError);
}

TEST(UvFan, InvertedTriangleIsANumericalError) {
  test::SeamlessCase c = test::cell_domain(1, 1, 2, [](int, int) { return true; });
  std::swap(c.uv.uv[0], c.uv.uv[1]);
  bool thrown = false;
  for (int v = 0; v < c.mesh.nVertices() && !thrown; ++v) {
    try {
      vertex_fan(c.mesh, c.uv.uv, Vertex{v});
    } catch (const NumericalError&) {
      thrown = true;
    }
  }
  EXPECT_TRUE(thrown);
}

}  // namespace
}  // namespace rq
