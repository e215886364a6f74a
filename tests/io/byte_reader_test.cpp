// Bounds-checked little/big-endian value reading.
#include "ricciquad/io/byte_reader.h"

#include <gtest/gtest.h>

#include <string>

namespace rq {
namespace {

TEST(ByteReader, ReadsBothByteOrders) {
  const std::string bytes("\x01\x02\x03\x04", 4);
  std::uint32_t value = 0;
  ByteReader little(bytes, ByteOrder::Little);
  ASSERT_TRUE(little.read(value));
  EXPECT_EQ(value, 0x04030201u);
  ByteReader big(bytes, ByteOrder::Big);
  ASSERT_TRUE(big.read(value));
  EXPECT_EQ(value, 0x01020304u);
}

TEST(ByteReader, ReadsBigEndianDouble) {
  const std::string bytes("\x3f\xf8\0\0\0\0\0\0", 8);  // 1.5 in IEEE 754 binary64, big-endian
  double value = 0;
  ByteReader reader(bytes, ByteOrder::Big);
  ASSERT_TRUE(reader.read(value));
  EXPECT_EQ(value, 1.5);
  EXPECT_EQ(reader.remaining(), 0u);
}

TEST(ByteReader, RefusesToReadOrSkipPastTheEnd) {
  const std::string bytes("\x01\x02\x03", 3);
  ByteReader reader(bytes, ByteOrder::Little);
  std::uint32_t value = 7;
  EXPECT_FALSE(reader.read(value));
  EXPECT_EQ(value, 7u);
  EXPECT_EQ(reader.position(), 0u);
  EXPECT_FALSE(reader.skip(4));
  EXPECT_TRUE(reader.skip(2));
  std::uint8_t last = 0;
  ASSERT_TRUE(reader.read(last));
  EXPECT_EQ(last, 3);
  EXPECT_FALSE(reader.read(last));
}

}  // namespace
}  // namespace rq
