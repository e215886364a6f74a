// Tests of the prong directions at singular vertices.
#include "ricciquad/trace/prong_starts.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ricciquad/core/error.h"
#include "ricciquad/trace/uv_fan.h"
#include "synthetic_maps.h"

namespace rq {
namespace {

TEST(ProngStarts, ConeOfValenceKHasKProngsAQuarterTurnApart) {
  for (int k : {3, 5, 7}) {
    const test::SeamlessCase c = test::cone_disk(k, 2, 0.4);
    const SeamlessMap map = test::map_of(c);
    const TraceInput in{c.mesh, c.uv.uv, c.cut, map.quarter_turns, c.valence};
    const std::vector<ProngStart> starts = prong_starts(in);
    ASSERT_EQ(starts.size(), static_cast<std::size_t>(k));
    for (int j = 0; j < k; ++j) {
      EXPECT_EQ(starts[static_cast<std::size_t>(j)].vertex, 0);
      EXPECT_NEAR(starts[static_cast<std::size_t>(j)].angle - starts[0].angle, j * M_PI / 2, 1e-12);
      const Halfedge corner = starts[static_cast<std::size_t>(j)].corner;
      const Eigen::Vector2d e1 = c.uv.uv[c.mesh.next(corner).idx] - c.uv.uv[corner.idx];
      const Eigen::Vector2d e2 = c.uv.uv[c.mesh.prev(corner).idx] - c.uv.uv[corner.idx];
      EXPECT_TRUE(axis_in_wedge(e1, e2, starts[static_cast<std::size_t>(j)].axis));
    }
  }
}

TEST(ProngStarts, BoundaryCornersHaveValenceMinusOneInteriorProngs) {
  // Convex corners (valence 1) none, the concave corner of an L (valence 3) two.
  const test::SeamlessCase c = test::cell_domain(2, 2, 3, [](int i, int j) { return !(i == 1 && j == 1); });
  const SeamlessMap map = test::map_of(c);
  const TraceInput in{c.mesh, c.uv.uv, c.cut, map.quarter_turns, c.valence};
  const std::vector<ProngStart> starts = prong_starts(in);
  ASSERT_EQ(starts.size(), 2u);
  EXPECT_EQ(starts[0].vertex, starts[1].vertex);
  EXPECT_NEAR(starts[0].angle, M_PI / 2, 1e-12);
  EXPECT_NEAR(starts[1].angle, M_PI, 1e-12);
}

TEST(ProngStarts, AngleSumNotMatchingTheValenceIsANumericalError) {
  test::SeamlessCase c = test::cone_disk(5, 2);
  c.valence[0] = 4;   // the centre has 5·π/2 in uv
  const SeamlessMap map = test::map_of(c);
  EXPECT_THROW(prong_starts(TraceInput{c.mesh, c.uv.uv, c.cut, map.quarter_turns, c.valence}), NumericalError);
  c.valence[0] = 6;
  EXPECT_THROW(prong_starts(TraceInput{c.mesh, c.uv.uv, c.cut, map.quarter_turns, c.valence}), NumericalError);
}

}  // namespace
}  // namespace rq
