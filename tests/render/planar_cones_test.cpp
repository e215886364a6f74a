// Cones and corners as dots in their valence colour.
#include "ricciquad/render/planar_cones.h"

#include <gtest/gtest.h>

#include "picture_checks.h"
#include "ricciquad/render/planar_style.h"

namespace rq::test {
namespace {

TEST(DrawCones, EachDotHasItsValenceColour) {
  Scene scene = unit_square_scene();
  scene.cones = {{Eigen::Vector3d(0.3, 0.5, 0), 5, false},
                 {Eigen::Vector3d(0.7, 0.5, 0), 3, false},
                 {Eigen::Vector3d(1, 1, 0), 1, true}};
  const PlanarFrame frame = planar_frame(scene, 1000);
  const Image image = render(frame, [&](cairo_t* cr) { draw_cones(cr, frame, scene); });
  for (const SceneCone& cone : scene.cones)
    EXPECT_TRUE(same(image.pixel_at(frame.to_picture(cone.position)), valence_colour(cone.valence)))
        << "valence " << cone.valence;
  EXPECT_TRUE(same(image.pixel_at(at(frame, 0.5, 0.5)), kBackgroundColour));
  const double radius = frame.size(kConeRadius);
  EXPECT_TRUE(same(image.pixel_at(at(frame, 0.3, 0.5) + Eigen::Vector2d(2 * radius, 0)), kBackgroundColour))
      << "dots are small";
}

}  // namespace
}  // namespace rq::test
