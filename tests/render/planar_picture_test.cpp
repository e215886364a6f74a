// SVG and PNG files of planar scenes: valid files of the expected size, the layers asked for,
// refusals before anything is written.
#include "ricciquad/render/planar_picture.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "picture_checks.h"
#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"
#include "test_support.h"

namespace rq::test {
namespace {

namespace fs = std::filesystem;

SceneLayers only_checkerboard() {
  SceneLayers layers;
  layers.cones = layers.skeleton = layers.quads = layers.cross_field = false;
  layers.checkerboard = true;
  return layers;
}

TEST(WritePlanarSvg, UnitSquareIsAnSvgWithPaths) {
  const std::string path = temp_dir() + "/square.svg";
  write_planar_svg(unit_square_scene(), SceneLayers(), path);
  EXPECT_TRUE(svg_has_paths(path)) << read_text(path).substr(0, 400);
  const std::string text = read_text(path);
  EXPECT_NE(text.find("width=\"800"), std::string::npos) << text.substr(0, 300);
  EXPECT_EQ(text.find("nan"), std::string::npos);
}

TEST(WritePlanarPng, UnitSquareDecodesWithTheExpectedSizeAndColours) {
  const std::string path = temp_dir() + "/square.png";
  const Scene scene = unit_square_scene();
  write_planar_png(scene, only_checkerboard(), path, 320);
  const Image image = read_png(path);
  ASSERT_TRUE(image.ok);
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 320);   // a square stays square
  const PlanarFrame frame = planar_frame(scene, 320);
  EXPECT_TRUE(same(image.pixel_at(at(frame, 0.75, 0.25)), kCheckerDarkColour));
  EXPECT_TRUE(same(image.pixel_at(at(frame, 0.25, 0.25)), kCheckerLightColour));
  EXPECT_TRUE(same(image.pixel(2, 2), kBackgroundColour)) << "white margin";
  EXPECT_GT(coverage(image.pixel_at(at(frame, 0.5, 0)), kBoundaryColour), 0.3) << "the outline is always drawn";
}

TEST(WritePlanarPng, RectangleKeepsItsAspect) {
  const TriangleArrays grid = grid_rectangle(4, 2, 2, 1);
  Scene scene;
  scene.V = grid.V;
  scene.F = grid.F;
  const std::string path = temp_dir() + "/rect.png";
  write_planar_png(scene, SceneLayers(), path, 400);
  const Image image = read_png(path);
  ASSERT_TRUE(image.ok);
  EXPECT_EQ(image.width, 400);
  EXPECT_EQ(image.height, static_cast<int>(planar_frame(scene, 400).height));
  EXPECT_NEAR(image.height, 2 * kMargin * 400 + (400 - 2 * kMargin * 400) / 2, 0.5);
}

TEST(WritePlanarPng, LayersThatAreOffAreNotDrawn) {
  Scene scene = unit_square_scene();
  scene.cones = {{Eigen::Vector3d(0.75, 0.25, 0), 5, false}};
  const PlanarFrame frame = planar_frame(scene, 320);
  SceneLayers none;
  none.checkerboard = none.cones = none.skeleton = none.quads = none.cross_field = false;
  const std::string dir = temp_dir();
  write_planar_png(scene, none, dir + "/none.png", 320);
  const Image bare = read_png(dir + "/none.png");
  EXPECT_TRUE(same(bare.pixel_at(at(frame, 0.75, 0.25)), kBackgroundColour));
  EXPECT_TRUE(same(bare.pixel_at(at(frame, 0.25, 0.75)), kBackgroundColour));
  write_planar_png(scene, SceneLayers(), dir + "/default.png", 320);
  const Image drawn = read_png(dir + "/default.png");
  EXPECT_TRUE(same(drawn.pixel_at(at(frame, 0.75, 0.25)), valence_colour(5)));
  EXPECT_TRUE(same(drawn.pixel_at(at(frame, 0.25, 0.75)), kCheckerDarkColour));
}

TEST(WritePlanarPng, AbsentLayersAreSkippedSilently) {
  Scene scene = unit_square_scene();
  scene.uv.resize(0, 2);   // no map: nothing for the checkerboard or the cross field
  SceneLayers all;
  all.cross_field = true;
  const std::string path = temp_dir() + "/bare.png";
  EXPECT_NO_THROW(write_planar_png(scene, all, path, 200));
  EXPECT_TRUE(read_png(path).ok);
}

TEST(WritePlanarPictures, ANonPlanarSceneIsRefusedAndNoFileWritten) {
  const TriangleArrays cube = cube_surface(2, false);
  Scene scene;
  scene.V = cube.V;
  scene.F = cube.F;
  const std::string dir = temp_dir();
  const std::string svg = input_error_message([&] { write_planar_svg(scene, SceneLayers(), dir + "/cube.svg"); });
  const std::string png =
      input_error_message([&] { write_planar_png(scene, SceneLayers(), dir + "/cube.png", 400); });
  for (const std::string& message : {svg, png}) EXPECT_NE(message.find("--html"), std::string::npos) << message;
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(WritePlanarPng, WidthOutsideTheRangeIsRefused) {
  const std::string dir = temp_dir();
  for (int width : {0, kMinPngWidth - 1, kMaxPngSide + 1}) {
    const std::string message =
        input_error_message([&] { write_planar_png(unit_square_scene(), SceneLayers(), dir + "/w.png", width); });
    EXPECT_NE(message.find("--png-width"), std::string::npos) << width << ": " << message;
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(WritePlanarPng, ATallDomainThatWouldExceedTheLargestSideIsRefused) {
  const TriangleArrays grid = grid_rectangle(1, 20, 1, 20);
  Scene scene;
  scene.V = grid.V;
  scene.F = grid.F;
  const std::string dir = temp_dir();
  EXPECT_NE(input_error_message([&] { write_planar_png(scene, SceneLayers(), dir + "/tall.png", 1600); })
                .find("smaller --png-width"),
            std::string::npos);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(WritePlanarPictures, AMissingFolderIsAClearErrorAndLeavesNoFile) {
  const std::string dir = temp_dir();
  const std::string missing = dir + "/no/such/folder";
  const std::string svg =
      input_error_message([&] { write_planar_svg(unit_square_scene(), SceneLayers(), missing + "/a.svg"); });
  const std::string png =
      input_error_message([&] { write_planar_png(unit_square_scene(), SceneLayers(), missing + "/a.png", 200); });
  for (const std::string& message : {svg, png}) EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(WritePlanarSvg, AFailingLayerLeavesNoFile) {
  Scene scene = unit_square_scene();
  scene.checker_size = 1e-5;   // the checkerboard refuses to draw 10^10 squares
  const std::string dir = temp_dir();
  EXPECT_THROW(write_planar_svg(scene, SceneLayers(), dir + "/fine.svg"), InputError);
  EXPECT_TRUE(fs::is_empty(dir)) << "the temporary file is removed too";
}

}  // namespace
}  // namespace rq::test
