// STL reader: binary (also when its header begins with "solid") and ASCII files written here.
#include <gtest/gtest.h>

#include "test_support.h"

#include <cstdint>
#include <cstring>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/io/format_readers.h"

namespace rq {
namespace {

std::string stl_error(const std::string& bytes) { return test::input_error_message([&] { read_stl(bytes, "bad.stl"); }); }

void put_le32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xff);
}

void put_float(std::string& out, float f) {
  std::uint32_t bits;
  std::memcpy(&bits, &f, 4);
  put_le32(out, bits);
}

/// Binary STL of two triangles sharing an edge, with an 80-byte header starting with `header`.
std::string binary_stl(const std::string& header) {
  std::string out = header;
  out.resize(80, ' ');
  put_le32(out, 2);
  const float corners[2][9] = {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {1, 0, 0, 1, 1, 0, 0, 1, 0.25f}};
  for (const auto& triangle : corners) {
    for (int k = 0; k < 3; ++k) put_float(out, k == 2 ? 1.0f : 0.0f);  // normal
    for (float c : triangle) put_float(out, c);
    out += std::string(2, '\0');  // attribute
  }
  return out;
}

void expect_two_triangles(const PolygonSoup& soup) {
  EXPECT_TRUE(soup.from_stl);
  ASSERT_EQ(soup.V.rows(), 6);  // three fresh vertices per triangle: welding is validation's job
  ASSERT_EQ(soup.faces.size(), 2u);
  EXPECT_EQ(soup.faces[0], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(soup.faces[1], (std::vector<int>{3, 4, 5}));
  EXPECT_EQ(soup.V(1, 0), 1.0);
  EXPECT_EQ(soup.V(4, 1), 1.0);
  EXPECT_EQ(soup.V(5, 2), 0.25);
}

TEST(ReadStl, Binary) { expect_two_triangles(read_stl(binary_stl("made by a test"), "b.stl")); }

TEST(ReadStl, BinaryWhoseHeaderBeginsWithSolid) {
  expect_two_triangles(read_stl(binary_stl("solid part"), "b.stl"));
}

TEST(ReadStl, Ascii) {
  const std::string text =
      "solid part\r\n"
      "  facet normal 0 0 1\r\n    outer loop\r\n      vertex 0 0 0\r\n      vertex 1 0 0\r\n      vertex 0 1 "
      "0\r\n"
      "    endloop\r\n  endfacet\r\n"
      "  facet normal 0 0 1\n    outer loop\n      vertex 1 0 0\n      vertex 1 1 0\n      vertex 0 1 0.25\n"
      "    endloop\n  endfacet\n"
      "endsolid part\n";
  expect_two_triangles(read_stl(text, "a.stl"));
}

TEST(ReadStl, TruncatedBinaryIsAnError) {
  const std::string whole = binary_stl("x");
  EXPECT_EQ(
      stl_error(whole.substr(0, whole.size() - 1)),
      "bad.stl: truncated binary STL: the header announces 2 triangles (184 bytes) but the file has 183 bytes");
  EXPECT_EQ(stl_error("abc"),
            "bad.stl: truncated STL (3 bytes: neither ASCII 'solid ...' nor an 84-byte binary header)");
}

TEST(ReadStl, EveryTruncationOfABinaryFileIsAnInputError) {
  const std::string whole = binary_stl("x");
  for (std::size_t size = 0; size < whole.size(); ++size)
    EXPECT_THROW(read_stl(whole.substr(0, size), "cut.stl"), InputError) << size;
}

TEST(ReadStl, MalformedAsciiNamesTheLine) {
  EXPECT_EQ(stl_error("solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0\n"),
            "bad.stl line 5: expected 3 coordinates, found 2");
  EXPECT_EQ(
      stl_error("solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\n"),
      "bad.stl line 7: facet begun on line 2 has 2 vertices (STL facets are triangles)");
  EXPECT_EQ(stl_error("solid s\nfacet normal 0 0 1\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\n"),
            "bad.stl line 6: facet begun on line 2 has more than 3 vertices (STL facets are triangles)");
  EXPECT_EQ(stl_error("solid s\nvertex 0 0 0\n"), "bad.stl line 2: 'vertex' outside a facet");
  EXPECT_EQ(stl_error("solid s\nfacet normal 0 0 1\nfacet normal 0 0 1\n"),
            "bad.stl line 3: 'facet' inside the facet begun on line 2 (missing 'endfacet')");
  EXPECT_EQ(stl_error("solid s\nendfacet\n"), "bad.stl line 2: 'endfacet' without 'facet'");
  EXPECT_EQ(stl_error("solid s\nfacet normal 0 0 1\nvertex 0 0 0\n"),
            "bad.stl: the file ends inside the facet begun on line 2");
  EXPECT_EQ(stl_error("solid s\nbanana\n"), "bad.stl line 2: unexpected ASCII STL keyword 'banana'");
  EXPECT_EQ(stl_error("solid s\nfacet normal 0 0 1\nvertex 0 0 0,5\n"),
            "bad.stl line 3: non-numeric coordinate '0,5'");
}

}  // namespace
}  // namespace rq
