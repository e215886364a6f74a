// Feature curves: sharp edges of a box, flags, midpoint splits, sectors and regions.
#include "ricciquad/mesh/feature_edges.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "ricciquad/conformal/cone_refinement.h"
#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"

namespace rq {
namespace {

Mesh mesh_of(const TriangleArrays& a) { return Mesh(static_cast<int>(a.V.rows()), a.F); }

TEST(FeatureCurves, PairsAreOrderedSortedAndUnique) {
  const FeatureCurves f = make_feature_curves({{5, 2}, {2, 5}, {1, 3}});
  ASSERT_EQ(f.edges.size(), 2u);
  EXPECT_EQ(f.edges[0], std::make_pair(1, 3));
  EXPECT_EQ(f.edges[1], std::make_pair(2, 5));
  EXPECT_THROW(make_feature_curves({{4, 4}}), InputError);
  EXPECT_THROW(make_feature_curves({{-1, 2}}), InputError);
}

TEST(FeatureCurves, TheBoxHasItsTwelveEdgesSharpAndNothingElse) {
  const TriangleArrays box = cube_surface(4, false);
  const Mesh mesh = mesh_of(box);
  const FeatureCurves sharp = sharp_edges(mesh, box.V, 35 * M_PI / 180);
  EXPECT_EQ(sharp.edges.size(), 12u * 4u);   // 12 box edges of 4 mesh edges each
  for (const auto& [a, b] : sharp.edges) {   // both ends on a box edge: two coordinates at ±1
    for (int v : {a, b}) {
      int extreme = 0;
      for (int k = 0; k < 3; ++k) extreme += std::abs(std::abs(box.V(v, k)) - 1) < 1e-12 ? 1 : 0;
      EXPECT_GE(extreme, 2) << v;
    }
  }
  EXPECT_TRUE(sharp_edges(mesh, box.V, 100 * M_PI / 180).empty());
}

TEST(FeatureCurves, FlagsMarkInteriorEdgesAndRefuseNonEdges) {
  const TriangleArrays grid = grid_rectangle(3, 3, 1, 1);
  const Mesh mesh = mesh_of(grid);
  // The vertical grid line x = 1/3 from the bottom (vertex 1) to the top (vertex 13); 0–1 is a boundary edge.
  const EdgeData<char> flags = feature_edge_flags(mesh, make_feature_curves({{1, 5}, {5, 9}, {9, 13}, {0, 1}}));
  int flagged = 0;
  for (int e = 0; e < mesh.nEdges(); ++e) flagged += flags[e];
  EXPECT_EQ(flagged, 3);
  EXPECT_TRUE(any_feature(flags));
  EXPECT_THROW(feature_edge_flags(mesh, make_feature_curves({{0, 15}})), InputError);
}

TEST(FeatureCurves, SectorsSplitTheFanAtFeatureAndBoundaryEdges) {
  const TriangleArrays grid = grid_rectangle(3, 3, 1, 1);
  const Mesh mesh = mesh_of(grid);
  const EdgeData<char> flags = feature_edge_flags(mesh, make_feature_curves({{1, 5}, {5, 9}, {9, 13}}));
  EXPECT_TRUE(feature_sectors(mesh, flags, Vertex{6}).empty());   // off the feature
  const std::vector<Sector> inner = feature_sectors(mesh, flags, Vertex{5});
  ASSERT_EQ(inner.size(), 2u);   // a straight feature through an interior vertex: two half fans
  EXPECT_EQ(inner[0].corners.size() + inner[1].corners.size(), mesh.outgoingHalfedges(Vertex{5}).size());
  const std::vector<Sector> end = feature_sectors(mesh, flags, Vertex{1});
  ASSERT_EQ(end.size(), 2u);     // a boundary vertex the feature leaves: boundary|feature|boundary
  EXPECT_EQ(end[0].after, 2);    // the fan starts at the boundary edge ahead (1 → 2) ...
  EXPECT_EQ(end[1].after, 5);    // ... and turns counter-clockwise past the feature
  // A feature that ends inside: one sector with the whole fan.
  const EdgeData<char> dart = feature_edge_flags(mesh, make_feature_curves({{1, 5}}));
  ASSERT_EQ(feature_sectors(mesh, dart, Vertex{5}).size(), 1u);
  EXPECT_EQ(feature_sectors(mesh, dart, Vertex{5})[0].corners.size(), mesh.outgoingHalfedges(Vertex{5}).size());
}

TEST(FeatureCurves, RegionsAreTheFacesBetweenFeatures) {
  const TriangleArrays grid = grid_rectangle(3, 3, 1, 1);
  const Mesh mesh = mesh_of(grid);
  const EdgeData<char> flags = feature_edge_flags(mesh, make_feature_curves({{1, 5}, {5, 9}, {9, 13}}));
  const std::vector<int> region = feature_regions(mesh, flags);
  int regions = 0;
  for (int f = 0; f < mesh.nFaces(); ++f) regions = std::max(regions, region[static_cast<std::size_t>(f)] + 1);
  EXPECT_EQ(regions, 2);
  for (int f = 0; f < mesh.nFaces(); ++f) {   // left of x = 1/3 is one region, right the other
    double x = 0;
    for (int k = 0; k < 3; ++k) x += grid.V(mesh.vertex(Face{f}, k).idx, 0) / 3;
    EXPECT_EQ(region[static_cast<std::size_t>(f)], x < 1.0 / 3 ? region[0] : 1 - region[0]);
  }
  const std::vector<int> one = feature_regions(mesh, {});
  for (int r : one) EXPECT_EQ(r, 0);
}

TEST(FeatureCurves, SplitFeatureEdgesBecomeChainsThroughTheirMidpoints) {
  const TriangleArrays grid = grid_rectangle(3, 3, 1, 1);
  const FeatureCurves features = make_feature_curves({{5, 9}});
  // Split the edge 5–9 from a face that holds it and the vertex opposite it.
  const Mesh mesh = mesh_of(grid);
  std::vector<std::pair<int, int>> split;
  for (int f = 0; f < mesh.nFaces(); ++f) {
    int hits = 0, other = -1;
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.vertex(Face{f}, k).idx;
      if (v == 5 || v == 9) ++hits;
      else other = v;
    }
    if (hits == 2 && split.empty()) split.emplace_back(f, other);
  }
  const TriangleArrays refined = split_opposite_edges(grid.V, grid.F, split);
  const Mesh after = mesh_of(refined);
  const FeatureCurves carried = carry_features_through_splits(features, after, refined.V);
  ASSERT_EQ(carried.edges.size(), 2u);
  const int mid = static_cast<int>(grid.V.rows());   // the appended midpoint
  EXPECT_EQ(carried.edges[0], std::make_pair(5, mid));
  EXPECT_EQ(carried.edges[1], std::make_pair(9, mid));
  EXPECT_THROW(carry_features_through_splits(make_feature_curves({{0, 15}}), after, refined.V), std::logic_error);
}

}  // namespace
}  // namespace rq
