// Fitting the scene's xy box into the picture: margin, uniform scale, y up.
#include "ricciquad/render/planar_frame.h"

#include <gtest/gtest.h>

#include "picture_checks.h"
#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/render/planar_style.h"

namespace rq::test {
namespace {

Scene rectangle_scene(double x0, double y0, double width, double height) {
  TriangleArrays grid = grid_rectangle(2, 1, width, height);
  grid.V.col(0).array() += x0;
  grid.V.col(1).array() += y0;
  Scene scene;
  scene.V = grid.V;
  scene.F = grid.F;
  return scene;
}

TEST(PlanarFrame, BoxCornersLandOnTheMarginWithYUp) {
  const PlanarFrame frame = planar_frame(rectangle_scene(-3, 5, 4, 2), 1000);
  const double margin = kMargin * 1000;
  EXPECT_DOUBLE_EQ(frame.margin, margin);
  EXPECT_DOUBLE_EQ(frame.height, 2 * margin + (1000 - 2 * margin) / 2);
  const Eigen::Vector2d lower_left = frame.to_picture(Eigen::Vector3d(-3, 5, 0));
  const Eigen::Vector2d upper_right = frame.to_picture(Eigen::Vector3d(1, 7, 0));
  EXPECT_NEAR(lower_left.x(), margin, 1e-9);
  EXPECT_NEAR(lower_left.y(), frame.height - margin, 1e-9);
  EXPECT_NEAR(upper_right.x(), 1000 - margin, 1e-9);
  EXPECT_NEAR(upper_right.y(), margin, 1e-9);
}

TEST(PlanarFrame, AspectIsPreserved) {
  for (double aspect : {0.25, 1.0, 3.0}) {
    const PlanarFrame frame = planar_frame(rectangle_scene(0, 0, 1, aspect), 800);
    const Eigen::Vector2d a = frame.to_picture(Eigen::Vector3d(0, 0, 0));
    const Eigen::Vector2d b = frame.to_picture(Eigen::Vector3d(1, aspect, 0));
    EXPECT_NEAR(std::abs(b.y() - a.y()) / std::abs(b.x() - a.x()), aspect, 1e-12) << aspect;
    EXPECT_NEAR(frame.height, 2 * frame.margin + aspect * (800 - 2 * frame.margin), 0.5) << aspect;
    EXPECT_EQ(frame.height, std::round(frame.height)) << "whole pixels";
  }
}

TEST(PlanarFrame, SizesAreFractionsOfTheLargerSide) {
  const PlanarFrame wide = planar_frame(rectangle_scene(0, 0, 2, 1), 1000);
  EXPECT_DOUBLE_EQ(wide.size(0.01), 10);
  const PlanarFrame tall = planar_frame(rectangle_scene(0, 0, 1, 2), 500);
  EXPECT_DOUBLE_EQ(tall.size(0.01), 0.01 * tall.height);
}

TEST(PlanarFrame, ASurfaceWithoutExtentIsRefused) {
  Scene scene = rectangle_scene(0, 0, 1, 1);
  scene.V.col(1).setZero();   // every point on the x axis
  EXPECT_THROW(planar_frame(scene, 100), InputError);
}

}  // namespace
}  // namespace rq::test
