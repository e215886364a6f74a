// read_mesh: extension dispatch, file errors, and every shared mesh against MANIFEST.tsv.
#include "ricciquad/io/read_mesh.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "ricciquad/core/error.h"
#include "test_support.h"

namespace rq {
namespace {

/// Column `name` of MANIFEST.tsv for every mesh file.
std::map<std::string, std::string> manifest_column(const std::string& name) {
  std::ifstream in(test::shared_mesh("MANIFEST.tsv"));
  std::string line, cell;
  std::getline(in, line);
  std::istringstream header(line);
  int column = -1;
  for (int i = 0; std::getline(header, cell, '\t'); ++i)
    if (cell == name) column = i;
  std::map<std::string, std::string> values;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::vector<std::string> cells;
    while (std::getline(row, cell, '\t')) cells.push_back(cell);
    if (column >= 0 && static_cast<int>(cells.size()) > column) values[cells[0]] = cells[column];
  }
  return values;
}

std::string read_error(const std::string& path) { return test::input_error_message([&] { read_mesh(path); }); }

TEST(ReadMesh, EverySharedMeshHasTheManifestCounts) {
  const auto vertices = manifest_column("V");
  const auto faces = manifest_column("F");
  const auto names = test::shared_mesh_names();
  ASSERT_GE(names.size(), 14u);
  for (const std::string& name : names) {
    SCOPED_TRACE(name);
    const PolygonSoup soup = read_mesh(test::shared_mesh(name));
    ASSERT_EQ(vertices.count(name), 1u);
    EXPECT_EQ(soup.V.rows(), std::stoi(vertices.at(name)));
    EXPECT_EQ(static_cast<long long>(soup.faces.size()), std::stoll(faces.at(name)));
    EXPECT_TRUE(soup.V.allFinite());
    EXPECT_FALSE(soup.from_stl);
    for (const auto& face : soup.faces)
      for (int v : face) ASSERT_TRUE(v >= 0 && v < soup.V.rows());
  }
}

/// Reads `bytes` as a file called `name`; true when it gave a soup, false for an InputError.
/// Any other exception escapes and fails the calling test.
bool reads_or_input_error(const std::string& dir, const std::string& name, const std::string& bytes) {
  const std::string path = dir + "/" + name;
  test::write_text(path, bytes);
  try {
    read_mesh(path);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

TEST(ReadMesh, DamagedSharedMeshesGiveASoupOrAnInputError) {
  const std::string dir = test::temp_dir();
  std::mt19937 rng(11);
  for (const std::string& name : test::shared_mesh_names()) {
    SCOPED_TRACE(name);
    const std::string bytes = test::read_text(test::shared_mesh(name));
    std::uniform_int_distribution<std::size_t> position(0, bytes.size() - 1);
    std::uniform_int_distribution<int> byte(0, 255);
    int refused = 0;
    for (int trial = 0; trial < 8; ++trial) {
      refused += !reads_or_input_error(dir, name, bytes.substr(0, position(rng)));
      std::string damaged = bytes;
      damaged[position(rng)] = static_cast<char>(byte(rng));
      reads_or_input_error(dir, name, damaged);
    }
    EXPECT_GT(refused, 0);  // a cut through the vertex or face block breaks the counts or a line
  }
}

TEST(ReadMesh, SpotWithTextureCornersGivesTriangles) {
  const PolygonSoup soup = read_mesh(test::shared_mesh("spot.obj"));
  ASSERT_EQ(soup.faces.size(), 5856u);
  for (const auto& face : soup.faces) ASSERT_EQ(face.size(), 3u);
}

TEST(ReadMesh, DoubleTorusKeepsItsPolygons) {
  const PolygonSoup soup = read_mesh(test::shared_mesh("double-torus-example.off"));
  const auto quads = manifest_column("quad"), polygons = manifest_column("poly");
  int n_quads = 0, n_polygons = 0, n_triangles = 0;
  for (const auto& face : soup.faces) {
    if (face.size() == 3)
      ++n_triangles;
    else if (face.size() == 4)
      ++n_quads;
    else
      ++n_polygons;
  }
  EXPECT_EQ(n_triangles, 0);
  EXPECT_EQ(n_quads, std::stoi(quads.at("double-torus-example.off")));
  EXPECT_EQ(n_polygons, std::stoi(polygons.at("double-torus-example.off")));
}

TEST(ReadMesh, DispatchesOnCaseInsensitiveExtension) {
  const std::string dir = test::temp_dir();
  test::write_text(dir + "/t.OFF", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  test::write_text(dir + "/t.Obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  test::write_text(
      dir + "/t.ply",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  test::write_text(dir + "/t.stl",
                   "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                   "endloop\nendfacet\nendsolid t\n");
  for (const char* name : {"t.OFF", "t.Obj", "t.ply", "t.stl"}) {
    const PolygonSoup soup = read_mesh(dir + "/" + name);
    EXPECT_EQ(soup.V.rows(), 3) << name;
    EXPECT_EQ(soup.faces.size(), 1u) << name;
  }
  EXPECT_TRUE(read_mesh(dir + "/t.stl").from_stl);
}

TEST(ReadMesh, FileProblemsAreInputErrors) {
  const std::string dir = test::temp_dir();
  EXPECT_EQ(read_error(dir + "/missing.obj"), dir + "/missing.obj: file not found (check the path)");
  test::write_text(dir + "/cloud.xyz", "1 2 3\n");
  EXPECT_EQ(read_error(dir + "/cloud.xyz"),
            dir + "/cloud.xyz: unknown extension .xyz (use .obj .off .ply .stl)");
  EXPECT_EQ(read_error(dir + "/noext"), dir + "/noext: unknown extension (none) (use .obj .off .ply .stl)");
  std::filesystem::create_directories(dir + "/folder.obj");
  EXPECT_EQ(read_error(dir + "/folder.obj"), dir + "/folder.obj: is a folder, not a mesh file");
  ASSERT_EQ(::mkfifo((dir + "/pipe.obj").c_str(), 0600), 0);  // reading it would block forever
  EXPECT_EQ(read_error(dir + "/pipe.obj"), dir + "/pipe.obj: is not a regular file (give a mesh file)");
}

TEST(ReadMesh, ErrorsNameThePathAndLine) {
  const std::string dir = test::temp_dir();
  test::write_text(dir + "/bunny.off", "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(read_error(dir + "/bunny.off"), dir + "/bunny.off line 4: expected 3 coordinates, found 2");
}

}  // namespace
}  // namespace rq
