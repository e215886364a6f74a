// The valence legend: one distinct colour per valence 1..8, black otherwise.
#include "ricciquad/render/planar_style.h"

#include <gtest/gtest.h>

#include "picture_checks.h"

namespace rq::test {
namespace {

TEST(ValenceColour, EachValenceOneToEightHasItsOwnColour) {
  for (int a = 1; a <= 8; ++a)
    for (int b = a + 1; b <= 8; ++b)
      EXPECT_FALSE(same(valence_colour(a), valence_colour(b))) << "valences " << a << " and " << b;
}

TEST(ValenceColour, ConesStandOutFromTheLinesAndTheBoard) {
  for (int k = 1; k <= 8; ++k)
    for (const Rgb& layer : {kBackgroundColour, kCheckerLightColour, kCheckerDarkColour, kSkeletonColour,
                             kQuadEdgeColour, kBoundaryColour, kConeOutlineColour})
      EXPECT_FALSE(same(valence_colour(k), layer)) << "valence " << k;
}

TEST(ValenceColour, OtherValencesAreBlack) {
  for (int k : {-3, 0, 9, 12, 1000}) EXPECT_TRUE(same(valence_colour(k), Rgb{0, 0, 0})) << k;
}

TEST(PlanarStyle, TheTwoCheckerColoursDifferAndTheSkeletonIsRed) {
  EXPECT_FALSE(same(kCheckerLightColour, kCheckerDarkColour));
  EXPECT_GT(kSkeletonColour.r, 2 * kSkeletonColour.g);
  EXPECT_GT(kSkeletonColour.r, 2 * kSkeletonColour.b);
}

}  // namespace
}  // namespace rq::test
