// PLY reader: walks every element of the body (ascii or binary), keeping vertex x,y,z and face lists.
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "ricciquad/io/byte_reader.h"
#include "ricciquad/io/format_readers.h"
#include "ricciquad/io/ply_header.h"
#include "ricciquad/io/text_scanner.h"
#include "ricciquad/io/vertex_buffer.h"

namespace rq {

namespace {

/// Which instance is being read, for error messages.
struct Instance {
  const PlyElement* element;
  long long index;
  std::string describe() const {
    return element->name + " " + std::to_string(index) + " of " + std::to_string(element->count);
  }
};

/// Values of an ascii body: whitespace-separated tokens, possibly spread over several lines.
class AsciiValues {
 public:
  AsciiValues(std::string_view body, int first_line, const std::string& file)
      : lines_(body, false), first_line_(first_line), file_(file), tokens_(std::string_view()) {}

  double read(PlyScalar type, const Instance& at) {
    std::string_view token;
    while (!tokens_.next(token)) {
      std::string_view line;
      if (!lines_.next(line))
        throw InputError(file_ + ": the file ends inside " + at.describe() +
                         " (the header's counts do not match the data)");
      tokens_ = TokenScanner(line);
    }
    double value = 0;
    long long integer = 0;
    if (ply_scalar_is_integer(type)) {
      if (!parse_integer(token, integer)) throw error(at, "expected an integer, found " + quoted_token(token));
      value = static_cast<double>(integer);
    } else if (!parse_double(token, value)) {
      throw error(at, "non-numeric value " + quoted_token(token));
    }
    return value;
  }
  void skip(PlyScalar type, long long n, const Instance& at) {
    for (long long i = 0; i < n; ++i) read(type, at);
  }
  bool has_trailing_data() {
    std::string_view token, line;
    while (!tokens_.next(token)) {
      if (!lines_.next(line)) return false;
      tokens_ = TokenScanner(line);
    }
    return true;
  }
  InputError error(const Instance& at, const std::string& problem) const {
    return error_at_line(file_, first_line_ + lines_.line_number(), at.describe() + ": " + problem);
  }

 private:
  LineScanner lines_;
  int first_line_;
  const std::string& file_;
  TokenScanner tokens_;
};

/// Values of a binary body in the header's byte order, bounds-checked.
class BinaryValues {
 public:
  BinaryValues(std::string_view body, ByteOrder order, std::size_t body_offset, const std::string& file)
      : bytes_(body, order), body_offset_(body_offset), file_(file) {}

  double read(PlyScalar type, const Instance& at) {
    switch (type) {
      case PlyScalar::Int8:
        return take<std::int8_t>(at);
      case PlyScalar::UInt8:
        return take<std::uint8_t>(at);
      case PlyScalar::Int16:
        return take<std::int16_t>(at);
      case PlyScalar::UInt16:
        return take<std::uint16_t>(at);
      case PlyScalar::Int32:
        return take<std::int32_t>(at);
      case PlyScalar::UInt32:
        return take<std::uint32_t>(at);
      case PlyScalar::Float32:
        return take<float>(at);
      case PlyScalar::Float64:
        return take<double>(at);
    }
    return 0;
  }
  void skip(PlyScalar type, long long n, const Instance& at) {
    const std::size_t size = ply_scalar_size(type);
    if (static_cast<unsigned long long>(n) > bytes_.remaining() / size || !bytes_.skip(n * size))
      throw truncated(at);
  }
  bool has_trailing_data() const { return bytes_.remaining() > 0; }
  InputError error(const Instance& at, const std::string& problem) const {
    return InputError(file_ + ": " + at.describe() + " (byte " +
                      std::to_string(body_offset_ + bytes_.position()) + "): " + problem);
  }

 private:
  template <typename T>
  double take(const Instance& at) {
    T value;
    if (!bytes_.read(value)) throw truncated(at);
    return static_cast<double>(value);
  }
  InputError truncated(const Instance& at) const {
    return InputError(file_ + ": truncated binary data in " + at.describe() + " (the file ends at byte " +
                      std::to_string(body_offset_ + bytes_.position() + bytes_.remaining()) + ")");
  }

  ByteReader bytes_;
  std::size_t body_offset_;
  const std::string& file_;
};

/// Where the geometry sits in the declared elements.
struct Layout {
  int vertex_element = -1, face_element = -1;
  int xyz[3] = {-1, -1, -1};
  int face_list = -1;
};

Layout find_layout(const PlyHeader& header, const std::string& file) {
  Layout layout;
  for (std::size_t e = 0; e < header.elements.size(); ++e) {
    const PlyElement& element = header.elements[e];
    if (element.name == "vertex") {
      layout.vertex_element = static_cast<int>(e);
      const char* axes[3] = {"x", "y", "z"};
      for (int k = 0; k < 3; ++k) {
        layout.xyz[k] = element.property_index(axes[k]);
        if (layout.xyz[k] < 0 || element.properties[layout.xyz[k]].is_list)
          throw InputError(file + ": the PLY vertex element has no scalar property '" + axes[k] + "'");
      }
      if (element.count > kMaxVertexIndex)
        throw InputError(file + ": too many vertices (" + std::to_string(element.count) + ")");
    } else if (element.name == "face") {
      layout.face_element = static_cast<int>(e);
      layout.face_list = element.property_index("vertex_indices");
      if (layout.face_list < 0) layout.face_list = element.property_index("vertex_index");
      if (layout.face_list < 0 || !element.properties[layout.face_list].is_list ||
          !ply_scalar_is_integer(element.properties[layout.face_list].value_type))
        throw InputError(
            file + ": the PLY face element has no integer list property 'vertex_indices' (or 'vertex_index')");
    }
  }
  if (layout.vertex_element < 0) throw InputError(file + ": the PLY header declares no 'vertex' element");
  return layout;
}

/// What one instance contributes: its position (vertex element) or its polygon (face element).
struct InstanceGeometry {
  std::array<double, 3> position{};
  std::vector<int> face;
};

/// The `count` vertex indices of one face.
template <typename Values>
std::vector<int> read_face_indices(Values& values, PlyScalar type, long long count, const Instance& at) {
  std::vector<int> face;
  face.reserve(static_cast<std::size_t>(count < 16 ? count : 16));
  for (long long j = 0; j < count; ++j) {
    const double index = values.read(type, at);
    if (std::abs(index) > static_cast<double>(kMaxVertexIndex))
      throw values.error(at, "vertex index " + std::to_string(static_cast<long long>(index)) + " is too large");
    face.push_back(static_cast<int>(index));
  }
  if (face.size() < 3)
    throw values.error(at, "face has " + std::to_string(face.size()) + " vertices (a face needs at least 3)");
  return face;
}

/// Reads every property of one instance, keeping x,y,z of a vertex and the index list of a face.
template <typename Values>
void read_instance(Values& values, const Instance& at, const Layout& layout, bool is_vertex, bool is_face,
                   InstanceGeometry& geometry) {
  const auto& properties = at.element->properties;
  for (std::size_t k = 0; k < properties.size(); ++k) {
    const PlyProperty& property = properties[k];
    if (!property.is_list) {
      const double value = values.read(property.value_type, at);
      if (is_vertex)
        for (int axis = 0; axis < 3; ++axis)
          if (layout.xyz[axis] == static_cast<int>(k)) geometry.position[axis] = value;
      continue;
    }
    const auto count = static_cast<long long>(values.read(property.count_type, at));
    if (count < 0) throw values.error(at, "negative list length " + std::to_string(count));
    if (is_face && layout.face_list == static_cast<int>(k))
      geometry.face = read_face_indices(values, property.value_type, count, at);
    else
      values.skip(property.value_type, count, at);
  }
}

/// Reads all elements in header order from `values` (ascii tokens or binary bytes).
template <typename Values>
PolygonSoup read_body(const PlyHeader& header, const Layout& layout, std::size_t body_size, Values& values,
                      const std::string& file) {
  PolygonSoup soup;
  VertexBuffer positions;
  for (std::size_t e = 0; e < header.elements.size(); ++e) {
    const PlyElement& element = header.elements[e];
    if (element.properties.empty()) continue;  // takes no bytes
    // Each instance takes at least one byte, which bounds honest counts by the body size.
    if (static_cast<unsigned long long>(element.count) > body_size)
      throw values.error({&element, 0},
                         "the header announces more instances than the data can hold (fix the counts)");
    const bool is_vertex = static_cast<int>(e) == layout.vertex_element;
    const bool is_face = static_cast<int>(e) == layout.face_element;
    if (is_vertex) positions.reserve(static_cast<std::size_t>(element.count));
    if (is_face) soup.faces.reserve(static_cast<std::size_t>(element.count));
    InstanceGeometry geometry;
    for (long long i = 0; i < element.count; ++i) {
      read_instance(values, Instance{&element, i}, layout, is_vertex, is_face, geometry);
      if (is_vertex) positions.add(geometry.position);
      if (is_face) soup.faces.push_back(std::move(geometry.face));
    }
  }
  if (values.has_trailing_data())
    throw InputError(file +
                     ": unexpected data after the last element (the header's counts do not match the data)");
  soup.V = positions.matrix();
  return soup;
}

}  // namespace

PolygonSoup read_ply(std::string_view bytes, const std::string& file) {
  const PlyHeader header = parse_ply_header(bytes, file);
  const Layout layout = find_layout(header, file);
  const std::string_view body = bytes.substr(header.body_offset);
  if (header.format == PlyFormat::Ascii) {
    AsciiValues values(body, header.header_lines, file);
    return read_body(header, layout, body.size(), values, file);
  }
  const ByteOrder order = header.format == PlyFormat::BinaryLittleEndian ? ByteOrder::Little : ByteOrder::Big;
  BinaryValues values(body, order, header.body_offset, file);
  return read_body(header, layout, body.size(), values, file);
}

}  // namespace rq
