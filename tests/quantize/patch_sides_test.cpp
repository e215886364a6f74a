// Tests of patch_sides and side_uv_length.
#include "ricciquad/quantize/patch_sides.h"

#include <gtest/gtest.h>

#include "quantize_cases.h"
#include "ricciquad/core/error.h"

namespace rq {
namespace {

TEST(PatchSides, RectangleHasOneArcPerSideAndOppositeLengthsMatch) {
  const test::TracedCase c = test::traced("rectangle", test::cell_domain(3, 2, 4, [](int, int) { return true; }));
  ASSERT_EQ(c.skeleton.patches.size(), 1u);
  const PatchSides s = patch_sides(c.skeleton.patches[0], 0);
  for (const auto& side : s) EXPECT_EQ(side.size(), 1u);
  const double a = side_uv_length(c.skeleton, s[0]), b = side_uv_length(c.skeleton, s[1]);
  EXPECT_NEAR(a + b, 5.0, 1e-12);   // a 3×2 rectangle: one side 3, the other 2
  EXPECT_NEAR(a * b, 6.0, 1e-12);
  EXPECT_NEAR(side_uv_length(c.skeleton, s[2]), a, 1e-12);
  EXPECT_NEAR(side_uv_length(c.skeleton, s[3]), b, 1e-12);
}

TEST(PatchSides, EveryDartOnExactlyOneSideAndOppositeSidesEqualInUv) {
  for (const test::TracedCase& c : test::traced_cases()) {
    SCOPED_TRACE(c.name);
    for (int p = 0; p < static_cast<int>(c.skeleton.patches.size()); ++p) {
      const SkeletonPatch& patch = c.skeleton.patches[static_cast<std::size_t>(p)];
      const PatchSides s = patch_sides(patch, p);
      std::size_t darts = 0;
      for (const auto& side : s) {
        EXPECT_FALSE(side.empty());
        darts += side.size();
      }
      EXPECT_EQ(darts, patch.arcs.size());
      EXPECT_NEAR(side_uv_length(c.skeleton, s[0]), side_uv_length(c.skeleton, s[2]), 1e-9);
      EXPECT_NEAR(side_uv_length(c.skeleton, s[1]), side_uv_length(c.skeleton, s[3]), 1e-9);
      // Consecutive darts join: the head of each is the tail of the next.
      std::vector<SideDart> loop;
      for (const auto& side : s) loop.insert(loop.end(), side.begin(), side.end());
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const SkeletonArc& a = c.skeleton.arcs[static_cast<std::size_t>(loop[i].arc)];
        const SkeletonArc& b = c.skeleton.arcs[static_cast<std::size_t>(loop[(i + 1) % loop.size()].arc)];
        EXPECT_EQ(loop[i].forward ? a.to : a.from, loop[(i + 1) % loop.size()].forward ? b.from : b.to);
      }
    }
  }
}

TEST(PatchSides, RejectsANonRectangleNamingThePatch) {
  SkeletonPatch patch;
  patch.arcs = {0, 1, 2};
  patch.forward = {1, 1, 1};
  patch.corner_quarters = {1, 1, 1};
  patch.corners = 3;
  try {
    patch_sides(patch, 7);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("patch 7"), std::string::npos);
  }
}

}  // namespace
}  // namespace rq
