// CAD models loaded for the pipeline (load_cad in src/pipeline/load_input.cpp): validated, closed
// parts oriented outward, the CAD surface of every triangle and the curves kept on the final indices.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <map>
#include <set>

#include "ricciquad/mesh/mesh.h"
#include "ricciquad/pipeline/load_input.h"
#include "ricciquad/pipeline/mesh_info.h"
#include "test_support.h"

namespace rq::test {
namespace {

std::string write_model(const std::string& name, const std::string& text) {
  const std::string path = temp_dir() + "/" + name;
  write_text(path, text);
  return path;
}

double signed_volume(const LoadedInput& in) {
  double volume = 0;
  for (int f = 0; f < in.F.rows(); ++f) {
    const Eigen::Vector3d a = in.V.row(in.F(f, 0)), b = in.V.row(in.F(f, 1)), c = in.V.row(in.F(f, 2));
    volume += a.dot(b.cross(c)) / 6;
  }
  return volume;
}

TEST(LoadCad, UnitBoxIsValidClosedOutwardWithItsTags) {
  const LoadedInput box =
      load_input(write_model("box.geo", "SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, 1, 1, 1};\n"));
  ASSERT_TRUE(box.from_cad());
  EXPECT_FALSE(box.from_domain);
  EXPECT_NEAR(signed_volume(box), 1.0, 1e-9);   // outward normals enclose +1
  const Mesh mesh(static_cast<int>(box.V.rows()), box.F);
  EXPECT_EQ(mesh.nVertices() - mesh.nEdges() + mesh.nFaces(), 2);
  EXPECT_EQ(box.cad_surfaces.size(), 6u);
  ASSERT_EQ(box.cad_surface.size(), static_cast<std::size_t>(box.F.rows()));
  // Each box face is one axis-aligned unit square: its triangles share one normal, the surface's.
  std::map<int, Eigen::Vector3d> normal_of;
  for (int f = 0; f < box.F.rows(); ++f) {
    const Eigen::Vector3d a = box.V.row(box.F(f, 0)), b = box.V.row(box.F(f, 1)), c = box.V.row(box.F(f, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    const int s = box.cad_surface[static_cast<std::size_t>(f)];
    if (!normal_of.count(s)) normal_of[s] = n;
    EXPECT_GT(n.dot(normal_of[s]), 1 - 1e-9) << "triangle " << f << " of surface " << s;
  }
  EXPECT_EQ(normal_of.size(), 6u);
  // Curves on the final indices: each edge joins two triangles of its two surfaces.
  std::map<std::pair<int, int>, std::set<int>> on_edge;
  for (int f = 0; f < box.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = box.F(f, k), b = box.F(f, (k + 1) % 3);
      on_edge[{std::min(a, b), std::max(a, b)}].insert(box.cad_surface[static_cast<std::size_t>(f)]);
    }
  ASSERT_EQ(box.cad_curves.size(), 12u);
  for (const CadCurve& curve : box.cad_curves)
    for (const auto& [a, b] : curve.edges)
      EXPECT_EQ(on_edge.at({std::min(a, b), std::max(a, b)}), std::set<int>(curve.surfaces.begin(), curve.surfaces.end()));
}

TEST(LoadCad, MeshFilesAndDomainsHaveNoCadEntities) {
  const LoadedInput mesh = load_input(example("eight.obj"));
  EXPECT_FALSE(mesh.from_cad());
  EXPECT_TRUE(mesh.cad_surface.empty());
  EXPECT_TRUE(mesh.cad_curves.empty());
}

TEST(LoadCad, TwoSeparatePartsOrAnInnerWallAreRefusedByValidation) {
  const std::string two = write_model("two.geo", "SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, 1, 1, 1};\n"
                                                 "Box(2) = {3, 0, 0, 1, 1, 1};\n");
  EXPECT_NE(input_error_message([&] { load_input(two); }).find("two.geo"), std::string::npos);
  // Two boxes glued on a face: the shared wall makes edges of three surfaces.
  const std::string glued = write_model("glued.geo", "SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, 1, 1, 1};\n"
                                                     "Box(2) = {1, 0, 0, 1, 1, 1};\nCoherence;\n");
  const std::string message = input_error_message([&] { load_input(glued); });
  EXPECT_NE(message.find("glued.geo"), std::string::npos) << message;
  EXPECT_NE(message.find("manifold"), std::string::npos) << message;
}

TEST(LoadCad, InfoCountsTheCadSurfacesAndCurves) {
  const MeshInfo info = input_info(example("bracket.step"));
  ASSERT_TRUE(info.valid()) << info.error_summary;
  EXPECT_TRUE(info.from_cad);
  EXPECT_EQ(info.cad_surfaces, 21);
  EXPECT_GE(info.cad_curves, 40);
  EXPECT_EQ(info.topology->genus, 4);   // four bolt holes
  EXPECT_EQ(info.topology->boundary_loop_sizes.size(), 0u);
  EXPECT_NE(mesh_info_text(info).find("CAD surfaces 21"), std::string::npos);
  EXPECT_NE(mesh_info_json(info).find("\"cad_surfaces\": 21"), std::string::npos);
}

}  // namespace
}  // namespace rq::test
