// The MSH writer's CAD surface groups (src/io/write_msh.cpp): read back through the Gmsh API,
// every CAD surface is a physical surface of exactly its faces, besides "surface" and the loops.
#include <gmsh.h>
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <stdexcept>

#include "ricciquad/io/write_mesh.h"
#include "test_support.h"

namespace rq::test {
namespace {

/// Physical surface name → its element tags, and physical curve names, of a .msh read by Gmsh.
struct MshGroups {
  std::map<std::string, std::set<std::size_t>> surfaces;
  std::set<std::string> curves;
  std::size_t nodes = 0;
};

MshGroups read_groups(const std::string& path) {
  MshGroups out;
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::open(path);
  std::vector<std::size_t> tags;
  std::vector<double> xyz, uvw;
  gmsh::model::mesh::getNodes(tags, xyz, uvw);
  out.nodes = tags.size();
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups);
  for (const auto& [dim, tag] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(dim, tag, name);
    if (dim == 1) out.curves.insert(name);
    if (dim != 2) continue;
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities);
    for (int entity : entities) {
      std::vector<int> types;
      std::vector<std::vector<std::size_t>> elements, nodes;
      gmsh::model::mesh::getElements(types, elements, nodes, dim, entity);
      for (const auto& e : elements) out.surfaces[name].insert(e.begin(), e.end());
    }
  }
  gmsh::finalize();
  return out;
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
  const MshGroups g = read_groups(path);
  EXPECT_EQ(g.nodes, 8u);
  EXPECT_EQ(g.surfaces.at("surface"), (std::set<std::size_t>{1, 2, 3}));   // element f + 1 is face f
  EXPECT_EQ(g.surfaces.at("cad_surface_7"), (std::set<std::size_t>{1, 3}));
  EXPECT_EQ(g.surfaces.at("cad_surface_3"), (std::set<std::size_t>{2}));
  EXPECT_EQ(g.surfaces.size(), 3u);
  EXPECT_EQ(g.curves, std::set<std::string>{"boundary_1"});
}

TEST(WriteMsh, WithoutTagsTheSurfaceIsOneEntityAsBefore) {
  Eigen::MatrixXd V;
  Eigen::MatrixXi Q;
  strip(V, Q);
  const std::string path = temp_dir() + "/strip.msh";
  write_mesh(path, V, Q);
  const MshGroups g = read_groups(path);
  EXPECT_EQ(g.surfaces.size(), 1u);
  EXPECT_EQ(g.surfaces.at("surface"), (std::set<std::size_t>{1, 2, 3}));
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
