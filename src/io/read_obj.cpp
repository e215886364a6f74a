// Wavefront OBJ reader: positions and polygon faces, one pass over the buffer.
#include <unordered_set>
#include <vector>

#include "ricciquad/io/format_readers.h"
#include "ricciquad/io/text_scanner.h"
#include "ricciquad/io/vertex_buffer.h"

namespace rq {

namespace {

/// Records that carry no geometry we use; anything else unknown gets one warning.
bool is_ignored_record(std::string_view keyword) {
  static const std::unordered_set<std::string_view> ignored = {
      "vt",        "vn",     "vp",    "g",     "o",        "s",       "usemtl", "mtllib", "l",
      "p",         "cstype", "deg",   "curv",  "curv2",    "surf",    "parm",   "trim",   "hole",
      "scrv",      "sp",     "end",   "bmat",  "step",     "con",     "mg",     "lod",    "shadow_obj",
      "trace_obj", "ctech",  "stech", "bevel", "c_interp", "d_interp"};
  return ignored.count(keyword) > 0;
}

/// 0-based vertex index of one `f` corner token (`v`, `v/vt`, `v/vt/vn`, `v//vn`).
int corner_vertex(std::string_view token, int n_vertices, const std::string& file, int line) {
  const std::string_view index_text = token.substr(0, token.find('/'));
  long long index = 0;
  if (!parse_integer(index_text, index))
    throw error_at_line(file, line,
                        "face corner " + quoted_token(token) + " does not start with a vertex index");
  if (index == 0) throw error_at_line(file, line, "vertex index 0 is invalid (OBJ indices start at 1)");
  if (index < 0) {
    index += n_vertices;  // -1 is the last vertex defined so far
    if (index < 0)
      throw error_at_line(file, line,
                          "relative vertex index " + std::string(index_text) +
                              " points before the first vertex (only " + std::to_string(n_vertices) +
                              " defined so far)");
    return static_cast<int>(index);
  }
  if (index > kMaxVertexIndex)
    throw error_at_line(file, line, "vertex index " + std::string(index_text) + " is too large");
  return static_cast<int>(index - 1);
}

}  // namespace

PolygonSoup read_obj(std::string_view text, const std::string& file) {
  PolygonSoup soup;
  VertexBuffer positions;
  std::unordered_set<std::string> unknown_records;
  LineScanner lines(text, /*strip_comments=*/true);
  std::string_view line, keyword;
  while (lines.next(line)) {
    TokenScanner tokens(line);
    if (!tokens.next(keyword)) continue;
    const int line_number = lines.line_number();
    if (keyword == "v") {
      positions.add(read_coordinates(tokens, file, line_number));
    } else if (keyword == "f") {
      std::vector<int> face;
      face.reserve(4);
      std::string_view corner;
      while (tokens.next(corner)) face.push_back(corner_vertex(corner, positions.size(), file, line_number));
      if (face.size() < 3)
        throw error_at_line(file, line_number,
                            "face has " + std::to_string(face.size()) + " vertices (a face needs at least 3)");
      soup.faces.push_back(std::move(face));
    } else if (!is_ignored_record(keyword)) {
      if (unknown_records.insert(std::string(keyword)).second)
        soup.warnings.add(file + " line " + std::to_string(line_number) + ": ignored unknown OBJ record " +
                          quoted_token(keyword));
    }
  }
  soup.V = positions.matrix();
  return soup;
}

}  // namespace rq
