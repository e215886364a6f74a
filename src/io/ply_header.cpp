// PLY header parsing: magic, format line, element and property declarations, end_header.
#include "ricciquad/io/ply_header.h"

#include <utility>

#include "ricciquad/io/text_scanner.h"

namespace rq {

namespace {

bool scalar_from_name(std::string_view name, PlyScalar& type) {
  static const std::pair<std::string_view, PlyScalar> names[] = {
      {"char", PlyScalar::Int8},      {"int8", PlyScalar::Int8},       {"uchar", PlyScalar::UInt8},
      {"uint8", PlyScalar::UInt8},    {"short", PlyScalar::Int16},     {"int16", PlyScalar::Int16},
      {"ushort", PlyScalar::UInt16},  {"uint16", PlyScalar::UInt16},   {"int", PlyScalar::Int32},
      {"int32", PlyScalar::Int32},    {"uint", PlyScalar::UInt32},     {"uint32", PlyScalar::UInt32},
      {"float", PlyScalar::Float32},  {"float32", PlyScalar::Float32}, {"double", PlyScalar::Float64},
      {"float64", PlyScalar::Float64}};
  for (const auto& [n, t] : names)
    if (n == name) {
      type = t;
      return true;
    }
  return false;
}

PlyScalar read_scalar_type(TokenScanner& tokens, const std::string& file, int line) {
  std::string_view token;
  PlyScalar type{};
  if (!tokens.next(token)) throw error_at_line(file, line, "property declaration is missing its type");
  if (!scalar_from_name(token, type))
    throw error_at_line(
        file, line,
        "unknown PLY type " + quoted_token(token) + " (use char uchar short ushort int uint float double)");
  return type;
}

PlyProperty read_property(TokenScanner& tokens, const std::string& file, int line) {
  PlyProperty property;
  TokenScanner probe = tokens;
  std::string_view token;
  if (probe.next(token) && token == "list") {
    tokens = probe;
    property.is_list = true;
    property.count_type = read_scalar_type(tokens, file, line);
    if (!ply_scalar_is_integer(property.count_type))
      throw error_at_line(file, line, "a list count must have an integer type");
  }
  property.value_type = read_scalar_type(tokens, file, line);
  if (!tokens.next(token)) throw error_at_line(file, line, "property declaration is missing its name");
  property.name = std::string(token);
  return property;
}

PlyFormat read_format(TokenScanner& tokens, const std::string& file, int line) {
  std::string_view token;
  tokens.next(token);
  if (token == "ascii") return PlyFormat::Ascii;
  if (token == "binary_little_endian") return PlyFormat::BinaryLittleEndian;
  if (token == "binary_big_endian") return PlyFormat::BinaryBigEndian;
  throw error_at_line(
      file, line,
      "unknown PLY format " + quoted_token(token) + " (use ascii, binary_little_endian or binary_big_endian)");
}

}  // namespace

std::size_t ply_scalar_size(PlyScalar type) {
  switch (type) {
    case PlyScalar::Int8:
    case PlyScalar::UInt8:
      return 1;
    case PlyScalar::Int16:
    case PlyScalar::UInt16:
      return 2;
    case PlyScalar::Int32:
    case PlyScalar::UInt32:
    case PlyScalar::Float32:
      return 4;
    case PlyScalar::Float64:
      return 8;
  }
  return 8;
}

bool ply_scalar_is_integer(PlyScalar type) { return type != PlyScalar::Float32 && type != PlyScalar::Float64; }

int PlyElement::property_index(std::string_view wanted) const {
  for (std::size_t i = 0; i < properties.size(); ++i)
    if (properties[i].name == wanted) return static_cast<int>(i);
  return -1;
}

PlyHeader parse_ply_header(std::string_view bytes, const std::string& file) {
  LineScanner lines(bytes, /*strip_comments=*/false);
  std::string_view line, keyword;
  if (!lines.next(line) || line != "ply")
    throw InputError(file + ": not a PLY file (the first line must be 'ply')");
  PlyHeader header;
  bool has_format = false;
  while (lines.next(line)) {
    const int n = lines.line_number();
    TokenScanner tokens(line);
    if (!tokens.next(keyword) || keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      header.format = read_format(tokens, file, n);
      has_format = true;
    } else if (keyword == "element") {
      std::string_view name, count;
      PlyElement element;
      if (!tokens.next(name) || !tokens.next(count) || !parse_integer(count, element.count) ||
          element.count < 0)
        throw error_at_line(file, n, "expected 'element <name> <count>' with a non-negative count");
      element.name = std::string(name);
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) throw error_at_line(file, n, "property declared before any element");
      header.elements.back().properties.push_back(read_property(tokens, file, n));
    } else if (keyword == "end_header") {
      if (!has_format) throw error_at_line(file, n, "the header has no 'format' line");
      header.body_offset = lines.offset();
      header.header_lines = n;
      return header;
    } else {
      throw error_at_line(file, n, "unknown PLY header keyword " + quoted_token(keyword));
    }
  }
  throw InputError(file + ": the PLY header has no 'end_header' line");
}

}  // namespace rq
