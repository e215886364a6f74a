// Byte-order detection and skipping for ByteReader.
#include "ricciquad/io/byte_reader.h"

namespace rq {

ByteOrder native_byte_order() {
  const std::uint16_t probe = 1;
  unsigned char first;
  std::memcpy(&first, &probe, 1);
  return first == 1 ? ByteOrder::Little : ByteOrder::Big;
}

bool ByteReader::skip(std::size_t n) {
  if (remaining() < n) return false;
  position_ += n;
  return true;
}

}  // namespace rq
