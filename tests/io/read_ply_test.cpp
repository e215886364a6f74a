// PLY reader: ascii and binary bodies written here, mixed property types, skipped elements, errors.
#include <gtest/gtest.h>

#include "test_support.h"

#include <cstdint>
#include <cstring>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/io/byte_reader.h"
#include "ricciquad/io/format_readers.h"

namespace rq {
namespace {

std::string ply_error(const std::string& bytes) { return test::input_error_message([&] { read_ply(bytes, "bad.ply"); }); }

/// Appends binary values in a chosen byte order (independent of ByteReader).
struct BinaryWriter {
  bool big_endian;
  std::string bytes;
  template <typename T>
  void put(T value) {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    if (big_endian != (native_byte_order() == ByteOrder::Big))
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
    bytes.append(reinterpret_cast<const char*>(raw), sizeof(T));
  }
};

// Vertex: double x, uchar red, float y, short z (any numeric type); an "edge" element to skip
// before the faces; faces with a texcoord list to skip and a uint32 index list.
const char* kMixedHeader =
    "element vertex 4\nproperty double x\nproperty uchar red\nproperty float y\nproperty int16 z\n"
    "element edge 1\nproperty int vertex1\nproperty int vertex2\n"
    "element face 2\nproperty list uchar float texcoord\nproperty list uint16 uint32 vertex_indices\nproperty "
    "uchar flags\n"
    "end_header\n";

std::string mixed_binary_ply(bool big_endian) {
  BinaryWriter w{big_endian, std::string("ply\nformat ") +
                                 (big_endian ? "binary_big_endian" : "binary_little_endian") +
                                 " 1.0\ncomment test\n" + kMixedHeader};
  const double xs[4] = {0.1, 1.0, 1.0, 0.0};
  const float ys[4] = {0.0f, 0.0f, 1.5f, 1.0f};
  for (int v = 0; v < 4; ++v) {
    w.put(xs[v]);
    w.put<std::uint8_t>(200);
    w.put(ys[v]);
    w.put<std::int16_t>(static_cast<std::int16_t>(-v));
  }
  w.put<std::int32_t>(0);
  w.put<std::int32_t>(1);
  // face 0: texcoord list of 2 floats, quad 0 1 2 3; face 1: empty texcoord list, triangle 3 2 0
  w.put<std::uint8_t>(2);
  w.put(0.5f);
  w.put(0.25f);
  w.put<std::uint16_t>(4);
  for (std::uint32_t i : {0u, 1u, 2u, 3u}) w.put(i);
  w.put<std::uint8_t>(9);
  w.put<std::uint8_t>(0);
  w.put<std::uint16_t>(3);
  for (std::uint32_t i : {3u, 2u, 0u}) w.put(i);
  w.put<std::uint8_t>(9);
  return w.bytes;
}

void expect_mixed_geometry(const PolygonSoup& soup) {
  ASSERT_EQ(soup.V.rows(), 4);
  EXPECT_EQ(soup.V(0, 0), 0.1);  // double read bit-exactly
  EXPECT_EQ(soup.V(2, 1), 1.5);
  EXPECT_EQ(soup.V(3, 2), -3.0);
  ASSERT_EQ(soup.faces.size(), 2u);
  EXPECT_EQ(soup.faces[0], (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(soup.faces[1], (std::vector<int>{3, 2, 0}));
  EXPECT_FALSE(soup.from_stl);
}

TEST(ReadPly, BinaryLittleEndianWithMixedTypes) {
  expect_mixed_geometry(read_ply(mixed_binary_ply(false), "le.ply"));
}

TEST(ReadPly, BinaryBigEndianWithMixedTypes) {
  expect_mixed_geometry(read_ply(mixed_binary_ply(true), "be.ply"));
}

TEST(ReadPly, AsciiWithMixedTypesAndVertexIndexName) {
  const std::string text =
      std::string("ply\r\nformat ascii 1.0\r\n") + kMixedHeader +
      "0.1 200 0 0\n1 200 0 -1\n1 200 1.5 -2\n0 200 1 -3\n0 1\n2 0.5 0.25 4 0 1 2 3 9\n0 3 3 2 0 9\n";
  expect_mixed_geometry(read_ply(text, "a.ply"));
  const PolygonSoup soup = read_ply(
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_index\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
      "b.ply");
  EXPECT_EQ(soup.faces[0], (std::vector<int>{0, 1, 2}));
}

TEST(ReadPly, PointCloudHasNoFaces) {
  const PolygonSoup soup = read_ply(
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float "
      "z\nend_header\n1 2 3\n",
      "p.ply");
  EXPECT_EQ(soup.V.rows(), 1);
  EXPECT_TRUE(soup.faces.empty());
}

const std::string kTriangleHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";

TEST(ReadPly, MalformedAsciiNamesFileLineAndElement) {
  EXPECT_EQ(ply_error(kTriangleHeader + "0 0 0\n1 0 0\n0 x 0\n3 0 1 2\n"),
            "bad.ply line 12: vertex 2 of 3: non-numeric value 'x'");
  EXPECT_EQ(ply_error(kTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n"),
            "bad.ply line 13: face 0 of 1: expected an integer, found '1.5'");
  EXPECT_EQ(ply_error(kTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n"),
            "bad.ply: the file ends inside face 0 of 1 (the header's counts do not match the data)");
  EXPECT_EQ(ply_error(kTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n"),
            "bad.ply: unexpected data after the last element (the header's counts do not match the data)");
  EXPECT_EQ(ply_error(kTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n2 0 1\n"),
            "bad.ply line 13: face 0 of 1: face has 2 vertices (a face needs at least 3)");
}

TEST(ReadPly, MissingGeometryPropertiesAreNamed) {
  EXPECT_EQ(
      ply_error(
          "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n"),
      "bad.ply: the PLY vertex element has no scalar property 'z'");
  EXPECT_EQ(
      ply_error("ply\nformat ascii 1.0\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n"),
      "bad.ply: the PLY header declares no 'vertex' element");
  EXPECT_EQ(
      ply_error(
          "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\n"
          "element face 0\nproperty list uchar float vertex_indices\nend_header\n"),
      "bad.ply: the PLY face element has no integer list property 'vertex_indices' (or 'vertex_index')");
}

TEST(ReadPly, TruncatedBinaryNamesTheElement) {
  const std::string whole = mixed_binary_ply(false);
  const std::string message = ply_error(whole.substr(0, whole.size() - 5));
  EXPECT_EQ(message.rfind("bad.ply: truncated binary data in face 1 of 2 (the file ends at byte ", 0), 0u)
      << message;
  EXPECT_EQ(ply_error(whole + "x"),
            "bad.ply: unexpected data after the last element (the header's counts do not match the data)");
}

TEST(ReadPly, EveryTruncationOfABinaryFileIsAnInputError) {
  for (bool big_endian : {false, true}) {
    const std::string whole = mixed_binary_ply(big_endian);
    for (std::size_t size = 0; size < whole.size(); ++size)
      EXPECT_THROW(read_ply(whole.substr(0, size), "cut.ply"), InputError) << size;
  }
}

TEST(ReadPly, ImpossibleCountsAreRefusedBeforeAllocating) {
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\nproperty float "
      "y\nproperty float z\n"
      "end_header\n";
  EXPECT_EQ(ply_error(header + "0000"),
            "bad.ply: vertex 0 of 2000000000 (byte " + std::to_string(header.size()) +
                "): the header announces more instances than the data can hold (fix the counts)");
}

}  // namespace
}  // namespace rq
