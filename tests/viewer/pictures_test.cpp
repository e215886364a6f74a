// The --draw parser, the early checks of a picture request and writing its pictures.
#include "ricciquad/viewer/pictures.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "../render/picture_checks.h"
#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"
#include "test_support.h"

namespace rq::test {
namespace {

namespace fs = std::filesystem;

bool layers_are(const SceneLayers& l, bool checkerboard, bool cross_field, bool cones, bool skeleton, bool quads) {
  return l.checkerboard == checkerboard && l.cross_field == cross_field && l.cones == cones &&
         l.skeleton == skeleton && l.quads == quads;
}

TEST(ParseLayers, NamedLayersAreOnAndTheOthersOff) {
  EXPECT_TRUE(layers_are(parse_layers("checkerboard,cones"), true, false, true, false, false));
  EXPECT_TRUE(layers_are(parse_layers("quads,skeleton,cones"), false, false, true, true, true));
  EXPECT_TRUE(layers_are(parse_layers("cross_field"), false, true, false, false, false));
  EXPECT_TRUE(layers_are(parse_layers(" quads , quads "), false, false, false, false, true)) << "spaces, repeats";
}

TEST(ParseLayers, AllTurnsEveryLayerOn) {
  EXPECT_TRUE(layers_are(parse_layers("all"), true, true, true, true, true));
  EXPECT_TRUE(layers_are(parse_layers("cones,all"), true, true, true, true, true));
}

TEST(ParseLayers, ABadWordIsNamedWithTheValidOnes) {
  const std::string message = input_error_message([] { parse_layers("quads,sceleton"); });
  EXPECT_NE(message.find("\"sceleton\""), std::string::npos) << message;
  for (const char* word : {"checkerboard", "cross_field", "cones", "skeleton", "quads", "all"})
    EXPECT_NE(message.find(word), std::string::npos) << word << ": " << message;
}

TEST(ParseLayers, EmptyListsAndWordsAreRefused) {
  for (const char* list : {"", ",", "cones,,quads", " "})
    EXPECT_THROW(parse_layers(list), InputError) << "\"" << list << "\"";
}

TEST(WantsPictures, TrueWhenAFileIsNamed) {
  PictureRequest request;
  EXPECT_FALSE(wants_pictures(request));
  request.png = "a.png";
  EXPECT_TRUE(wants_pictures(request));
}

TEST(RequirePictureRequest, SurfacesAreRefusedOnlyWhenAPictureIsAskedFor) {
  const TriangleArrays cube = cube_surface(2, false);
  PictureRequest request;
  EXPECT_NO_THROW(require_picture_request(request, cube.V));
  request.svg = temp_dir() + "/cube.svg";
  EXPECT_NE(input_error_message([&] { require_picture_request(request, cube.V); }).find("--html"),
            std::string::npos);
  EXPECT_NO_THROW(require_picture_request(request, grid_rectangle(2, 2, 1, 1).V));
}

TEST(RequirePictureRequest, AMissingFolderIsNamedWithItsOption) {
  PictureRequest request;
  request.png = temp_dir() + "/missing/picture.png";
  const std::string message =
      input_error_message([&] { require_picture_request(request, grid_rectangle(2, 2, 1, 1).V); });
  EXPECT_NE(message.find("--png"), std::string::npos) << message;
  EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
}

TEST(WritePictures, WritesBothFiles) {
  const std::string dir = temp_dir();
  PictureRequest request;
  request.svg = dir + "/p.svg";
  request.png = dir + "/p.png";
  request.png_width = 240;
  write_pictures(unit_square_scene(), request);
  EXPECT_TRUE(svg_has_paths(request.svg));
  const Image image = read_png(request.png);
  ASSERT_TRUE(image.ok);
  EXPECT_EQ(image.width, 240);
  EXPECT_EQ(image.height, 240);
}

TEST(WritePictures, AFailingPngRemovesTheSvgAlreadyWritten) {
  const std::string dir = temp_dir();
  PictureRequest request;
  request.svg = dir + "/p.svg";
  request.png = dir + "/p.png";
  request.png_width = 3;   // refused
  EXPECT_THROW(write_pictures(unit_square_scene(), request), InputError);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(WritePictures, NothingAskedNothingWritten) {
  const std::string dir = temp_dir();
  EXPECT_NO_THROW(write_pictures(unit_square_scene(), PictureRequest()));
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace rq::test
