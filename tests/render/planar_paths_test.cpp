// Polygons, polylines and circles painted on a small image: coverage and no seams.
#include "ricciquad/render/planar_paths.h"

#include <gtest/gtest.h>

#include "picture_checks.h"

namespace rq::test {
namespace {

PlanarFrame frame_of(int width, int height) {
  PlanarFrame frame;
  frame.width = width;
  frame.height = height;
  return frame;
}

TEST(AddPolygon, FillsEitherOrientation) {
  for (bool reversed : {false, true}) {
    std::vector<Eigen::Vector2d> square = {{10, 10}, {50, 10}, {50, 50}, {10, 50}};
    if (reversed) std::reverse(square.begin(), square.end());
    const Image image = render(frame_of(64, 64), [&](cairo_t* cr) {
      add_polygon(cr, square);
      fill_path(cr, kCheckerDarkColour);
    });
    EXPECT_TRUE(same(image.pixel(30, 30), kCheckerDarkColour));
    EXPECT_TRUE(same(image.pixel(5, 5), kBackgroundColour));
  }
}

// Two triangles of opposite orientation sharing a diagonal, filled as one path: the pixels on
// the diagonal are fully covered (no background seam) — the reason add_polygon orients them.
TEST(AddPolygon, AbuttingPiecesLeaveNoSeam) {
  const Image image = render(frame_of(64, 64), [](cairo_t* cr) {
    add_polygon(cr, {{8.3, 8.3}, {56.1, 8.3}, {56.1, 56.1}});
    add_polygon(cr, {{8.3, 8.3}, {56.1, 56.1}, {8.3, 56.1}});   // same orientation on screen
    add_polygon(cr, {{56.1, 8.3}, {8.3, 8.3}, {8.3, 56.1}});    // overlapping, opposite order
    fill_path(cr, kCheckerDarkColour);
  });
  for (int i = 12; i < 52; ++i) EXPECT_TRUE(same(image.pixel(i, i), kCheckerDarkColour)) << "diagonal pixel " << i;
  for (int i = 12; i < 52; ++i) EXPECT_TRUE(same(image.pixel(i, 20), kCheckerDarkColour)) << "pixel " << i;
}

TEST(AddPolygon, FewerThanThreePointsAddNothing) {
  const Image image = render(frame_of(32, 32), [](cairo_t* cr) {
    add_polygon(cr, {{0, 0}, {32, 32}});
    fill_path(cr, kBoundaryColour);
  });
  for (int i = 0; i < 32; ++i) EXPECT_TRUE(same(image.pixel(i, i), kBackgroundColour));
}

TEST(StrokePath, PaintsTheLineAtItsWidthOnly) {
  const Image image = render(frame_of(64, 64), [](cairo_t* cr) {
    add_polyline(cr, {{4, 32}, {60, 32}});
    stroke_path(cr, kSkeletonColour, 6);
  });
  EXPECT_TRUE(same(image.pixel(30, 31), kSkeletonColour));
  EXPECT_TRUE(same(image.pixel(30, 33), kSkeletonColour));
  EXPECT_TRUE(same(image.pixel(30, 25), kBackgroundColour));
  EXPECT_TRUE(same(image.pixel(30, 39), kBackgroundColour));
}

TEST(AddCircle, FillsTheDiscOnly) {
  const Image image = render(frame_of(64, 64), [](cairo_t* cr) {
    add_circle(cr, {32, 32}, 10);
    fill_path(cr, valence_colour(5));
  });
  EXPECT_TRUE(same(image.pixel(32, 32), valence_colour(5)));
  EXPECT_TRUE(same(image.pixel(32, 24), valence_colour(5)));
  EXPECT_TRUE(same(image.pixel(32, 44), kBackgroundColour));
  EXPECT_TRUE(same(image.pixel(40, 40), kBackgroundColour));   // outside the disc, inside its box
}

}  // namespace
}  // namespace rq::test
