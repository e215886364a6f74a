// STL reader: binary (80-byte header, count, 50 bytes per triangle) or ASCII facets.
#include <cstdint>
#include <vector>

#include "ricciquad/io/byte_reader.h"
#include "ricciquad/io/format_readers.h"
#include "ricciquad/io/text_scanner.h"
#include "ricciquad/io/vertex_buffer.h"

namespace rq {

namespace {

constexpr std::size_t kHeaderBytes = 84;    // 80-byte comment + uint32 triangle count
constexpr std::size_t kTriangleBytes = 50;  // normal, 3 corners (float32 × 12) + uint16 attribute

/// Appends triangle f as three fresh vertices 3f, 3f+1, 3f+2.
void add_triangle_face(PolygonSoup& soup, int first_vertex) {
  soup.faces.push_back({first_vertex, first_vertex + 1, first_vertex + 2});
}

PolygonSoup read_binary_stl(std::string_view bytes, std::uint64_t n_triangles, const std::string& file) {
  if (3 * n_triangles > static_cast<std::uint64_t>(kMaxVertexIndex))
    throw InputError(file + ": too many triangles (" + std::to_string(n_triangles) + ")");
  ByteReader reader(bytes.substr(kHeaderBytes), ByteOrder::Little);
  VertexBuffer positions;
  positions.reserve(3 * n_triangles);
  PolygonSoup soup;
  soup.faces.reserve(n_triangles);
  for (std::uint64_t t = 0; t < n_triangles; ++t) {
    float values[12];
    for (float& value : values) reader.read(value);  // the size check guarantees the bytes
    for (int corner = 1; corner <= 3; ++corner)
      positions.add({values[3 * corner], values[3 * corner + 1], values[3 * corner + 2]});
    reader.skip(2);
    add_triangle_face(soup, static_cast<int>(3 * t));
  }
  soup.V = positions.matrix();
  return soup;
}

PolygonSoup read_ascii_stl(std::string_view text, const std::string& file) {
  LineScanner lines(text, /*strip_comments=*/false);
  VertexBuffer positions;
  PolygonSoup soup;
  int corners_in_facet = 0, facet_line = 0;
  bool in_facet = false;
  std::string_view line, keyword;
  while (lines.next(line)) {
    TokenScanner tokens(line);
    if (!tokens.next(keyword)) continue;
    const int n = lines.line_number();
    if (keyword == "facet") {
      if (in_facet)
        throw error_at_line(
            file, n,
            "'facet' inside the facet begun on line " + std::to_string(facet_line) + " (missing 'endfacet')");
      in_facet = true;
      facet_line = n;
      corners_in_facet = 0;
    } else if (keyword == "vertex") {
      if (!in_facet) throw error_at_line(file, n, "'vertex' outside a facet");
      if (++corners_in_facet > 3)
        throw error_at_line(file, n,
                            "facet begun on line " + std::to_string(facet_line) +
                                " has more than 3 vertices (STL facets are triangles)");
      positions.add(read_coordinates(tokens, file, n));
    } else if (keyword == "endfacet") {
      if (!in_facet) throw error_at_line(file, n, "'endfacet' without 'facet'");
      if (corners_in_facet != 3)
        throw error_at_line(file, n,
                            "facet begun on line " + std::to_string(facet_line) + " has " +
                                std::to_string(corners_in_facet) + " vertices (STL facets are triangles)");
      add_triangle_face(soup, positions.size() - 3);
      in_facet = false;
    } else if (keyword != "solid" && keyword != "endsolid" && keyword != "outer" && keyword != "endloop") {
      throw error_at_line(file, n, "unexpected ASCII STL keyword " + quoted_token(keyword));
    }
  }
  if (in_facet)
    throw InputError(file + ": the file ends inside the facet begun on line " + std::to_string(facet_line));
  soup.V = positions.matrix();
  return soup;
}

/// ASCII STL: text (no NUL byte, which binary float data nearly always has) beginning with "solid".
bool looks_like_ascii_stl(std::string_view bytes) {
  if (bytes.find('\0') != std::string_view::npos) return false;
  std::string_view token;
  LineScanner lines(bytes, false);
  std::string_view line;
  while (lines.next(line)) {
    TokenScanner tokens(line);
    if (tokens.next(token)) return token == "solid";
  }
  return false;
}

}  // namespace

PolygonSoup read_stl(std::string_view bytes, const std::string& file) {
  PolygonSoup soup;
  std::uint64_t n_triangles = 0;
  if (bytes.size() >= kHeaderBytes) {
    std::uint32_t count = 0;
    ByteReader count_reader(bytes.substr(80, 4), ByteOrder::Little);
    count_reader.read(count);
    n_triangles = count;
  }
  const bool binary_size =
      bytes.size() >= kHeaderBytes && bytes.size() == kHeaderBytes + kTriangleBytes * n_triangles;
  if (binary_size) {
    soup = read_binary_stl(bytes, n_triangles, file);
  } else if (looks_like_ascii_stl(bytes)) {
    soup = read_ascii_stl(bytes, file);
  } else if (bytes.size() < kHeaderBytes) {
    throw InputError(file + ": truncated STL (" + std::to_string(bytes.size()) +
                     " bytes: neither ASCII 'solid ...' nor an 84-byte binary header)");
  } else {
    throw InputError(file + ": truncated binary STL: the header announces " + std::to_string(n_triangles) +
                     " triangles (" + std::to_string(kHeaderBytes + kTriangleBytes * n_triangles) +
                     " bytes) but the file has " + std::to_string(bytes.size()) + " bytes");
  }
  soup.from_stl = true;
  return soup;
}

}  // namespace rq
