// PLY header model and parser (Turk's PLY format: ascii / binary_little_endian / binary_big_endian).
#pragma once
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace rq {

/// The scalar types a PLY property may have (both the classic and the sized names map here).
enum class PlyScalar { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

/// Size in bytes of a PLY scalar in binary files.
std::size_t ply_scalar_size(PlyScalar type);
/// True for the integer PLY scalar types.
bool ply_scalar_is_integer(PlyScalar type);

/// One property of an element: a scalar, or a list (a count of count_type, then values).
struct PlyProperty {
  std::string name;
  bool is_list = false;
  PlyScalar count_type = PlyScalar::UInt8;  // lists only
  PlyScalar value_type = PlyScalar::Float32;
};

/// One element block ("vertex", "face", or anything else), with its instance count.
struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
  /// Index of the property called `name`, or -1.
  int property_index(std::string_view name) const;
};

enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

/// A parsed header and where the data after "end_header" begins.
struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  std::size_t body_offset = 0;  // byte offset of the first data byte
  int header_lines = 0;         // lines up to and including "end_header"
};

/// Parses the header at the start of `bytes`; throws InputError naming `file` and the line.
PlyHeader parse_ply_header(std::string_view bytes, const std::string& file);

}  // namespace rq
