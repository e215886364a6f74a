// Mesh readers: OBJ, OFF, PLY (ASCII and binary), STL (ASCII and binary).
#pragma once
#include <string>

#include "ricciquad/io/polygon_soup.h"

namespace rq {

/// Reads a mesh file, format chosen by extension (.obj .off .ply .stl, case-insensitive);
/// throws InputError naming the file, the line or element and the problem when it is
/// unreadable or malformed. Faces are returned as written (no triangulation, no checks).
PolygonSoup read_mesh(const std::string& path);

}  // namespace rq
