// Tests of the straight-line prong tracer.
#include "ricciquad/trace/prong_path.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ricciquad/core/error.h"
#include "ricciquad/trace/prong_starts.h"
#include "synthetic_maps.h"

namespace rq {
namespace {

TEST(ProngPath, GridAlignedProngRunsAlongEdgesToTheBoundaryVertex) {
  const int n = 4;
  const test::SeamlessCase c = test::cell_domain(2, 2, n, [](int i, int j) { return !(i == 1 && j == 1); });
  const SeamlessMap map = test::map_of(c);
  const TraceInput in{c.mesh, c.uv.uv, c.cut, map.quarter_turns, c.valence};
  long budget = 1000;
  for (const ProngStart& s : prong_starts(in)) {
    const ProngPath p = trace_prong(in, s, 10.0, budget);
    EXPECT_EQ(p.end.kind, PathEnd::Kind::Boundary);
    ASSERT_GE(p.end.vertex, 0);   // it ends exactly at a boundary vertex
    EXPECT_DOUBLE_EQ(p.end.time, 1.0);
    ASSERT_EQ(p.pieces.size(), static_cast<std::size_t>(n));
    for (const PathPiece& piece : p.pieces) {
      EXPECT_GE(piece.edge.idx, 0);   // every piece runs along a mesh edge
      EXPECT_DOUBLE_EQ(piece.along1 - piece.along0, 1.0 / n);
    }
    const Eigen::Vector3d end = surface_position(p.end.point, c.V);
    EXPECT_TRUE(std::fabs(end.x()) < 1e-15 || std::fabs(end.y()) < 1e-15);   // on the outer sides x=0 / y=0
  }
}

TEST(ProngPath, ObliqueProngCrossesTheCutAndKeepsItsLengthAcrossCharts) {
  const double frame = 0.3;
  const test::SeamlessCase c = test::cone_disk(5, 6, frame, 0.2);
  const SeamlessMap map = test::map_of(c);
  const TraceInput in{c.mesh, c.uv.uv, c.cut, map.quarter_turns, c.valence};
  long budget = 100000;
  for (const ProngStart& s : prong_starts(in)) {
    const ProngPath p = trace_prong(in, s, 100.0, budget);
    EXPECT_EQ(p.end.kind, PathEnd::Kind::Boundary);
    EXPECT_LT(p.end.vertex, 0);
    EXPECT_NEAR(p.end.time, 1 / std::cos(frame), 1e-12);   // centre to the square's outer side
    double sum = 0;
    for (const PathPiece& piece : p.pieces) {
      EXPECT_NEAR(piece.time0(), sum, 1e-12);
      EXPECT_GE(piece.along1, piece.along0);
      sum += piece.along1 - piece.along0;
    }
  }
}

TEST(ProngPath, HorizonAndBudgetStopTheTrace) {
  const test::SeamlessCase c = test::cone_disk(3, 6, 0.3, 0.2);
  const SeamlessMap map = test::map_of(c);
  const TraceInput in{c.mesh, c.uv.uv, c.cut, map.quarter_turns, c.valence};
  const ProngStart s = prong_starts(in).front();
  long budget = 100000;
  const ProngPath p = trace_prong(in, s, 0.4, budget);
  EXPECT_EQ(p.end.kind, PathEnd::Kind::Horizon);
  EXPECT_GT(p.end.time, 0.4);
  EXPECT_LE(p.pieces.back().time0(), 0.4);
  long tiny = 2;
  EXPECT_THROW(trace_prong(in, s, 100.0, tiny), NumericalError);
}

}  // namespace
}  // namespace rq
