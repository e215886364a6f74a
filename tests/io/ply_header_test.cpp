// PLY header parsing: formats, element/property declarations (scalar and list), errors.
#include "ricciquad/io/ply_header.h"

#include <gtest/gtest.h>

#include "test_support.h"

#include "ricciquad/core/error.h"

namespace rq {
namespace {

std::string header_error(const std::string& text) { return test::input_error_message([&] { parse_ply_header(text, "bad.ply"); }); }

TEST(PlyHeader, ParsesElementsPropertiesAndBodyOffset) {
  const std::string text =
      "ply\r\nformat binary_big_endian 1.0\r\ncomment hi\r\nobj_info x\r\nelement vertex 8\r\n"
      "property float32 x\r\nproperty uchar red\r\nelement face 6\r\nproperty list uint8 int32 "
      "vertex_indices\r\n"
      "end_header\r\nDATA";
  const PlyHeader header = parse_ply_header(text, "t.ply");
  EXPECT_EQ(header.format, PlyFormat::BinaryBigEndian);
  ASSERT_EQ(header.elements.size(), 2u);
  EXPECT_EQ(header.elements[0].name, "vertex");
  EXPECT_EQ(header.elements[0].count, 8);
  ASSERT_EQ(header.elements[0].properties.size(), 2u);
  EXPECT_EQ(header.elements[0].properties[0].value_type, PlyScalar::Float32);
  EXPECT_EQ(header.elements[0].property_index("red"), 1);
  EXPECT_EQ(header.elements[0].property_index("y"), -1);
  const PlyProperty& list = header.elements[1].properties[0];
  EXPECT_TRUE(list.is_list);
  EXPECT_EQ(list.count_type, PlyScalar::UInt8);
  EXPECT_EQ(list.value_type, PlyScalar::Int32);
  EXPECT_EQ(text.substr(header.body_offset), "DATA");
  EXPECT_EQ(header.header_lines, 10);
}

TEST(PlyHeader, ScalarSizes) {
  EXPECT_EQ(ply_scalar_size(PlyScalar::Int8), 1u);
  EXPECT_EQ(ply_scalar_size(PlyScalar::UInt16), 2u);
  EXPECT_EQ(ply_scalar_size(PlyScalar::Float32), 4u);
  EXPECT_EQ(ply_scalar_size(PlyScalar::UInt32), 4u);
  EXPECT_EQ(ply_scalar_size(PlyScalar::Float64), 8u);
  EXPECT_TRUE(ply_scalar_is_integer(PlyScalar::UInt32));
  EXPECT_FALSE(ply_scalar_is_integer(PlyScalar::Float64));
}

TEST(PlyHeader, MalformedHeadersNameFileAndLine) {
  EXPECT_EQ(header_error("OFF\n"), "bad.ply: not a PLY file (the first line must be 'ply')");
  EXPECT_EQ(header_error("ply\nformat ascii 1.0\nelement vertex 3\n"),
            "bad.ply: the PLY header has no 'end_header' line");
  EXPECT_EQ(header_error("ply\nformat utf8 1.0\nend_header\n"),
            "bad.ply line 2: unknown PLY format 'utf8' (use ascii, binary_little_endian or binary_big_endian)");
  EXPECT_EQ(header_error("ply\nelement vertex 3\nend_header\n"),
            "bad.ply line 3: the header has no 'format' line");
  EXPECT_EQ(header_error("ply\nformat ascii 1.0\nelement vertex -1\nend_header\n"),
            "bad.ply line 3: expected 'element <name> <count>' with a non-negative count");
  EXPECT_EQ(header_error("ply\nformat ascii 1.0\nproperty float x\nend_header\n"),
            "bad.ply line 3: property declared before any element");
  EXPECT_EQ(header_error("ply\nformat ascii 1.0\nelement vertex 1\nproperty real x\nend_header\n"),
            "bad.ply line 4: unknown PLY type 'real' (use char uchar short ushort int uint float double)");
  EXPECT_EQ(header_error(
                "ply\nformat ascii 1.0\nelement face 1\nproperty list float int vertex_indices\nend_header\n"),
            "bad.ply line 4: a list count must have an integer type");
  EXPECT_EQ(header_error("ply\nformat ascii 1.0\nelement vertex 1\nproperty float\nend_header\n"),
            "bad.ply line 4: property declaration is missing its name");
  EXPECT_EQ(header_error("ply\nformat ascii 1.0\nbogus\nend_header\n"),
            "bad.ply line 3: unknown PLY header keyword 'bogus'");
}

}  // namespace
}  // namespace rq
