// Cross fields aligned to feature curves (docs/design.md §4a): hard constraints on both sides of a
// feature edge, sector valences, Poincaré–Hopf per region, and prescribed valences on features.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/core/error.h"
#include "ricciquad/field/cross_field.h"
#include "ricciquad/field/smoothest_field.h"
#include "ricciquad/io/read_mesh.h"
#include "ricciquad/mesh/feature_edges.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"
#include "ricciquad/mesh/validate.h"
#include "test_support.h"

namespace rq {
namespace {

Mesh make_mesh(const TriangleArrays& m) { return Mesh(static_cast<int>(m.V.rows()), m.F); }

/// The grid's vertices on row j joined into a feature line from the left side to the right.
FeatureCurves grid_row(int nx, int j) {
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < nx; ++i) pairs.emplace_back(j * (nx + 1) + i, j * (nx + 1) + i + 1);
  return make_feature_curves(pairs);
}

/// The grid's vertices on column i joined into a feature line from the bottom side to the top.
FeatureCurves grid_column(int nx, int ny, int i) {
  std::vector<std::pair<int, int>> pairs;
  for (int j = 0; j < ny; ++j) pairs.emplace_back(j * (nx + 1) + i, (j + 1) * (nx + 1) + i);
  return make_feature_curves(pairs);
}

/// 4·(field angle − direction of the constrained edge) in every face fixed to a feature edge,
/// re-derived from the positions (not the field's own frame): must be a multiple of 2π.
void expect_aligned_with_features(const Mesh& mesh, const Eigen::MatrixXd& V, const CrossField& field,
                                  const EdgeData<char>& feature) {
  int checked = 0;
  for (int f = 0; f < mesh.nFaces(); ++f) {
    const Halfedge h = constraint_halfedge(mesh, field.corner_angles, feature, Face{f});
    if (h.idx < 0 || !feature[mesh.edge(h)]) continue;
    // The angle of h against halfedge 3f in the face's plane, from the positions.
    const Eigen::Vector3d e0 = V.row(mesh.head(Halfedge{3 * f}).idx) - V.row(mesh.tail(Halfedge{3 * f}).idx);
    const Eigen::Vector3d eh = V.row(mesh.head(h).idx) - V.row(mesh.tail(h).idx);
    const Eigen::Vector3d e1 = V.row(mesh.head(Halfedge{3 * f + 1}).idx) - V.row(mesh.tail(Halfedge{3 * f + 1}).idx);
    const Eigen::Vector3d n = e0.cross(e1).normalized();
    const double a = std::atan2(e0.cross(eh).dot(n), e0.dot(eh));
    EXPECT_NEAR(std::remainder(4 * (field.angle[f] - a), 2 * M_PI), 0.0, 1e-8) << "face " << f;
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

/// Σ_inner (4 − k) + Σ_border vertices and sectors (2 − k) − 4χ, per region between features,
/// with χ counted on the region cut open along them.
std::vector<int> region_imbalance(const Mesh& mesh, const EdgeData<char>& feature, const VertexData<int>& k,
                                  const VertexData<std::vector<int>>& sector_k) {
  const std::vector<int> region = feature_regions(mesh, feature);
  int regions = 0;
  for (int r : region) regions = std::max(regions, r + 1);
  std::vector<int> chi(static_cast<std::size_t>(regions), 0), units(static_cast<std::size_t>(regions), 0);
  auto of = [&](Corner c) { return static_cast<std::size_t>(region[static_cast<std::size_t>(mesh.face(c).idx)]); };
  for (int f = 0; f < mesh.nFaces(); ++f) chi[static_cast<std::size_t>(region[static_cast<std::size_t>(f)])] += 1;
  for (int e = 0; e < mesh.nEdges(); ++e) {
    const Halfedge h = mesh.halfedge(Edge{e});
    chi[of(mesh.corner(h))] -= 1;
    if (feature[e]) chi[of(mesh.corner(mesh.twin(h)))] -= 1;
  }
  for (int v = 0; v < mesh.nVertices(); ++v) {
    const std::vector<Sector> sectors = feature_sectors(mesh, feature, Vertex{v});
    if (sectors.empty()) {
      const std::size_t r = of(mesh.corner(mesh.halfedge(Vertex{v})));
      chi[r] += 1;
      units[r] += (mesh.isBoundary(Vertex{v}) ? 2 : 4) - k[v];
      continue;
    }
    EXPECT_EQ(sector_k[v].size(), sectors.size()) << v;
    for (std::size_t i = 0; i < sectors.size(); ++i) {
      chi[of(sectors[i].corners.front())] += 1;
      units[of(sectors[i].corners.front())] += 2 - sector_k[v][i];
    }
  }
  std::vector<int> imbalance;
  for (int r = 0; r < regions; ++r) imbalance.push_back(units[r] - 4 * chi[r]);
  return imbalance;
}

/// Per-vertex sector valences as ConeSet::sectors lists them.
std::vector<SectorValence> sector_list(const Mesh& mesh, const EdgeData<char>& feature,
                                       const VertexData<std::vector<int>>& sector_k) {
  std::vector<SectorValence> list;
  for (int v = 0; v < mesh.nVertices(); ++v) {
    const std::vector<Sector> sectors = feature_sectors(mesh, feature, Vertex{v});
    for (std::size_t i = 0; i < sectors.size(); ++i) list.push_back({v, sectors[i].after, sector_k[v][i]});
  }
  return list;
}

CrossField feature_field(const Mesh& mesh, const Eigen::MatrixXd& V, const EdgeData<char>& feature) {
  SmoothestFieldOptions options;
  options.feature = feature;
  return smoothest_cross_field(mesh, V, options);
}

TEST(FieldFeatures, AStraightLineAcrossAFlatSquareIsFollowedWithoutSingularity) {
  const TriangleArrays grid = grid_rectangle(8, 8, 1.0, 1.0);
  const Mesh mesh = make_mesh(grid);
  const EdgeData<char> feature = feature_edge_flags(mesh, grid_row(8, 3));
  const CrossField field = feature_field(mesh, grid.V, feature);
  expect_aligned_with_features(mesh, grid.V, field, feature);
  // The line is axis-aligned, so the whole field is: every face's direction is a multiple of π/2.
  for (int f = 0; f < mesh.nFaces(); ++f) {
    const Eigen::Vector3d d = grid.V.row(grid.F(f, 1)) - grid.V.row(grid.F(f, 0));
    EXPECT_NEAR(std::remainder(4 * (std::atan2(d.y(), d.x()) + field.angle[f]), 2 * M_PI), 0.0, 1e-8) << f;
  }
  const VertexData<int> k = field_valences(mesh, field);
  const VertexData<std::vector<int>> sector_k = field_sector_valences(mesh, field, feature);
  for (int v = 0; v < mesh.nVertices(); ++v) {
    const bool on_line = v / 9 == 3;
    if (!mesh.isBoundary(Vertex{v})) {
      EXPECT_EQ(k[v], 4) << v;
      if (on_line) {
        EXPECT_EQ(sector_k[v], (std::vector<int>{2, 2})) << v;
      }
    } else if (on_line) {
      EXPECT_EQ(k[v], 2) << v;   // the line meets the side at right angles: two quarter-turn sectors
      EXPECT_EQ(sector_k[v], (std::vector<int>{1, 1})) << v;
    }
    if (!on_line) {
      EXPECT_TRUE(sector_k[v].empty()) << v;
    }
  }
  for (int imbalance : region_imbalance(mesh, feature, k, sector_k)) EXPECT_EQ(imbalance, 0);
}

TEST(FieldFeatures, TwoCrossingLinesGiveFourQuarterSectorsAtTheCrossing) {
  const TriangleArrays grid = grid_rectangle(8, 8, 1.0, 1.0);
  const Mesh mesh = make_mesh(grid);
  const EdgeData<char> feature = feature_edge_flags(mesh, merge_feature_curves(grid_row(8, 4), grid_column(8, 8, 4)));
  const CrossField field = feature_field(mesh, grid.V, feature);
  expect_aligned_with_features(mesh, grid.V, field, feature);
  const VertexData<int> k = field_valences(mesh, field);
  const VertexData<std::vector<int>> sector_k = field_sector_valences(mesh, field, feature);
  EXPECT_EQ(k[4 * 9 + 4], 4);
  EXPECT_EQ(sector_k[4 * 9 + 4], (std::vector<int>{1, 1, 1, 1}));
  for (int imbalance : region_imbalance(mesh, feature, k, sector_k)) EXPECT_EQ(imbalance, 0);
}

TEST(FieldFeatures, AllZeroFeatureFlagsChangeNothing) {
  const TriangleArrays m = cube_surface(5, true);
  const Mesh mesh = make_mesh(m);
  const CrossField plain = smoothest_cross_field(mesh, m.V);
  const CrossField flagged = feature_field(mesh, m.V, EdgeData<char>(static_cast<std::size_t>(mesh.nEdges()), 0));
  EXPECT_EQ(plain.angle.raw(), flagged.angle.raw());
  const VertexData<int> k = field_valences(mesh, plain);
  const CornerData<double> angles = corner_angles(mesh, edge_lengths(mesh, m.V));
  EXPECT_EQ(cone_connection(mesh, angles, k).raw(),
            cone_connection(mesh, angles, k, EdgeData<char>(static_cast<std::size_t>(mesh.nEdges()), 0)).raw());
}

TEST(FieldFeatures, CubeWithItsTwelveEdgesAsFeaturesHasThreeQuarterSectorsAtEachCorner) {
  const TriangleArrays cube = cube_surface(4, false);
  const Mesh mesh = make_mesh(cube);
  const EdgeData<char> feature = feature_edge_flags(mesh, sharp_edges(mesh, cube.V, M_PI / 4));
  const CrossField field = feature_field(mesh, cube.V, feature);
  expect_aligned_with_features(mesh, cube.V, field, feature);
  const VertexData<int> k = field_valences(mesh, field);
  const VertexData<std::vector<int>> sector_k = field_sector_valences(mesh, field, feature);
  int corners = 0;
  for (int v = 0; v < mesh.nVertices(); ++v) {
    if (k[v] == 4) continue;
    EXPECT_EQ(k[v], 3) << v;
    EXPECT_EQ(sector_k[v], (std::vector<int>{1, 1, 1})) << v;
    ++corners;
  }
  EXPECT_EQ(corners, 8);
  for (int imbalance : region_imbalance(mesh, feature, k, sector_k)) EXPECT_EQ(imbalance, 0);
  // The prescribed-valence field reproduces them, aligned too.
  const std::optional<CrossField> prescribed =
      cross_field_with_valences(mesh, cube.V, k, feature, sector_list(mesh, feature, sector_k));
  ASSERT_TRUE(prescribed.has_value());
  expect_aligned_with_features(mesh, cube.V, *prescribed, feature);
  EXPECT_EQ(field_sector_valences(mesh, *prescribed, feature).raw(), sector_k.raw());
}

TEST(FieldFeatures, PrescribedConesBesideAFeatureLineAreReproducedAndTheLineStaysAligned) {
  const TriangleArrays grid = grid_rectangle(12, 12, 1.0, 1.0);
  const Mesh mesh = make_mesh(grid);
  const EdgeData<char> feature = feature_edge_flags(mesh, grid_row(12, 6));
  const CrossField plain = feature_field(mesh, grid.V, feature);
  VertexData<int> k = field_valences(mesh, plain);
  // A (3, 5) pair in the upper half: vertices (4, 9) and (8, 9) of the 13×13 grid of vertices.
  k[9 * 13 + 4] = 3;
  k[9 * 13 + 8] = 5;
  const std::vector<SectorValence> sectors = sector_list(mesh, feature, field_sector_valences(mesh, plain, feature));
  const std::optional<CrossField> field = cross_field_with_valences(mesh, grid.V, k, feature, sectors);
  ASSERT_TRUE(field.has_value());
  EXPECT_EQ(field_valences(mesh, *field).raw(), k.raw());
  expect_aligned_with_features(mesh, grid.V, *field, feature);
  // A sector without a valence is refused.
  EXPECT_THROW(cross_field_with_valences(mesh, grid.V, k, feature, {}), InputError);
}

TEST(FieldFeatures, ConeConnectionRefusesARegionThatBreaksGaussBonnet) {
  // The line cuts the square into two rectangles; a valence-3 cone in one of them and a
  // valence-5 cone in the other balance the surface but neither region.
  const TriangleArrays grid = grid_rectangle(8, 8, 1.0, 1.0);
  const Mesh mesh = make_mesh(grid);
  const EdgeData<char> feature = feature_edge_flags(mesh, grid_row(8, 4));
  const CrossField field = feature_field(mesh, grid.V, feature);
  VertexData<int> k = field_valences(mesh, field);
  k[2 * 9 + 4] = 3;
  k[6 * 9 + 4] = 5;
  const CornerData<double> angles = corner_angles(mesh, edge_lengths(mesh, grid.V));
  EXPECT_THROW(cone_connection(mesh, angles, k, feature, field_sector_valences(mesh, field, feature)), InputError);
}

TEST(FieldFeatures, FandiskFieldFollowsItsSharpEdgesAndBalancesEveryRegion) {
  const ValidatedMesh m = validate(read_mesh(test::shared_mesh("fandisk.off")));
  ASSERT_TRUE(m.ok());
  const Mesh mesh(static_cast<int>(m.V.rows()), m.F);
  const EdgeData<char> feature = feature_edge_flags(mesh, sharp_edges(mesh, m.V, 35 * M_PI / 180));
  ASSERT_TRUE(any_feature(feature));
  const CrossField field = feature_field(mesh, m.V, feature);
  expect_aligned_with_features(mesh, m.V, field, feature);
  const VertexData<int> k = field_valences(mesh, field);
  int total = 0;
  for (int v = 0; v < mesh.nVertices(); ++v) total += 4 - k[v];
  EXPECT_EQ(total, 4 * (mesh.nVertices() - mesh.nEdges() + mesh.nFaces()));
  for (int imbalance : region_imbalance(mesh, feature, k, field_sector_valences(mesh, field, feature)))
    EXPECT_EQ(imbalance, 0);
}

}  // namespace
}  // namespace rq
