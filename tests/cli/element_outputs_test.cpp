// End-to-end `-o part.msh/.vtk/.vtu/.inp`: the quad mesh of a planar domain read back with its
// named boundary groups, a surface's numbered loops, triangles from `domain`, and refusals that
// leave no file (a missing folder, a report that cannot be written, uv or polylines as .msh).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "cli_fixtures.h"
#include "element_files.h"

namespace rq::test {
namespace {

namespace fs = std::filesystem;

ElementFile read_element_file(const std::string& path) {
  const std::string extension = fs::path(path).extension().string();
  if (extension == ".msh") return read_msh(path);
  if (extension == ".vtk") return read_vtk(path);
  if (extension == ".vtu") return read_vtu(path);
  return read_inp(path);
}

/// Expects every node of `group` within [r_min, r_max] of `center` (xy).
void expect_nodes_around(const ElementFile& file, const std::string& group, double cx, double cy, double r_min,
                         double r_max) {
  for (int v : file.group_nodes.at(group)) {
    const auto& p = file.nodes[static_cast<std::size_t>(v)];
    const double r = std::hypot(p[0] - cx, p[1] - cy);
    EXPECT_TRUE(r >= r_min && r <= r_max) << group << " node " << v << " at distance " << r;
  }
}

class QuadElementOutput : public testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(QuadElementOutput, PlanarDomainGivesQuadsAndItsOuterBoundaryAndHoles) {
  const auto [extension, quad_type] = GetParam();
  const std::string dir = temp_dir();
  const std::string part = dir + "/part" + extension;
  const CliResult r = run_cli({"quad", example("rect-holes-2.json"), "-o", part, "--faces", "300", "--report",
                               dir + "/report.json", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(mentions(r.out, "wrote " + part)) << r.out;
  const nlohmann::json report = nlohmann::json::parse(read_text(dir + "/report.json"));
  const ElementFile file = read_element_file(part);

  EXPECT_EQ(static_cast<int>(file.faces.size()), report["quad_mesh"]["faces"].get<int>());
  EXPECT_EQ(static_cast<int>(file.nodes.size()), report["quad_mesh"]["vertices"].get<int>());
  EXPECT_EQ(file.face_types, std::set<std::string>{quad_type});
  EXPECT_EQ(file.surface_group, "domain");
  ASSERT_EQ(file.edges.size(), 3u);
  for (const char* group : {"outer", "hole_1", "hole_2"}) EXPECT_GT(file.edges.at(group).size(), 4u) << group;
  for (int v : file.group_nodes.at("outer")) {   // on the rectangle [0,4]×[0,2]
    const auto& p = file.nodes[static_cast<std::size_t>(v)];
    EXPECT_LT(std::min({std::abs(p[0]), std::abs(p[0] - 4), std::abs(p[1]), std::abs(p[1] - 2)}), 1e-9) << v;
  }
  // The holes are numbered left to right: circles of radius 0.4 around (1, 1) and (3, 1), whose
  // triangulated boundary's chords the quad vertices lie on.
  expect_nodes_around(file, "hole_1", 1, 1, 0.39, 0.4 + 1e-9);
  expect_nodes_around(file, "hole_2", 3, 1, 0.39, 0.4 + 1e-9);
  expect_groups_cover_boundary(file);
}

INSTANTIATE_TEST_SUITE_P(Formats, QuadElementOutput,
                         testing::Values(std::make_pair(".msh", "3"), std::make_pair(".vtk", "9"),
                                         std::make_pair(".vtu", "9"), std::make_pair(".inp", "CPS4")));

/// OBJ text of an n×n grid of the unit square, two triangles a square, lifted to a saddle.
std::string saddle_obj_text(int n) {
  std::ostringstream out;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = 1.0 * i / n, y = 1.0 * j / n;
      out << "v " << x << " " << y << " " << 0.2 * (x - 0.5) * (y - 0.5) << "\n";
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i + 1;
      out << "f " << a << " " << a + 1 << " " << a + n + 2 << "\n";
      out << "f " << a << " " << a + n + 2 << " " << a + n + 1 << "\n";
    }
  return out.str();
}

TEST(ElementOutputs, SurfaceGetsShellElementsAndANumberedBoundaryLoop) {
  const std::string dir = temp_dir();
  const std::string mesh = put_file(dir, "saddle.obj", saddle_obj_text(12));
  for (const char* extension : {".inp", ".msh"}) {
    const std::string part = dir + "/saddle" + extension;
    const CliResult r = run_cli({"quad", mesh, "--cones", "none", "-o", part, "--faces", "100", "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const ElementFile file = read_element_file(part);
    EXPECT_EQ(file.surface_group, "surface") << extension;
    ASSERT_EQ(file.edges.size(), 1u) << extension;
    EXPECT_EQ(file.edges.count("boundary_1"), 1u) << extension;
    expect_groups_cover_boundary(file);
  }
  EXPECT_EQ(read_inp(dir + "/saddle.inp").face_types, std::set<std::string>{"S4"});
}

TEST(ElementOutputs, DomainTriangulationAsMshHasTriangles) {
  const std::string dir = temp_dir();
  const CliResult r = run_cli({"domain", example("rect-holes-2.json"), "-o", dir + "/tri.msh", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ElementFile file = read_msh(dir + "/tri.msh");
  EXPECT_EQ(file.face_types, std::set<std::string>{"2"});
  EXPECT_EQ(file.edges.size(), 3u);
  expect_groups_cover_boundary(file);
}

TEST(ElementOutputs, MissingFolderIsABadInputAndLeavesNoFile) {
  const std::string dir = temp_dir();
  fs::create_directories(dir + "/out");
  const CliResult r = run_cli({"quad", example("rect-holes-2.json"), "-o", dir + "/out/missing/part.msh", "--faces",
                               "300", "--report", dir + "/out/report.json"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(count_lines_starting(r.err, "ricciquad quad: error: cannot write " + dir + "/out/missing/part.msh"), 1)
      << r.err;
  EXPECT_TRUE(mentions(r.err, "does not exist")) << r.err;
  EXPECT_TRUE(folder_is_empty(dir + "/out"));
}

TEST(ElementOutputs, AReportThatCannotBeWrittenRemovesTheMsh) {
  const std::string dir = temp_dir();
  fs::create_directories(dir + "/out");
  const CliResult r = run_cli({"quad", example("rect-holes-2.json"), "-o", dir + "/out/part.vtu", "--faces", "300",
                               "--report", dir + "/out/missing/report.json"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_TRUE(folder_is_empty(dir + "/out"));
}

TEST(ElementOutputs, UvMeshOrSkeletonAsMshIsRefused) {
  const std::string dir = temp_dir();
  fs::create_directories(dir + "/out");
  const CliResult flat = run_cli({"flatten", example("rect-holes-2.json"), "-o", dir + "/out/flat.msh", "--quiet"});
  EXPECT_EQ(flat.exit_code, 3) << flat.err;
  EXPECT_TRUE(mentions(flat.err, "per-corner uv cannot be written as .msh (use .obj)")) << flat.err;
  const CliResult skeleton = run_cli({"quad", example("rect-holes-2.json"), "-o", dir + "/out/part.msh", "--faces",
                                      "300", "--skeleton", dir + "/out/skeleton.vtk", "--quiet"});
  EXPECT_EQ(skeleton.exit_code, 3) << skeleton.err;
  EXPECT_TRUE(mentions(skeleton.err, "polylines cannot be written as .vtk")) << skeleton.err;
  EXPECT_TRUE(folder_is_empty(dir + "/out"));
}

}  // namespace
}  // namespace rq::test
