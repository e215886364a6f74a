// PNG size from the IHDR chunk (src/render/html_png_size.cpp).
#include <gtest/gtest.h>

#include <string>

#include "ricciquad/viewer/html_view.h"
#include "test_support.h"

namespace rq {
namespace {

/// The signature and IHDR chunk of a width×height 8-bit RGBA PNG (the CRC is not checked).
std::string png_head(unsigned width, unsigned height) {
  std::string bytes = "\x89PNG\r\n\x1a\n";
  bytes += std::string("\0\0\0\x0d", 4) + "IHDR";
  for (const unsigned x : {width, height})
    for (int shift = 24; shift >= 0; shift -= 8) bytes += static_cast<char>((x >> shift) & 0xff);
  bytes += std::string("\x08\x06\0\0\0", 5) + std::string(4, '\0');
  return bytes;
}

TEST(PngSize, ReadsWidthAndHeightFromTheHeader) {
  const std::string path = test::temp_dir() + "/a.png";
  test::write_text(path, png_head(70000, 3));
  const std::optional<PngSize> size = png_size(path);
  ASSERT_TRUE(size);
  EXPECT_EQ(size->width, 70000);
  EXPECT_EQ(size->height, 3);
}

TEST(PngSize, NothingForAFileThatIsNotAPng) {
  const std::string dir = test::temp_dir();
  test::write_text(dir + "/text.png", "<svg xmlns='http://www.w3.org/2000/svg'/>");
  EXPECT_FALSE(png_size(dir + "/text.png"));
  test::write_text(dir + "/short.png", png_head(10, 10).substr(0, 20));
  EXPECT_FALSE(png_size(dir + "/short.png"));
  std::string no_ihdr = png_head(10, 10);
  no_ihdr[12] = 'I', no_ihdr[13] = 'D', no_ihdr[14] = 'A', no_ihdr[15] = 'T';
  test::write_text(dir + "/idat.png", no_ihdr);
  EXPECT_FALSE(png_size(dir + "/idat.png"));
  test::write_text(dir + "/zero.png", png_head(0, 10));
  EXPECT_FALSE(png_size(dir + "/zero.png"));
  EXPECT_FALSE(png_size(dir + "/missing.png"));
}

}  // namespace
}  // namespace rq
