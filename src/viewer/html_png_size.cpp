// The size of a PNG image from its IHDR chunk (PNG specification §5.2 signature, §11.2.2 IHDR).
#include <array>
#include <cstdint>
#include <fstream>

#include "ricciquad/viewer/html_view.h"

namespace rq {

namespace {

std::uint32_t big_endian(const unsigned char* bytes) {
  return (std::uint32_t{bytes[0]} << 24) | (std::uint32_t{bytes[1]} << 16) | (std::uint32_t{bytes[2]} << 8) | bytes[3];
}

}  // namespace

std::optional<PngSize> png_size(const std::string& path) {
  // signature (8 bytes), then the first chunk: length 13, type "IHDR", width, height.
  static constexpr std::array<unsigned char, 16> expected = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n',
                                                             0, 0, 0, 13, 'I', 'H', 'D', 'R'};
  std::array<unsigned char, 24> head{};
  std::ifstream in(path, std::ios::binary);
  if (!in.read(reinterpret_cast<char*>(head.data()), head.size())) return std::nullopt;
  for (std::size_t i = 0; i < expected.size(); ++i)
    if (head[i] != expected[i]) return std::nullopt;
  const std::uint32_t width = big_endian(&head[16]), height = big_endian(&head[20]);
  if (width == 0 || height == 0 || width > 0x7fffffffu || height > 0x7fffffffu) return std::nullopt;   // §11.2.2
  return PngSize{static_cast<int>(width), static_cast<int>(height)};
}

}  // namespace rq
