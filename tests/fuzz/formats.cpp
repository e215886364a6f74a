// The fuzzed formats' dictionaries: each format's keywords and structural fragments.
#include "formats.h"

#include <stdexcept>

namespace rq::fuzz {
namespace {

std::vector<std::string> ply_words() {
  return {"ply\n", "format ascii 1.0\n", "format binary_little_endian 1.0\n", "format binary_big_endian 1.0\n",
          "element", "vertex", "face", "edge", "property", "list", "char", "uchar", "short", "ushort", "int",
          "uint", "float", "double", "int8", "uint32", "float64", "int64", "x", "y", "z", "vertex_indices",
          "vertex_index", "end_header\n", "comment", "obj_info", "element vertex 4294967295\n",
          "property list uint int vertex_indices\n", "property list float int vertex_indices\n", "\r\n", "\n"};
}

std::vector<std::string> json_words() {
  return {"{", "}", "[", "]", ",", ":", "\"", "null", "true", "false", "\"\"", "[]", "{}", "\"cones\"",
          "\"corners\"", "\"vertex\"", "\"position\"", "\"valence\"", "\"auto\"", "\"none\"", "[0, 0]",
          "[0, 0, 0]", "[1e308, -1e308]", "\"\\u0000\"", "\"\\ud800\"", "\"\xff\"", "\"outer\"", "\"holes\"",
          "\"polygon\"", "\"circle\"", "\"center\"", "\"radius\"", "\"mesh_size\"", "\"target_vertices\"",
          "{\"vertex\": 0, \"valence\": 5}", "{\"position\": [0.5, 0.5], \"valence\": 3}",
          "{\"circle\": {\"center\": [0, 0], \"radius\": 1}}", "[[0, 0], [1, 0], [0, 1]]"};
}

}  // namespace

const std::vector<FuzzFormat>& fuzz_formats() {
  static const std::vector<FuzzFormat> formats = {
      {"obj", ".obj",
       {"v", "f", "vt", "vn", "vp", "g", "o", "s", "l", "usemtl", "#", "/", "//", "v 0 0 0\n", "f 1 2 3\n",
        "f -1 -2 -3\n", "f 1/1/1 2/2/2 3/3/3\n", "f 1//1 2//2 3//3 4//4\n", "\r\n", "\n", "\t", "\\\n",
        "\xEF\xBB\xBF"}},
      {"off", ".off",
       {"OFF", "COFF", "NOFF", "CNOFF", "STOFF", "4OFF", "nOFF", "OFF\n", "#", "3", "4", "3 0 1 2\n",
        "4 0 1 2 3\n", "0 0 0\n", "\r\n", "\n", "\xEF\xBB\xBF"}},
      {"ply-ascii", ".ply", ply_words()},
      {"ply-binary", ".ply", ply_words()},
      {"stl-ascii", ".stl",
       {"solid", "solid x\n", "facet", "normal", "facet normal 0 0 1\n", "outer", "loop", "outer loop\n",
        "vertex", "vertex 0 0 0\n", "endloop\n", "endfacet\n", "endsolid\n", std::string(1, '\0'),
        "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"}},
      {"stl-binary", ".stl", {"solid", std::string(50, '\0'), std::string(4, '\xff')}},
      {"cones", ".json", json_words()},
      {"domain", ".json", json_words()},
      {"domain-gmsh", ".json", json_words()},
  };
  return formats;
}

const FuzzFormat& fuzz_format(const std::string& name) {
  std::string names;
  for (const FuzzFormat& format : fuzz_formats()) {
    if (format.name == name) return format;
    names += " " + format.name;
  }
  throw std::invalid_argument("unknown fuzz format '" + name + "' (one of:" + names + ")");
}

}  // namespace rq::fuzz
