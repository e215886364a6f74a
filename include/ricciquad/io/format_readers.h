// One reader per mesh file format, on the file's bytes already in memory (read_mesh picks one).
#pragma once
#include <string>
#include <string_view>

#include "ricciquad/io/polygon_soup.h"

namespace rq {

/// Wavefront OBJ: `v` positions and `f` polygons (`v`, `v/vt`, `v/vt/vn`, `v//vn`, negative
/// relative indices); other records ignored. `file` names the source in error messages.
PolygonSoup read_obj(std::string_view text, const std::string& file);

/// OFF (also COFF, NOFF, CNOFF, STOFF headers, or none): counts, vertices, polygon faces;
/// per-vertex normals/colors and per-face colors are ignored.
PolygonSoup read_off(std::string_view text, const std::string& file);

/// PLY (ascii, binary_little_endian, binary_big_endian): vertex x,y,z of any numeric type,
/// face `vertex_indices` / `vertex_index` lists of any count/index type; other elements skipped.
PolygonSoup read_ply(std::string_view bytes, const std::string& file);

/// STL, ASCII or binary (binary when the size is 84 + 50·n, even if it begins with "solid");
/// three fresh vertices per triangle, `from_stl` set (welding is validation's job).
PolygonSoup read_stl(std::string_view bytes, const std::string& file);

}  // namespace rq
