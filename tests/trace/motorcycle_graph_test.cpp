// Tests of the collision resolution of the motorcycle graph.
#include "ricciquad/trace/motorcycle_graph.h"

#include <gtest/gtest.h>

#include <set>

#include "ricciquad/trace/prong_starts.h"
#include "synthetic_maps.h"

namespace rq {
namespace {

TEST(MotorcycleGraph, FirstToArriveWinsOnTheStaircase) {
  auto keep = [](int i, int j) { return !((j == 3 && i <= 1) || (i == 3 && j == 0)); };
  const test::SeamlessCase c = test::cell_domain(4, 4, 3, keep, 0.2);
  const SeamlessMap map = test::map_of(c);
  const TraceInput in{c.mesh, c.uv.uv, c.cut, map.quarter_turns, c.valence};
  const MotorcycleGraph g = motorcycle_graph(in, prong_starts(in), 1000000);
  int crashes = 0;
  std::multiset<double> natural;
  for (std::size_t p = 0; p < g.stops.size(); ++p) {
    const ProngStop& s = g.stops[p];
    if (s.kind == ProngStop::Kind::Crash) {
      ++crashes;
      EXPECT_NE(s.struck, static_cast<int>(p));
      EXPECT_LT(s.struck_time, s.time);   // the struck trail was there first
      EXPECT_NEAR(s.time, 2.0, 1e-12);
      EXPECT_NEAR(s.struck_time, 1.0, 1e-12);
    } else {
      EXPECT_EQ(s.kind, ProngStop::Kind::Natural);
      natural.insert(s.time);
    }
  }
  EXPECT_EQ(crashes, 2);
  ASSERT_EQ(natural.size(), 2u);   // the survivors run to the far boundary
  EXPECT_NEAR(*natural.begin(), 2.0, 1e-12);
  EXPECT_NEAR(*natural.rbegin(), 3.0, 1e-12);
}

TEST(MotorcycleGraph, HeadOnProngsOfTheCubeJoinHalfway) {
  const test::SeamlessCase c = test::flat_cube(4);
  const SeamlessMap map = test::map_of(c);
  const TraceInput in{c.mesh, c.uv.uv, c.cut, map.quarter_turns, c.valence};
  const MotorcycleGraph g = motorcycle_graph(in, prong_starts(in), 1000000);
  ASSERT_EQ(g.stops.size(), 24u);
  for (std::size_t p = 0; p < g.stops.size(); ++p) {
    const ProngStop& s = g.stops[p];
    EXPECT_EQ(s.kind, ProngStop::Kind::HeadOn);
    EXPECT_NEAR(s.time, 1.0, 1e-12);   // cube edges have length 2
    ASSERT_GE(s.struck, 0);
    EXPECT_EQ(g.stops[static_cast<std::size_t>(s.struck)].struck, static_cast<int>(p));
  }
}

TEST(MotorcycleGraph, ResultDoesNotDependOnTheHorizonRounds) {
  const test::SeamlessCase c = test::flat_cube(4, 0.45);
  const SeamlessMap map = test::map_of(c);
  const TraceInput in{c.mesh, c.uv.uv, c.cut, map.quarter_turns, c.valence};
  const std::vector<ProngStart> starts = prong_starts(in);
  const MotorcycleGraph one = motorcycle_graph(in, starts, 1000000);
  const MotorcycleGraph many = motorcycle_graph(in, starts, 1000000, 0.01);   // ~9 doubling rounds
  ASSERT_EQ(one.stops.size(), many.stops.size());
  for (std::size_t p = 0; p < one.stops.size(); ++p) {
    EXPECT_EQ(one.stops[p].kind, many.stops[p].kind);
    EXPECT_EQ(one.stops[p].struck, many.stops[p].struck);
    EXPECT_EQ(one.stops[p].time, many.stops[p].time);
  }
}

}  // namespace
}  // namespace rq
