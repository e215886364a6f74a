// Tests of the skeleton nodes and arcs built from a motorcycle graph.
#include "ricciquad/trace/skeleton_graph.h"

#include <gtest/gtest.h>

#include "ricciquad/trace/prong_starts.h"
#include "synthetic_maps.h"

namespace rq {
namespace {

Skeleton graph_of(const test::SeamlessCase& c) {
  const SeamlessMap map = test::map_of(c);
  const TraceInput in{c.mesh, c.uv.uv, c.cut, map.quarter_turns, c.valence};
  const MotorcycleGraph g = motorcycle_graph(in, prong_starts(in), 1000000);
  Skeleton s;
  skeleton_graph(in, g, {}, s);
  return s;
}

TEST(SkeletonGraph, BoundaryArcsCoverEveryLoopOnceWithItsUvLength) {
  // Unit-cell domain 3×2 minus one cell: perimeter 10; plus a hole-free concave corner.
  const test::SeamlessCase c = test::cell_domain(3, 2, 2, [](int i, int j) { return !(i == 2 && j == 1); });
  const Skeleton s = graph_of(c);
  double perimeter = 0, separatrices = 0;
  for (const SkeletonArc& a : s.arcs) {
    if (a.kind == ArcKind::Boundary) perimeter += a.uv_length;
    else separatrices += a.uv_length;
  }
  EXPECT_NEAR(perimeter, 10.0, 1e-12);
  EXPECT_NEAR(separatrices, 1.0 + 2.0, 1e-12);   // from (2,1): down to y=0, left to x=0
  for (const SkeletonNode& n : s.nodes) {
    if (n.kind == NodeKind::Corner) { EXPECT_EQ(n.degree, n.valence + 1); }   // k−1 prongs + 2 boundary arcs
    if (n.kind == NodeKind::BoundaryHit) { EXPECT_EQ(n.degree, 3); }
  }
}

TEST(SkeletonGraph, TrailsAreSplitWhereOthersStopOnThem) {
  auto keep = [](int i, int j) { return !((j == 3 && i <= 1) || (i == 3 && j == 0)); };
  const Skeleton s = graph_of(test::cell_domain(4, 4, 2, keep));
  int tj = 0;
  for (std::size_t i = 0; i < s.nodes.size(); ++i) {
    if (s.nodes[i].kind != NodeKind::TJunction) continue;
    ++tj;
    EXPECT_EQ(s.nodes[i].degree, 3);
    int ending = 0;
    for (const SkeletonArc& a : s.arcs) ending += (a.to == static_cast<int>(i)) + (a.from == static_cast<int>(i));
    EXPECT_EQ(ending, 3);   // the stopped prong and the two halves of the trail it met
  }
  EXPECT_EQ(tj, 2);
}

TEST(SkeletonGraph, HeadOnPairsBecomeOneCriticalArcWithoutMidpointNode) {
  const Skeleton s = graph_of(test::flat_cube(2));
  EXPECT_EQ(s.nodes.size(), 8u);
  ASSERT_EQ(s.arcs.size(), 12u);
  for (const SkeletonArc& a : s.arcs) {
    EXPECT_EQ(a.kind, ArcKind::Critical);
    EXPECT_NE(a.from, a.to);
    EXPECT_NEAR(a.uv_length, 2.0, 1e-12);
  }
}

}  // namespace
}  // namespace rq
