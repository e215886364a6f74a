// Feature curves through flatten: every feature curve an axis-aligned iso-line of the seamless map,
// every sector angle a multiple of π/2, on a bent line in a square, a box and a torus loop.
#include <gtest/gtest.h>

#include <cmath>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/pipeline/flatten.h"
#include "test_support.h"

namespace rq {
namespace {

using test::input_of;

/// Largest distance of a feature edge's uv direction from the nearest axis (radians), over the map.
double max_feature_axis_error(const SeamlessMap& map) {
  double worst = 0;
  for (int e = 0; e < map.mesh.nEdges(); ++e) {
    if (!map.feature[e]) continue;
    const Halfedge h = map.mesh.halfedge(Edge{e});
    const Eigen::Vector2d d = map.layout.uv[map.mesh.corner(map.mesh.next(h))] - map.layout.uv[map.mesh.corner(h)];
    const double angle = std::atan2(d.y(), d.x());
    worst = std::max(worst, std::abs(angle - M_PI_2 * std::round(angle / M_PI_2)));
  }
  return worst;
}

/// Largest distance of a sector's uv angle sum from its valence·π/2.
double max_sector_error(const FlattenResult& r) {
  const SeamlessMap& map = *r.map;
  double worst = 0;
  for (const SectorValence& s : r.cones.sectors)
    for (const Sector& sector : feature_sectors(map.mesh, map.feature, Vertex{s.vertex})) {
      if (sector.after != s.after) continue;
      double sum = 0;
      for (const Corner c : sector.corners) {
        const Halfedge h = map.mesh.halfedge(c);
        const Eigen::Vector2d p = map.layout.uv[c], a = map.layout.uv[map.mesh.corner(map.mesh.next(h))],
                              b = map.layout.uv[map.mesh.corner(map.mesh.prev(h))];
        const Eigen::Vector2d x = a - p, y = b - p;
        sum += std::atan2(x.x() * y.y() - x.y() * y.x(), x.dot(y));
      }
      worst = std::max(worst, std::abs(sum - s.valence * M_PI_2));
    }
  return worst;
}

TEST(FlattenFeatures, ABentLineInASquareBecomesAStraightAxisParallelIsoLine) {
  TriangleArrays grid = grid_rectangle(8, 8, 1, 1);
  // The grid line x = 1/2 (i = 4), its inner vertices pushed sideways: a feature that bends.
  std::vector<std::pair<int, int>> line;
  for (int j = 0; j < 8; ++j) line.emplace_back(j * 9 + 4, (j + 1) * 9 + 4);
  for (int j = 1; j < 8; ++j) grid.V(j * 9 + 4, 0) += 0.03 * std::sin(j * 1.3);
  ConeSpec spec;
  spec.features = line;
  FlattenOptions options;
  options.features.mode = FeatureRequest::Mode::None;
  const FlattenResult r = flatten(input_of(grid), spec, options);
  ASSERT_TRUE(r.map.has_value());
  ASSERT_EQ(r.features.edges.size(), 8u);
  EXPECT_LT(max_feature_axis_error(*r.map), 1e-9);
  EXPECT_LT(max_sector_error(r), 1e-9);
  EXPECT_EQ(r.distortion.inverted, 0);
}

TEST(FlattenFeatures, TheBoxFlattensWithItsCornersAsCones) {
  const TriangleArrays box = cube_surface(4, false);
  ConeSpec spec;
  spec.corners = ConeSpec::Corners::None;
  FlattenOptions options;
  options.features.mode = FeatureRequest::Mode::Angle;   // 35°, with a prescribed spec too
  const FlattenResult r = flatten(input_of(box), spec, options);
  ASSERT_TRUE(r.map.has_value());
  EXPECT_EQ(r.features.edges.size(), 48u);
  EXPECT_EQ(r.cones.cones.size(), 8u);
  EXPECT_LT(max_feature_axis_error(*r.map), 1e-9);
  EXPECT_LT(max_sector_error(r), 1e-9);
}

TEST(FlattenFeatures, ListedFeaturesMustBeEdgesAndDetectionCanBeOff) {
  const TriangleArrays grid = grid_rectangle(4, 4, 1, 1);
  ConeSpec spec;
  spec.features = {{0, 24}};
  EXPECT_THROW(flatten(input_of(grid), spec), InputError);
  const TriangleArrays box = cube_surface(3, false);
  FlattenOptions off;
  off.features.mode = FeatureRequest::Mode::None;
  ConeSpec none;
  none.corners = ConeSpec::Corners::None;
  EXPECT_THROW(flatten(input_of(box), none, off), InputError);   // no cones and no feature corners: Gauss–Bonnet
  off.features.mode = FeatureRequest::Mode::Angle;
  off.features.angle_degrees = 200;
  EXPECT_THROW(flatten(input_of(box), none, off), InputError);
}

}  // namespace
}  // namespace rq
