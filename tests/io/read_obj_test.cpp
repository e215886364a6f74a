// OBJ reader on in-memory files: every face-corner form, relative indices, ignored records, errors.
#include <gtest/gtest.h>

#include "test_support.h"

#include <cmath>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/io/format_readers.h"

namespace rq {
namespace {

/// The InputError message read_obj gives for `text`, or "" when it reads fine.
std::string obj_error(const std::string& text) { return test::input_error_message([&] { read_obj(text, "bad.obj"); }); }

TEST(ReadObj, ReadsEveryCornerFormAndKeepsPolygons) {
  const PolygonSoup soup = read_obj(
      "# square and a triangle\n"
      "mtllib m.mtl\no thing\ng group\ns off\nusemtl red\n"
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0 1.0\n"
      "vt 0 0\nvt 1 0\nvn 0 0 1\n"
      "f 1 2 3 4\n"
      "f 1/1 2/2 3/1\n"
      "f 1/1/1 2/2/1 3/1/1\n"
      "f 1//1 3//1 4//1\n",
      "m.obj");
  ASSERT_EQ(soup.V.rows(), 4);
  EXPECT_EQ(soup.V(3, 1), 1.0);
  ASSERT_EQ(soup.faces.size(), 4u);
  EXPECT_EQ(soup.faces[0], (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(soup.faces[1], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(soup.faces[2], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(soup.faces[3], (std::vector<int>{0, 2, 3}));
  EXPECT_FALSE(soup.from_stl);
  EXPECT_TRUE(soup.warnings.messages.empty());
}

TEST(ReadObj, ResolvesNegativeIndicesAgainstVerticesSoFar) {
  const PolygonSoup soup = read_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nf -4 -1 -2/-1\n", "m.obj");
  ASSERT_EQ(soup.faces.size(), 2u);
  EXPECT_EQ(soup.faces[0], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(soup.faces[1], (std::vector<int>{0, 3, 2}));
}

TEST(ReadObj, HandlesCrlfCommentsAndBlankLines) {
  const PolygonSoup soup =
      read_obj("v 0 0 0\r\n\r\nv 1 0 0 # x axis\r\nv 0 1 0\r\n   \r\nf 1 2 3\r\n", "m.obj");
  EXPECT_EQ(soup.V.rows(), 3);
  EXPECT_EQ(soup.V(1, 0), 1.0);
  ASSERT_EQ(soup.faces.size(), 1u);
  EXPECT_EQ(soup.faces[0], (std::vector<int>{0, 1, 2}));
}

TEST(ReadObj, KeepsNonFiniteCoordinatesForValidation) {
  const PolygonSoup soup = read_obj("v nan 0 inf\n", "m.obj");
  EXPECT_TRUE(std::isnan(soup.V(0, 0)));
  EXPECT_TRUE(std::isinf(soup.V(0, 2)));
}

TEST(ReadObj, KeepsOutOfRangePositiveIndicesForValidation) {
  const PolygonSoup soup = read_obj("v 0 0 0\nf 1 2 9\n", "m.obj");
  EXPECT_EQ(soup.faces[0], (std::vector<int>{0, 1, 8}));
}

TEST(ReadObj, WarnsOnceAboutAnUnknownRecord) {
  const PolygonSoup soup = read_obj("v 0 0 0\nfoo 1\nfoo 2\n", "m.obj");
  ASSERT_EQ(soup.warnings.messages.size(), 1u);
  EXPECT_NE(soup.warnings.messages[0].find("m.obj line 2"), std::string::npos);
  EXPECT_NE(soup.warnings.messages[0].find("'foo'"), std::string::npos);
}

TEST(ReadObj, EmptyFileGivesEmptySoup) {
  const PolygonSoup soup = read_obj("", "m.obj");
  EXPECT_EQ(soup.V.rows(), 0);
  EXPECT_EQ(soup.V.cols(), 3);
  EXPECT_TRUE(soup.faces.empty());
}

TEST(ReadObj, MalformedInputNamesFileAndLine) {
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 2\n"), "bad.obj line 2: expected 3 coordinates, found 2");
  EXPECT_EQ(obj_error("v 0 zero 0\n"), "bad.obj line 1: non-numeric coordinate 'zero'");
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n"),
            "bad.obj line 4: face corner 'x' does not start with a vertex index");
  EXPECT_EQ(obj_error("v 0 0 0\nf 0 1 1\n"),
            "bad.obj line 2: vertex index 0 is invalid (OBJ indices start at 1)");
  EXPECT_EQ(obj_error("v 0 0 0\nf 1 -2 1\n"),
            "bad.obj line 2: relative vertex index -2 points before the first vertex (only 1 defined so far)");
  EXPECT_EQ(obj_error("v 0 0 0\nv 0 0 0\nf 1 2\n"),
            "bad.obj line 3: face has 2 vertices (a face needs at least 3)");
  EXPECT_EQ(obj_error("v 0 0 0\nf 1 2 99999999999\n"), "bad.obj line 2: vertex index 99999999999 is too large");
  EXPECT_EQ(obj_error("v 0 0 0\nf /1 1 1\n"),
            "bad.obj line 2: face corner '/1' does not start with a vertex index");
}

}  // namespace
}  // namespace rq
