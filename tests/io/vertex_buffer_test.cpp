// Position accumulation and "x y z" parsing shared by the readers.
#include "ricciquad/io/vertex_buffer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rq {
namespace {

TEST(VertexBuffer, GivesRowsInInsertionOrder) {
  VertexBuffer positions;
  positions.add({1, 2, 3});
  positions.add({4, 5, 6});
  const Eigen::MatrixXd V = positions.matrix();
  ASSERT_EQ(V.rows(), 2);
  ASSERT_EQ(V.cols(), 3);
  EXPECT_EQ(V(0, 2), 3);
  EXPECT_EQ(V(1, 0), 4);
  EXPECT_EQ(positions.size(), 2);
  EXPECT_EQ(VertexBuffer().matrix().rows(), 0);
}

TEST(ReadCoordinates, ReadsThreeAndLeavesTheRest) {
  TokenScanner tokens("1 -2.5 nan 0.5 0.5");
  const auto p = read_coordinates(tokens, "m.off", 3);
  EXPECT_EQ(p[0], 1);
  EXPECT_EQ(p[1], -2.5);
  EXPECT_TRUE(std::isnan(p[2]));
  std::string_view rest;
  ASSERT_TRUE(tokens.next(rest));
  EXPECT_EQ(rest, "0.5");
}

TEST(ReadCoordinates, ReportsMissingAndMalformedValues) {
  TokenScanner two("1 2");
  try {
    read_coordinates(two, "bunny.off", 12);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "bunny.off line 12: expected 3 coordinates, found 2");
  }
  TokenScanner bad("1 2 3..4");
  EXPECT_THROW(read_coordinates(bad, "m.obj", 1), InputError);
}

}  // namespace
}  // namespace rq
