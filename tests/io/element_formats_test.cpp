// The finite-element writers (.msh .vtk .vtu .inp through write_mesh) read back: the .msh by the
// Gmsh API, the others by the small parsers of element_files.h; element counts and types, nodes,
// and the named boundary groups re-derived from the faces in the file. Also the loop naming of
// group_boundary_loops and its refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "element_files.h"
#include "ricciquad/core/error.h"
#include "ricciquad/io/boundary_groups.h"
#include "ricciquad/io/write_mesh.h"
#include "ricciquad/metrics/quad_generators.h"

namespace rq {
namespace {

namespace fs = std::filesystem;
using test::ElementFile;

/// A 5×3 grid of unit squares without squares (1,1) and (3,1): an outer loop of 16 edges and
/// two square holes of 4, 24 vertices, 13 quads.
QuadArrays grid_with_two_holes() {
  const QuadArrays grid = quad_grid(5, 3, 5, 3);
  QuadArrays out{grid.V, Eigen::MatrixXi(13, 4)};
  for (int q = 0, row = 0; q < grid.Q.rows(); ++q)
    if (q != 6 && q != 8) out.Q.row(row++) = grid.Q.row(q);
  return out;
}

ElementFile read_back(const std::string& path) {
  const std::string extension = fs::path(path).extension().string();
  if (extension == ".msh") return test::read_msh(path);
  if (extension == ".vtk") return test::read_vtk(path);
  if (extension == ".vtu") return test::read_vtu(path);
  return test::read_inp(path);
}

/// Twice the signed xy area of a face as read back.
double twice_area(const ElementFile& file, const std::vector<int>& face) {
  double sum = 0;
  for (std::size_t i = 0; i < face.size(); ++i) {
    const auto& a = file.nodes[static_cast<std::size_t>(face[i])];
    const auto& b = file.nodes[static_cast<std::size_t>(face[(i + 1) % face.size()])];
    sum += a[0] * b[1] - b[0] * a[1];
  }
  return sum;
}

/// The x range of a group's nodes.
std::pair<double, double> x_range(const ElementFile& file, const std::string& group) {
  double lo = INFINITY, hi = -INFINITY;
  for (int v : file.group_nodes.at(group)) {
    lo = std::min(lo, file.nodes[static_cast<std::size_t>(v)][0]);
    hi = std::max(hi, file.nodes[static_cast<std::size_t>(v)][0]);
  }
  return {lo, hi};
}

class PlanarRoundTrip : public testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(PlanarRoundTrip, QuadsNodesAndNamedBoundaryLoops) {
  const auto [extension, quad_type] = GetParam();
  const QuadArrays mesh = grid_with_two_holes();
  const std::string path = test::temp_dir() + "/part" + extension;
  write_mesh(path, mesh.V, mesh.Q);
  const ElementFile file = read_back(path);

  EXPECT_EQ(file.nodes.size(), 24u);
  EXPECT_EQ(file.faces.size(), 13u);
  EXPECT_EQ(file.face_types, std::set<std::string>{quad_type});
  EXPECT_EQ(file.surface_group, "domain");
  for (const std::vector<int>& face : file.faces) {
    ASSERT_EQ(face.size(), 4u);
    EXPECT_NEAR(twice_area(file, face), 2.0, 1e-12);   // counter-clockwise unit squares
  }
  ASSERT_EQ(file.edges.size(), 3u);
  EXPECT_EQ(file.edges.at("outer").size(), 16u);
  EXPECT_EQ(file.edges.at("hole_1").size(), 4u);
  EXPECT_EQ(file.edges.at("hole_2").size(), 4u);
  EXPECT_EQ(file.group_nodes.at("outer").size(), 16u);
  EXPECT_EQ(x_range(file, "hole_1"), std::make_pair(1.0, 2.0));   // holes numbered left to right
  EXPECT_EQ(x_range(file, "hole_2"), std::make_pair(3.0, 4.0));
  EXPECT_EQ(x_range(file, "outer"), std::make_pair(0.0, 5.0));
  test::expect_groups_cover_boundary(file);
  for (int r = 0; r < mesh.V.rows(); ++r)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(file.nodes[static_cast<std::size_t>(r)][k], mesh.V(r, k));
}

INSTANTIATE_TEST_SUITE_P(Formats, PlanarRoundTrip,
                         testing::Values(std::make_pair(".msh", "3"), std::make_pair(".vtk", "9"),
                                         std::make_pair(".vtu", "9"), std::make_pair(".inp", "CPS4")));

TEST(ElementFormats, AbaqusElementSetsHoldTheFacesAlongEachLoop) {
  const QuadArrays mesh = grid_with_two_holes();
  const std::string path = test::temp_dir() + "/part.INP";   // the extension is case-insensitive
  write_mesh(path, mesh.V, mesh.Q);
  const ElementFile file = test::read_inp(path);
  EXPECT_EQ(file.group_faces.at("outer"), 12);   // the rows y = 0 and y = 2, and the middle row's ends
  EXPECT_EQ(file.group_faces.at("hole_1"), 4);
  EXPECT_EQ(file.group_faces.at("hole_2"), 4);
}

TEST(ElementFormats, ClockwisePlanarMeshIsWrittenCounterClockwise) {
  QuadArrays mesh = grid_with_two_holes();
  mesh.Q = mesh.Q.rowwise().reverse().eval();
  for (const char* extension : {".msh", ".inp"}) {
    const std::string path = test::temp_dir() + "/cw" + extension;
    write_mesh(path, mesh.V, mesh.Q);
    const ElementFile file = read_back(path);
    for (const std::vector<int>& face : file.faces) EXPECT_GT(twice_area(file, face), 0) << extension;
    EXPECT_EQ(file.edges.at("outer").size(), 16u) << extension;
    test::expect_groups_cover_boundary(file);
  }
}

TEST(ElementFormats, TrianglesAreWrittenAsTriangleElements) {
  const QuadArrays grid = quad_grid(2, 1, 2, 1);
  Eigen::MatrixXi T(4, 3);
  for (int q = 0; q < 2; ++q) {
    T.row(2 * q) << grid.Q(q, 0), grid.Q(q, 1), grid.Q(q, 2);
    T.row(2 * q + 1) << grid.Q(q, 0), grid.Q(q, 2), grid.Q(q, 3);
  }
  const std::string dir = test::temp_dir();
  for (const auto& [extension, type] : {std::make_pair(".msh", "2"), std::make_pair(".vtk", "5"),
                                        std::make_pair(".vtu", "5"), std::make_pair(".inp", "CPS3")}) {
    write_mesh(dir + "/t" + extension, grid.V, T);
    const ElementFile file = read_back(dir + "/t" + extension);
    EXPECT_EQ(file.face_types, std::set<std::string>{type}) << extension;
    EXPECT_EQ(file.faces.size(), 4u) << extension;
    EXPECT_EQ(file.edges.at("outer").size(), 6u) << extension;
  }
}

/// An open cylinder of n×m quads around the z axis (radius 1, height 1): two boundary loops.
QuadArrays open_cylinder(int n, int m) {
  QuadArrays out{Eigen::MatrixXd((m + 1) * n, 3), Eigen::MatrixXi(m * n, 4)};
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n;
      out.V.row(j * n + i) << std::cos(a), std::sin(a), 1.0 * j / m;
    }
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i)
      out.Q.row(j * n + i) << j * n + i, j * n + (i + 1) % n, (j + 1) * n + (i + 1) % n, (j + 1) * n + i;
  return out;
}

TEST(ElementFormats, SurfaceLoopsAreNumberedAndShellElementsUsed) {
  const QuadArrays cylinder = open_cylinder(8, 3);
  const std::string dir = test::temp_dir();
  write_mesh(dir + "/c.inp", cylinder.V, cylinder.Q);
  const ElementFile inp = test::read_inp(dir + "/c.inp");
  EXPECT_EQ(inp.face_types, std::set<std::string>{"S4"});
  EXPECT_EQ(inp.surface_group, "surface");
  write_mesh(dir + "/c.msh", cylinder.V, cylinder.Q);
  const ElementFile msh = test::read_msh(dir + "/c.msh");
  EXPECT_EQ(msh.surface_group, "surface");
  for (const ElementFile* file : {&inp, &msh}) {
    ASSERT_EQ(file->edges.size(), 2u);
    EXPECT_EQ(file->edges.at("boundary_1").size(), 8u);
    EXPECT_EQ(file->edges.at("boundary_2").size(), 8u);
    test::expect_groups_cover_boundary(*file);
  }
  // The loops are numbered by their centroids: boundary_1 is the bottom (z = 0) one.
  for (int v : inp.group_nodes.at("boundary_1")) EXPECT_EQ(inp.nodes[static_cast<std::size_t>(v)][2], 0.0);
}

TEST(ElementFormats, ClosedSurfaceHasOnlyTheSurfaceGroup) {
  const QuadArrays torus = quad_torus(8, 6, 2, 0.5);
  const std::string path = test::temp_dir() + "/torus.vtu";
  write_mesh(path, torus.V, torus.Q);
  const ElementFile file = test::read_vtu(path);
  EXPECT_EQ(file.faces.size(), 48u);
  EXPECT_TRUE(file.edges.empty());
  EXPECT_EQ(file.surface_group, "surface");
  const MeshGroups groups = group_boundary_loops("torus.msh", torus.V, torus.Q);
  EXPECT_FALSE(groups.planar);
  EXPECT_TRUE(groups.loops.empty());
}

TEST(ElementFormats, TwoComponentsGiveNumberedOuterLoops) {
  const QuadArrays grid = quad_grid(3, 1, 3, 1);
  Eigen::MatrixXi apart(2, 4);   // squares [0,1] and [2,3]: no shared vertex
  apart << grid.Q.row(0), grid.Q.row(2);
  const MeshGroups groups = group_boundary_loops("two.msh", grid.V, apart);
  EXPECT_TRUE(groups.planar);
  ASSERT_EQ(groups.loops.size(), 2u);
  EXPECT_EQ(groups.loops[0].name, "outer_1");
  EXPECT_EQ(groups.loops[1].name, "outer_2");
  EXPECT_EQ(groups.loops[0].halfedges.size(), 4u);
}

TEST(ElementFormats, NonManifoldOrInconsistentMeshesAreRefusedAndNothingIsWritten) {
  const QuadArrays grid = quad_grid(2, 1, 2, 1);
  const std::string dir = test::temp_dir();
  Eigen::MatrixXi flipped = grid.Q;
  flipped.row(1) = grid.Q.row(1).reverse().eval();
  EXPECT_NE(test::input_error_message([&] { write_mesh(dir + "/flipped.msh", grid.V, flipped); })
                .find("oriented oppositely"),
            std::string::npos);
  Eigen::MatrixXd V(7, 3);   // two squares sharing only vertex 0: loops touch there
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, -1, 0, 0, -1, -1, 0, 0, -1, 0;
  Eigen::MatrixXi bowtie(2, 4);
  bowtie << 0, 1, 2, 3, 0, 4, 5, 6;
  EXPECT_EQ(test::input_error_message([&] { write_mesh(dir + "/bowtie.vtu", V, bowtie); }),
            "cannot write " + dir + "/bowtie.vtu: boundary loops touch at vertex 0 (non-manifold vertex)");
  Eigen::MatrixXi fan(3, 4);   // three quads on edge 0–1
  Eigen::MatrixXd W(8, 3);
  W << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 1, -1, 0, 0, -1, 0, 1, 0, 1, 0, 0, 1;
  fan << 0, 1, 2, 3, 1, 0, 5, 4, 0, 1, 6, 7;
  EXPECT_NE(test::input_error_message([&] { write_mesh(dir + "/fan.inp", W, fan); }).find("belongs to 3 faces"),
            std::string::npos);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(ElementFormats, UvMeshesAndPolylinesAreOnlyWrittenAsObj) {
  const QuadArrays grid = quad_grid(1, 1);
  const std::string dir = test::temp_dir();
  EXPECT_EQ(test::input_error_message(
                [&] { write_obj_with_uv(dir + "/flat.msh", grid.V, grid.Q, Eigen::MatrixXd::Zero(4, 2)); }),
            "cannot write " + dir + "/flat.msh: a mesh with per-corner uv cannot be written as .msh (use .obj)");
  EXPECT_EQ(test::input_error_message([&] { write_polylines_obj(dir + "/s.Vtu", {grid.V}); }),
            "cannot write " + dir + "/s.Vtu: polylines cannot be written as .vtu (use .obj)");
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace rq
