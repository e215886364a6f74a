// Automatic cones with feature curves (docs/design.md §4a): sector valences from the geometry,
// Gauss–Bonnet on the surface and on every region between the curves, cones kept off the curves.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "ricciquad/cones/auto_cones.h"
#include "ricciquad/cones/region_gauss_bonnet.h"
#include "ricciquad/io/read_mesh.h"
#include "ricciquad/mesh/edge_distance.h"
#include "ricciquad/mesh/feature_edges.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"
#include "ricciquad/mesh/isotropic_remesh.h"
#include "ricciquad/mesh/topology.h"
#include "ricciquad/mesh/validate.h"
#include "cone_sets.h"
#include "test_support.h"

namespace rq {
namespace {

TEST(AutoConesFeatures, ABoxWithItsTwelveEdgesAsFeaturesGetsItsEightCornersOfThreeQuarterSectors) {
  const TriangleArrays cube = cube_surface(6, false);
  const Mesh mesh(static_cast<int>(cube.V.rows()), cube.F);
  AutoConeOptions options;
  options.target_edge = 0.05;
  options.features = sharp_edges(mesh, cube.V, M_PI / 4);
  ASSERT_EQ(options.features.edges.size(), 12u * 6u);
  const AutoCones a = auto_cones(mesh, cube.V, options);
  ASSERT_EQ(a.spec.cones.size(), 8u);
  EXPECT_TRUE(a.spec.corner_list.empty());
  const EdgeData<char> feature = feature_edge_flags(mesh, options.features);
  for (const ConeEntry& c : a.spec.cones) {
    EXPECT_EQ(c.valence, 3);
    EXPECT_EQ(feature_sectors(mesh, feature, Vertex{*c.vertex}).size(), 3u) << *c.vertex;   // a box corner
  }
  EXPECT_EQ(test::curvature_units(a.spec), 8);
  const ConeSet set = resolve_cones(a.spec, mesh, cube.V, feature);
  for (const SectorValence& s : set.sectors)
    EXPECT_EQ(s.valence, set.valence[s.vertex] == 3 ? 1 : 2) << "vertex " << s.vertex;
  EXPECT_NO_THROW(require_region_gauss_bonnet(mesh, set, feature));
}

TEST(AutoConesFeatures, AStraightLineAcrossASquareAddsNoCone) {
  const TriangleArrays grid = grid_rectangle(10, 10, 1.0, 1.0);
  const Mesh mesh(static_cast<int>(grid.V.rows()), grid.F);
  AutoConeOptions options;
  options.target_edge = 0.1;
  std::vector<std::pair<int, int>> line;
  for (int i = 0; i < 10; ++i) line.emplace_back(5 * 11 + i, 5 * 11 + i + 1);
  options.features = make_feature_curves(line);
  const AutoCones a = auto_cones(mesh, grid.V, options);
  EXPECT_TRUE(a.spec.cones.empty());
  ASSERT_EQ(a.spec.corner_list.size(), 4u);   // the square's corners; the line's ends are straight (1 + 1)
  for (const ConeEntry& c : a.spec.corner_list) EXPECT_EQ(c.valence, 1);
}

TEST(AutoConesFeatures, AFeaturePairThatIsNotAnEdgeIsAnInputError) {
  const TriangleArrays grid = grid_rectangle(4, 4, 1.0, 1.0);
  const Mesh mesh(static_cast<int>(grid.V.rows()), grid.F);
  AutoConeOptions options;
  options.target_edge = 0.25;
  options.features = make_feature_curves({{0, 24}});
  EXPECT_THROW(auto_cones(mesh, grid.V, options), InputError);
}

TEST(AutoConesFeatures, FandiskBalancesEveryRegionAndKeepsItsConesOffTheSharpEdges) {
  const ValidatedMesh m = validate(read_mesh(test::shared_mesh("fandisk.off")));
  ASSERT_TRUE(m.ok());
  const Mesh mesh(static_cast<int>(m.V.rows()), m.F);
  AutoConeOptions options;
  options.target_edge = 3 * mean_edge_length(m.V, m.F);
  options.features = sharp_edges(mesh, m.V, 35 * M_PI / 180);
  const AutoCones a = auto_cones(mesh, m.V, options);
  EXPECT_EQ(test::curvature_units(a.spec), 4 * topology(mesh, m.V).euler);
  const EdgeData<char> feature = feature_edge_flags(mesh, options.features);
  const ConeSet set = resolve_cones(a.spec, mesh, m.V, feature);
  EXPECT_NO_THROW(require_region_gauss_bonnet(mesh, set, feature));
  std::vector<int> on_feature;
  for (int v = 0; v < mesh.nVertices(); ++v)
    if (!feature_sectors(mesh, feature, Vertex{v}).empty()) on_feature.push_back(v);
  const VertexData<double> to_feature = edge_distance(mesh, edge_lengths(mesh, m.V), on_feature);
  int feature_corners = 0;
  for (const ConeEntry& c : a.spec.cones) {
    const std::vector<Sector> sectors = feature_sectors(mesh, feature, Vertex{*c.vertex});
    if (!sectors.empty()) {
      // A feature corner keeps the valence its rounded sector angles sum to.
      ++feature_corners;
      continue;
    }
    EXPECT_TRUE(c.valence == 3 || c.valence == 5) << "cone at " << *c.vertex;
    EXPECT_GE(to_feature[*c.vertex], options.target_edge) << "cone at " << *c.vertex;
  }
  EXPECT_GT(feature_corners, 0);
}

TEST(AutoConesFeatures, SharedMeshesWithTheirSharpEdgesBalanceEveryRegion) {
  int checked = 0;
  for (const std::string& name : test::shared_mesh_names()) {
    const ValidatedMesh m = validate(read_mesh(test::shared_mesh(name)));
    if (!m.ok()) continue;
    const Mesh mesh(static_cast<int>(m.V.rows()), m.F);
    AutoConeOptions options;
    options.features = sharp_edges(mesh, m.V, 35 * M_PI / 180);   // the pipeline's default
    if (options.features.empty()) continue;
    const EdgeData<double> lengths = edge_lengths(mesh, m.V);
    double mean = 0;
    for (double l : lengths.raw()) mean += l;
    options.target_edge = 3 * mean / static_cast<double>(lengths.size());
    try {
      const AutoCones a = auto_cones(mesh, m.V, options);
      EXPECT_EQ(test::curvature_units(a.spec), 4 * topology(mesh, m.V).euler) << name;
      const EdgeData<char> feature = feature_edge_flags(mesh, options.features);
      EXPECT_NO_THROW(require_region_gauss_bonnet(mesh, resolve_cones(a.spec, mesh, m.V, feature), feature)) << name;
      ++checked;
    } catch (const InputError& e) {
      // A region between sharp edges with no interior vertex for the charge it needs (the noisy
      // creases of scanned meshes, e.g. bunny and kitten at 35°) is refused with that reason.
      EXPECT_NE(std::string(e.what()).find("region between feature curves"), std::string::npos) << name << ": " << e.what();
    }
  }
  EXPECT_GE(checked, 3);
}

}  // namespace
}  // namespace rq
