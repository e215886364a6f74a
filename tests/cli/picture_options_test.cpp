// End-to-end pictures of `ricciquad flatten` and `ricciquad quad`: valid files, the --draw
// list, and refusals that leave no file.
#include <gtest/gtest.h>

#include <filesystem>

#include "../render/picture_checks.h"
#include "cli_fixtures.h"
#include "ricciquad/viewer/html_view.h"

namespace rq::test {
namespace {

namespace fs = std::filesystem;

// Square with two interior cones (valence 5 and 3) and its four corners (valence 1).
const char* kSquare = R"({"outer": {"polygon": [[0,0],[2,0],[2,2],[0,2]]}, "mesh_size": 0.15,
  "cones": [{"position": [0.6, 1.0], "valence": 5}, {"position": [1.4, 1.0], "valence": 3}]})";

// The rectangle [0,2]×[0,1], corners "auto", no interior cone: one patch of quads.
const char* kRectangle = R"({"outer": {"polygon": [[0,0],[2,0],[2,1],[0,1]]}, "mesh_size": 0.1})";

TEST(PictureOptions, FlattenWritesAValidSvgAndPng) {
  const std::string dir = temp_dir();
  const std::string spec = put_file(dir, "square.json", kSquare);
  const CliResult r = run_cli({"flatten", spec, "-o", dir + "/flat.obj", "--svg", dir + "/flat.svg", "--png",
                               dir + "/flat.png", "--png-width", "500", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(svg_has_paths(dir + "/flat.svg"));
  const Image image = read_png(dir + "/flat.png");
  ASSERT_TRUE(image.ok);
  EXPECT_EQ(image.width, 500);
  EXPECT_EQ(image.height, 500);   // the square domain
  EXPECT_TRUE(mentions(r.out, "drew " + dir + "/flat.svg, " + dir + "/flat.png")) << r.out;
  // The default layers: the checkerboard (both colours appear) and the cones.
  int light = 0, dark = 0, valence_5 = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      light += same(image.pixel(x, y), kCheckerLightColour);
      dark += same(image.pixel(x, y), kCheckerDarkColour);
      valence_5 += same(image.pixel(x, y), valence_colour(5));
    }
  EXPECT_GT(light, image.width * image.height / 8);
  EXPECT_GT(dark, image.width * image.height / 8);
  EXPECT_GT(valence_5, 0);
}

TEST(PictureOptions, QuadWritesAValidPngWithSeparatricesAndQuads) {
  const std::string dir = temp_dir();
  const std::string spec = put_file(dir, "rectangle.json", kRectangle);
  const CliResult r = run_cli({"quad", spec, "-o", dir + "/quad.obj", "--png", dir + "/quad.png", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Image image = read_png(dir + "/quad.png");
  ASSERT_TRUE(image.ok);
  EXPECT_EQ(image.width, 1600);
  EXPECT_NEAR(image.height, 2 * kMargin * 1600 + (1600 - 2 * kMargin * 1600) / 2, 0.5);
  int red = 0, checker = 0, quad_lines = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      red += same(image.pixel(x, y), kSkeletonColour);
      checker += same(image.pixel(x, y), kCheckerLightColour) || same(image.pixel(x, y), kCheckerDarkColour);
      quad_lines += coverage(image.pixel(x, y), kQuadEdgeColour) > 0.5;
    }
  EXPECT_GT(red, 1000) << "the separatrices along the boundary";
  EXPECT_GT(quad_lines, 1000);
  EXPECT_EQ(checker, 0) << "quad draws no checkerboard by default";
}

TEST(PictureOptions, DrawChoosesTheLayers) {
  const std::string dir = temp_dir();
  const std::string spec = put_file(dir, "rectangle.json", kRectangle);
  const CliResult r = run_cli({"quad", spec, "-o", dir + "/quad.obj", "--png", dir + "/quad.png", "--png-width",
                               "400", "--draw", "checkerboard", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Image image = read_png(dir + "/quad.png");
  ASSERT_TRUE(image.ok);
  int red = 0, checker = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      red += same(image.pixel(x, y), kSkeletonColour);
      checker += same(image.pixel(x, y), kCheckerDarkColour);
    }
  EXPECT_EQ(red, 0);
  EXPECT_GT(checker, image.width * image.height / 8);
}

TEST(PictureOptions, AMissingFolderIsAClearErrorAndNoFileIsWritten) {
  const std::string dir = temp_dir();
  const std::string spec = put_file(dir, "rectangle.json", kRectangle);
  const std::string out = temp_dir();
  for (const char* command : {"flatten", "quad"}) {
    const CliResult r = run_cli({command, spec, "-o", out + "/mesh.obj", "--png", out + "/missing/p.png", "-q"});
    EXPECT_EQ(r.exit_code, 3) << command << ": " << r.err;
    EXPECT_TRUE(mentions(r.err, "does not exist")) << r.err;
    EXPECT_TRUE(mentions(r.err, "--png")) << r.err;
    EXPECT_TRUE(folder_is_empty(out)) << command << ": no mesh either";
  }
}

TEST(PictureOptions, APictureThatFailsAfterTheOutputsRemovesThemToo) {
  const std::string dir = temp_dir();
  const std::string spec = put_file(dir, "rectangle.json", kRectangle);
  const std::string out = temp_dir();
  fs::create_directory(out + "/taken");   // --png names a folder: found only when the picture is written
  const CliResult r = run_cli({"quad", spec, "-o", out + "/quad.obj", "--report", out + "/report.json", "--skeleton",
                               out + "/skeleton.obj", "--png", out + "/taken", "-q"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_TRUE(mentions(r.err, "folder of that name exists")) << r.err;
  for (const char* name : {"quad.obj", "report.json", "skeleton.obj"}) EXPECT_FALSE(fs::exists(out + "/" + name)) << name;
  EXPECT_TRUE(fs::is_directory(out + "/taken"));
}

TEST(PictureOptions, ASurfaceIsRefusedBeforeThePipelineRuns) {
  const std::string out = temp_dir();
  const CliResult r =
      run_cli({"flatten", shared_mesh("torus.obj"), "-o", out + "/torus.obj", "--svg", out + "/torus.svg"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_TRUE(mentions(r.err, "--html")) << r.err;
  EXPECT_FALSE(mentions(r.err, "conformal")) << "refused before the Ricci flow: " << r.err;
  EXPECT_TRUE(folder_is_empty(out));
}

TEST(PictureOptions, ASurfaceGetsAnHtmlViewAndAChromiumPng) {
  if (find_chromium().empty()) GTEST_SKIP() << "Debian's chromium is not installed (scripts/setup installs it)";
  const std::string out = temp_dir();
  const CliResult r = run_cli({"flatten", shared_mesh("torus.obj"), "-o", out + "/torus.obj", "--html",
                               out + "/torus.html", "--png", out + "/torus.png", "--png-width", "400", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(mentions(r.out, "drew " + out + "/torus.png, " + out + "/torus.html")) << r.out;
  EXPECT_TRUE(mentions(read_text(out + "/torus.html"), "id=\"scene\""));
  const std::optional<PngSize> size = png_size(out + "/torus.png");
  ASSERT_TRUE(size.has_value());
  EXPECT_EQ(size->width, 400);
  EXPECT_EQ(size->height, 300);
  for (const auto& entry : fs::directory_iterator(out))   // the page the screenshot was taken of is gone
    EXPECT_FALSE(mentions(entry.path().string(), ".view.html")) << entry.path();
}

TEST(PictureOptions, ABadDrawWordIsAUsageErrorNamingTheValidOnes) {
  const std::string dir = temp_dir();
  const std::string spec = put_file(dir, "rectangle.json", kRectangle);
  const CliResult r = run_cli({"quad", spec, "-o", dir + "/quad.obj", "--png", dir + "/q.png", "--draw", "quads,mesh"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(mentions(r.err, "\"mesh\"")) << r.err;
  EXPECT_TRUE(mentions(r.err, "cross_field")) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/quad.obj"));
}

TEST(PictureOptions, AnOutOfRangePngWidthIsAUsageError) {
  const std::string dir = temp_dir();
  const std::string spec = put_file(dir, "rectangle.json", kRectangle);
  const CliResult r = run_cli({"flatten", spec, "-o", dir + "/f.obj", "--png", dir + "/f.png", "--png-width", "4"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(mentions(r.err, "--png-width")) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/f.obj"));
}

}  // namespace
}  // namespace rq::test
