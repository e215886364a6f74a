// OFF reader on in-memory files: header variants, comments, polygons, colors, count mismatches.
#include <gtest/gtest.h>

#include "test_support.h"

#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/io/format_readers.h"

namespace rq {
namespace {

std::string off_error(const std::string& text) { return test::input_error_message([&] { read_off(text, "bad.off"); }); }

const char* kSquare =
    "OFF\n"
    "# a unit square as one quad and two triangles\n"
    "4 3 0\n"
    "\n"
    "0 0 0\n1 0 0\n1 1 0 # corner\n0 1 0\n"
    "4 0 1 2 3\n3 0 1 2\n3 0 2 3\n";

TEST(ReadOff, ReadsVerticesAndPolygons) {
  const PolygonSoup soup = read_off(kSquare, "sq.off");
  ASSERT_EQ(soup.V.rows(), 4);
  EXPECT_EQ(soup.V(2, 0), 1.0);
  EXPECT_EQ(soup.V(2, 1), 1.0);
  ASSERT_EQ(soup.faces.size(), 3u);
  EXPECT_EQ(soup.faces[0], (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(soup.faces[2], (std::vector<int>{0, 2, 3}));
}

TEST(ReadOff, AcceptsCountsOnTheHeaderLineAndCrlf) {
  const PolygonSoup soup = read_off("OFF 3 1 0\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n", "t.off");
  EXPECT_EQ(soup.V.rows(), 3);
  EXPECT_EQ(soup.faces.size(), 1u);
}

TEST(ReadOff, AcceptsAMissingHeader) {
  const PolygonSoup soup = read_off("3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "t.off");
  EXPECT_EQ(soup.V.rows(), 3);
}

TEST(ReadOff, IgnoresNormalsAndColors) {
  const PolygonSoup soup = read_off(
      "CNOFF\n3 1 0\n0 0 0 0 0 1 255 0 0\n1 0 0 0 0 1 0 255 0\n0 1 0 0 0 1 0 0 255\n3 0 1 2 0.5 0.5 0.5\n",
      "c.off");
  EXPECT_EQ(soup.V(1, 0), 1.0);
  EXPECT_EQ(soup.V(1, 2), 0.0);
  EXPECT_EQ(soup.faces[0], (std::vector<int>{0, 1, 2}));
}

TEST(ReadOff, MalformedInputNamesFileAndLine) {
  EXPECT_EQ(off_error(""), "bad.off: the file is empty (expected an OFF header)");
  EXPECT_EQ(off_error("PLY\n"), "bad.off line 1: expected an OFF header, found 'PLY'");
  EXPECT_EQ(off_error("4OFF\n1 0 0\n"),
            "bad.off line 1: OFF variant '4OFF' is not supported (use plain 3-D OFF)");
  EXPECT_EQ(off_error("OFF\n"), "bad.off: the file ends after the OFF header (expected \"V F E\" counts)");
  EXPECT_EQ(off_error("OFF\n3\n"), "bad.off line 2: expected the face count after the OFF header (\"V F E\")");
  EXPECT_EQ(off_error("OFF\n-3 1 0\n"), "bad.off line 2: the vertex count '-3' is not a non-negative integer");
  EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n"),
            "bad.off line 4: expected 3 coordinates, found 2");
  EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 x\n3 0 1 2\n"),
            "bad.off line 5: non-numeric coordinate 'x'");
  EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 0\n"),
            "bad.off: the file ends after 2 of the 3 vertices announced on line 2");
  EXPECT_EQ(off_error("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
            "bad.off: the file ends after 1 of the 2 faces announced on line 2");
  EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n"),
            "bad.off line 7: unexpected data after the 1 faces announced on line 2 (fix the counts)");
  EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n"),
            "bad.off line 6: face announces 4 vertices, found 3");
  EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n"),
            "bad.off line 6: face has 2 vertices (a face needs at least 3)");
  EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 two\n"),
            "bad.off line 6: vertex index 'two' is not an integer");
  EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 4294967296\n"),
            "bad.off line 6: vertex index 4294967296 is too large");
  EXPECT_EQ(off_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\nthree 0 1 2\n"),
            "bad.off line 6: face size 'three' is not an integer");
  const std::string overcounted = "OFF\n1000000 1 0\n0 0 0\n";
  EXPECT_EQ(off_error(overcounted),
            "bad.off line 2: the header announces 1000000 vertices and 1 faces, more than a file of " +
                std::to_string(overcounted.size()) + " bytes can hold (fix the counts)");
}

}  // namespace
}  // namespace rq
