// The checkerboard of the uv map: the right colour in every square, mapped affinely per triangle.
#include "ricciquad/render/planar_checkerboard.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "picture_checks.h"
#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"
#include "test_support.h"

namespace rq::test {
namespace {

Image checkerboard_image(const Scene& scene, double width) {
  const PlanarFrame frame = planar_frame(scene, width);
  return render(frame, [&](cairo_t* cr) { draw_checkerboard(cr, frame, scene); });
}

TEST(Checkerboard, UnitSquareQuartersAlternate) {
  const Scene scene = unit_square_scene();
  const PlanarFrame frame = planar_frame(scene, 200);
  const Image image = checkerboard_image(scene, 200);
  EXPECT_TRUE(same(image.pixel_at(at(frame, 0.25, 0.25)), kCheckerLightColour));   // square (0, 0)
  EXPECT_TRUE(same(image.pixel_at(at(frame, 0.75, 0.25)), kCheckerDarkColour));    // square (1, 0)
  EXPECT_TRUE(same(image.pixel_at(at(frame, 0.25, 0.75)), kCheckerDarkColour));    // square (0, 1)
  EXPECT_TRUE(same(image.pixel_at(at(frame, 0.75, 0.75)), kCheckerLightColour));   // square (1, 1)
  EXPECT_TRUE(same(image.pixel_at(at(frame, 0.6, 0.6)), kCheckerLightColour)) << "on the shared diagonal: no seam";
  EXPECT_TRUE(same(image.pixel_at(at(frame, -0.02, 0.5)), kBackgroundColour)) << "outside the surface";
}

// Property: on a grid mesh with an affine uv map (rotation, scale, shift), every pixel well inside
// a square has the colour of that square's parity.
TEST(Checkerboard, AffineMapsGiveTheParityOfFloorUvOverSize) {
  const TriangleArrays grid = grid_rectangle(5, 3, 2.5, 1.5);
  Scene scene;
  scene.V = grid.V;
  scene.F = grid.F;
  const double angle = 0.4, stretch = 1.7;
  const Eigen::Matrix2d A = stretch * Eigen::Rotation2D<double>(angle).toRotationMatrix();
  const Eigen::Vector2d shift(-0.31, 0.17);
  auto uv_of = [&](const Eigen::Vector2d& xy) -> Eigen::Vector2d { return A * xy + shift; };
  scene.uv.resize(3 * grid.F.rows(), 2);
  for (int f = 0; f < grid.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) scene.uv.row(3 * f + k) = uv_of(grid.V.row(grid.F(f, k)).head<2>().transpose());
  scene.checker_size = 0.3;

  const PlanarFrame frame = planar_frame(scene, 600);
  const Image image = checkerboard_image(scene, 600);
  const double pixel_in_uv = stretch / frame.scale;
  std::mt19937 random(3);
  std::uniform_real_distribution<double> x(0, 2.5), y(0, 1.5);
  int checked = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector2d xy(x(random), y(random));
    const Eigen::Vector2d p = at(frame, xy.x(), xy.y());
    const Eigen::Vector2d centre = p.array().floor() + 0.5;   // the pixel's centre, back in xy and uv
    const Eigen::Vector2d centre_xy = frame.xy_min + Eigen::Vector2d(centre.x() - frame.margin,
                                                                     frame.height - frame.margin - centre.y()) /
                                                         frame.scale;
    const Eigen::Vector2d uv = uv_of(centre_xy) / scene.checker_size;
    const Eigen::Vector2d fraction = uv.array() - uv.array().floor();
    const double margin = 1.5 * pixel_in_uv / scene.checker_size;   // stay clear of antialiased square sides
    if (fraction.minCoeff() < margin || fraction.maxCoeff() > 1 - margin) continue;
    if (centre_xy.minCoeff() < 0.01 || centre_xy.x() > 2.49 || centre_xy.y() > 1.49) continue;
    const bool dark = static_cast<long long>(std::floor(uv.x()) + std::floor(uv.y())) % 2 != 0;
    EXPECT_TRUE(same(image.pixel_at(p), dark ? kCheckerDarkColour : kCheckerLightColour))
        << "xy " << centre_xy.transpose() << " uv/size " << uv.transpose();
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST(Checkerboard, ADegenerateUvTriangleStaysLight) {
  Scene scene = unit_square_scene();
  scene.uv.middleRows(3, 3).setConstant(0.7);   // the upper-left triangle collapses to a point in uv
  const PlanarFrame frame = planar_frame(scene, 200);
  const Image image = checkerboard_image(scene, 200);
  EXPECT_TRUE(same(image.pixel_at(at(frame, 0.2, 0.8)), kCheckerLightColour));
  EXPECT_TRUE(same(image.pixel_at(at(frame, 0.75, 0.25)), kCheckerDarkColour));
}

TEST(Checkerboard, PresentOnlyWithUvAndAPositiveSize) {
  Scene scene = unit_square_scene();
  EXPECT_TRUE(has_checkerboard(scene));
  scene.checker_size = 0;
  EXPECT_FALSE(has_checkerboard(scene));
  scene = unit_square_scene();
  scene.uv.resize(0, 2);
  EXPECT_FALSE(has_checkerboard(scene));
}

TEST(Checkerboard, TooFineABoardIsRefused) {
  Scene scene = unit_square_scene();
  scene.checker_size = 1e-4;   // 10^8 squares
  const PlanarFrame frame = planar_frame(scene, 100);
  const std::string message = input_error_message([&] {
    render(frame, [&](cairo_t* cr) { draw_checkerboard(cr, frame, scene); });
  });
  EXPECT_NE(message.find("checkerboard"), std::string::npos) << message;
}

}  // namespace
}  // namespace rq::test
