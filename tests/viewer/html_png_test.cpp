// The PNG of the 3D view through headless Chromium (src/render/html_png.cpp): a real screenshot of
// the requested size when Chromium is installed, and every failure with a clear error.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"
#include "../render/picture_checks.h"
#include "ricciquad/viewer/html_view.h"
#include "test_support.h"

namespace rq {
namespace {

namespace fs = std::filesystem;

/// A 4×2 grid with its own coordinates as uv: a checkerboard page.
std::string write_grid_page(const std::string& dir) {
  const TriangleArrays grid = grid_rectangle(8, 4, 2.0, 1.0);
  const Scene s = test::xy_mapped_scene(grid.V, grid.F, 0.25);
  const std::string path = dir + "/grid.html";
  write_html_view(s, SceneLayers{}, path);
  return path;
}

/// An executable shell script standing in for Chromium.
std::string fake_chromium(const std::string& dir, const std::string& body) {
  const std::string path = dir + "/fake-chromium";
  test::write_text(path, "#!/bin/sh\n" + body + "\n");
  ::chmod(path.c_str(), 0755);
  return path;
}

/// A fake that copies `png` to the --screenshot= path it is given and succeeds.
std::string fake_screenshotter(const std::string& dir, const std::string& png) {
  return fake_chromium(dir, "for a in \"$@\"; do case \"$a\" in --screenshot=*) cp '" + png +
                                "' \"${a#--screenshot=}\";; esac; done");
}

TEST(RenderHtmlPng, ScreenshotHasTheRequestedSize) {
  if (find_chromium().empty()) GTEST_SKIP() << "Debian's chromium is not installed (scripts/setup installs it)";
  const std::string dir = test::temp_dir(), page = write_grid_page(dir);
  render_html_png(page, dir + "/grid.png", 320, 200);
  const std::optional<PngSize> size = png_size(dir + "/grid.png");
  ASSERT_TRUE(size);
  EXPECT_EQ(size->width, 320);
  EXPECT_EQ(size->height, 200);
}

TEST(RenderHtmlPng, MissingChromiumSaysHowToInstallItAndWhereThePageIs) {
  const std::string dir = test::temp_dir(), page = write_grid_page(dir);
  const std::string message =
      test::input_error_message([&] { render_html_png(page, dir + "/x.png", 64, 64, "/no/such/chromium"); });
  EXPECT_NE(message.find("apt install chromium"), std::string::npos) << message;
  EXPECT_NE(message.find("the HTML view was written to " + page), std::string::npos) << message;
  EXPECT_FALSE(test::input_error_message([&] { render_html_png(page, dir + "/x.png", 64, 64, ""); }).empty());
  EXPECT_FALSE(fs::exists(dir + "/x.png"));
}

TEST(RenderHtmlPng, BadSizeOrMissingPageIsAnInputError) {
  const std::string dir = test::temp_dir(), page = write_grid_page(dir);
  const std::string chromium = fake_chromium(dir, "exit 0");
  for (const auto& [w, h] : {std::pair{0, 10}, {10, -1}, {10, 9000}})
    EXPECT_NE(test::input_error_message([&] { render_html_png(page, dir + "/x.png", w, h, chromium); }).find("out of range"),
              std::string::npos);
  EXPECT_NE(test::input_error_message([&] { render_html_png(dir + "/none.html", dir + "/x.png", 10, 10, chromium); })
                .find("does not exist"),
            std::string::npos);
}

TEST(RenderHtmlPng, ChromiumFailureIsANumericalErrorWithItsStderr) {
  const std::string dir = test::temp_dir(), page = write_grid_page(dir);
  const std::string chromium = fake_chromium(dir, "echo 'GPU process crashed' >&2; exit 21");
  try {
    render_html_png(page, dir + "/x.png", 64, 64, chromium);
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("exit code 21"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("GPU process crashed"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir + "/x.png"));
}

TEST(RenderHtmlPng, NoScreenshotOrTheWrongSizeIsANumericalError) {
  const std::string dir = test::temp_dir(), page = write_grid_page(dir);
  EXPECT_THROW(render_html_png(page, dir + "/x.png", 64, 64, fake_chromium(dir, "echo nothing written >&2")),
               NumericalError);
  test::write_text(dir + "/not.png", "not a png");
  EXPECT_THROW(render_html_png(page, dir + "/x.png", 64, 64, fake_screenshotter(dir, dir + "/not.png")), NumericalError);
  EXPECT_FALSE(fs::exists(dir + "/x.png"));
}

TEST(RenderHtmlPng, TheScreenshotIsCopiedToThePngPath) {
  if (find_chromium().empty()) GTEST_SKIP() << "Debian's chromium is not installed (scripts/setup installs it)";
  const std::string dir = test::temp_dir(), page = write_grid_page(dir);
  render_html_png(page, dir + "/real.png", 48, 32);   // a genuine 48×32 PNG to stand in for a screenshot
  try {
    render_html_png(page, dir + "/x.png", 64, 64, fake_screenshotter(dir, dir + "/real.png"));
    FAIL() << "a 48×32 screenshot was accepted for 64×64";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("48×32"), std::string::npos) << e.what();
  }
  render_html_png(page, dir + "/x.png", 48, 32, fake_screenshotter(dir, dir + "/real.png"));
  EXPECT_EQ(test::read_text(dir + "/x.png"), test::read_text(dir + "/real.png"));
}

}  // namespace
}  // namespace rq
