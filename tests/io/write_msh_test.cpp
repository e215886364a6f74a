// The MSH writer's CAD surface groups (src/io/write_msh.cpp): read back through the Gmsh API,
// every CAD surface is a physical surface of exactly its faces, besides "surface" and the loops,
// and every CAD curve a physical curve of exactly its edges.
#include <gtest/gtest.h>

#include <array>
#include <set>
#include <stdexcept>

#include "element_files.h"
#include "ricciquad/io/write_mesh.h"

namespace rq::test {
namespace {

/// The physical curve names of a .msh as read back.
std::set<std::string> curve_groups(const ElementFile& file) {
  std::set<std::string> names;
  for (const auto& [name, edges] : file.edges) names.insert(name);
  return names;
}

/// A 3×1 strip of unit quads in the plane z = 1 (so it is a surface, not a planar domain).
void strip(Eigen::MatrixXd& V, Eigen::MatrixXi& Q) {
  V.resize(8, 3);
  for (int i = 0; i < 4; ++i) {
    V.row(i) << i, 0, 1;
    V.row(4 + i) << i, 1, 1;
  }
  Q.resize(3, 4);
  for (int i = 0; i < 3; ++i) Q.row(i) << i, i + 1, 5 + i, 4 + i;
}

TEST(WriteMsh, OnePhysicalSurfacePerCadSurfaceBesidesTheWholeSurface) {
  Eigen::MatrixXd V;
  Eigen::MatrixXi Q;
  strip(V, Q);
  const std::string path = temp_dir() + "/strip.msh";
  write_mesh(path, V, Q, {7, 3, 7});
  const ElementFile g = read_msh(path);
  EXPECT_EQ(g.nodes.size(), 8u);
  EXPECT_EQ(g.faces.size(), 3u);   // each quad once, although it is in two groups
  EXPECT_EQ(g.surface_group, "surface");
  EXPECT_EQ(g.surface_elements.at("surface"), (std::set<std::size_t>{1, 2, 3}));   // element f + 1 is face f
  EXPECT_EQ(g.surface_elements.at("cad_surface_7"), (std::set<std::size_t>{1, 3}));
  EXPECT_EQ(g.surface_elements.at("cad_surface_3"), (std::set<std::size_t>{2}));
  EXPECT_EQ(g.surface_elements.size(), 3u);
  EXPECT_EQ(curve_groups(g), std::set<std::string>{"boundary_1"});
}

TEST(WriteMsh, OnePhysicalCurvePerCadCurveOfItsEdges) {
  Eigen::MatrixXd V;
  Eigen::MatrixXi Q;
  strip(V, Q);
  const std::string path = temp_dir() + "/strip.msh";
  // The inner edges x = 1 and x = 2 between the three quads, each on its own CAD curve.
  write_mesh(path, V, Q, {7, 3, 7}, {{11, {{1, 5}}}, {12, {{2, 6}}}});
  const ElementFile g = read_msh(path);
  EXPECT_EQ(g.nodes.size(), 8u);   // every node once, whichever entity holds it
  EXPECT_EQ(g.faces.size(), 3u);
  EXPECT_EQ(curve_groups(g), (std::set<std::string>{"boundary_1", "cad_curve_11", "cad_curve_12"}));
  ASSERT_EQ(g.edges.at("cad_curve_11").size(), 1u);
  EXPECT_EQ(g.edges.at("cad_curve_11")[0], (std::array<int, 2>{1, 5}));
  EXPECT_EQ(g.group_nodes.at("cad_curve_12"), (std::set<int>{2, 6}));
  EXPECT_EQ(g.surface_elements.at("cad_surface_7"), (std::set<std::size_t>{1, 3}));
  EXPECT_THROW(write_mesh(path, V, Q, {7, 3, 7}, {{11, {{1, 1}}}}), std::logic_error);
}

TEST(WriteMsh, WithoutTagsTheSurfaceIsOneEntityAsBefore) {
  Eigen::MatrixXd V;
  Eigen::MatrixXi Q;
  strip(V, Q);
  const std::string path = temp_dir() + "/strip.msh";
  write_mesh(path, V, Q);
  const ElementFile g = read_msh(path);
  EXPECT_EQ(g.surface_elements.size(), 1u);
  EXPECT_EQ(g.surface_elements.at("surface"), (std::set<std::size_t>{1, 2, 3}));
  EXPECT_EQ(read_text(path).find("cad_surface"), std::string::npos);
}

TEST(WriteMsh, OtherFormatsIgnoreTheTagsAndAWrongCountIsABug) {
  Eigen::MatrixXd V;
  Eigen::MatrixXi Q;
  strip(V, Q);
  const std::string dir = temp_dir();
  for (const char* name : {"/s.obj", "/s.vtk", "/s.vtu", "/s.inp"}) EXPECT_NO_THROW(write_mesh(dir + name, V, Q, {1, 2, 3}));
  EXPECT_THROW(write_mesh(dir + "/bad.msh", V, Q, {1, 2}), std::logic_error);
}

}  // namespace
}  // namespace rq::test
