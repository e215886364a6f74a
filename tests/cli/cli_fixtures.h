// Small inputs and checks shared by the end-to-end CLI tests (header-only; not a test file).
#pragma once
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "ricciquad/mesh/generators.h"
#include "test_support.h"

namespace rq::test {

/// OBJ text of an nx×ny grid of unit-size squares, two triangles each (z = 0).
inline std::string grid_obj_text(int nx, int ny) {
  const TriangleArrays grid = grid_rectangle(nx, ny, nx, ny);
  std::ostringstream out;
  for (int v = 0; v < grid.V.rows(); ++v) out << "v " << grid.V(v, 0) << " " << grid.V(v, 1) << " 0\n";
  for (int f = 0; f < grid.F.rows(); ++f)
    out << "f " << grid.F(f, 0) + 1 << " " << grid.F(f, 1) + 1 << " " << grid.F(f, 2) + 1 << "\n";
  return out.str();
}

/// OBJ text (`v` and `f` lines only, as grid_obj_text writes) with `first_vertex` ("v x y z") put
/// before its vertices: every face index moves up by one, so the file's vertex k + 1 is the
/// text's vertex k.
inline std::string with_extra_first_vertex(const std::string& obj, const std::string& first_vertex) {
  std::istringstream in(obj);
  std::string out = first_vertex + "\n";
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("f ", 0) == 0) {
      std::istringstream f(line.substr(2));
      int a, b, c;
      f >> a >> b >> c;
      line = "f " + std::to_string(a + 1) + " " + std::to_string(b + 1) + " " + std::to_string(c + 1);
    }
    out += line + "\n";
  }
  return out;
}

/// Writes `text` as `name` inside `dir` and returns the path.
inline std::string put_file(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  write_text(path, text);
  return path;
}

/// Case-insensitive substring test, for checking that a message names a problem.
inline bool mentions(std::string text, std::string word) {
  auto lower = [](std::string& s) { std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); }); };
  lower(text);
  lower(word);
  return text.find(word) != std::string::npos;
}

/// Number of lines of `text` that start with `prefix`.
inline int count_lines_starting(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  int n = 0;
  for (std::string line; std::getline(in, line);) n += line.rfind(prefix, 0) == 0;
  return n;
}

/// True when the folder holds nothing at all (no output, no temporary file).
inline bool folder_is_empty(const std::string& dir) { return std::filesystem::is_empty(dir); }

}  // namespace rq::test
