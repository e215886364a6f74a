// Bounds-checked reading of little- or big-endian binary values (binary PLY and STL).
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <type_traits>
#include <utility>

namespace rq {

enum class ByteOrder { Little, Big };

/// The byte order of the machine running the program.
ByteOrder native_byte_order();

/// Reads fixed-size arithmetic values from a byte buffer in a given byte order; never reads
/// past the end (read() returns false instead).
class ByteReader {
 public:
  ByteReader(std::string_view data, ByteOrder order) : data_(data), swap_(order != native_byte_order()) {}
  /// Reads one value of type T (an integer or floating-point type); false when too few bytes remain.
  template <typename T>
  bool read(T& value) {
    static_assert(std::is_arithmetic_v<T>, "ByteReader reads arithmetic values");
    if (remaining() < sizeof(T)) return false;
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, data_.data() + position_, sizeof(T));
    if (swap_)
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
    std::memcpy(&value, bytes, sizeof(T));
    position_ += sizeof(T);
    return true;
  }
  /// Skips n bytes; false (and no move) when fewer remain.
  bool skip(std::size_t n);
  std::size_t position() const { return position_; }
  std::size_t remaining() const { return data_.size() - position_; }

 private:
  std::string_view data_;
  std::size_t position_ = 0;
  bool swap_;
};

}  // namespace rq
