// Feature-aligned quads: with automatic cones, every sharp edge of a mechanical part lies on the
// quad edges of a valid quad mesh (docs/design.md §2a, §8).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "ricciquad/mesh/feature_edges.h"
#include "ricciquad/metrics/point_triangle_distance.h"
#include "ricciquad/pipeline/load_input.h"
#include "ricciquad/pipeline/quad.h"
#include "test_support.h"

namespace rq {
namespace {

/// Distance from p to the segment a–b.
double segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (closest_point_on_segment(p, a, b) - p).norm();
}

/// Whether point p lies on one of the feature edges of the result (to round-off of the diagonal).
bool on_feature(const QuadResult& r, const Eigen::Vector3d& p, double tolerance) {
  for (const auto& [a, b] : r.flat.features.edges)
    if (segment_distance(p, r.flat.V.row(a), r.flat.V.row(b)) <= tolerance) return true;
  return false;
}

/// Checks that every feature edge is covered by a chain of quad edges: a quad edge whose two ends
/// lie on feature curves, running along the feature edge (|cos| > 0.9), with the edge's midpoint
/// within the chord's sagitta (≤ half the chord: quad edges are straight chords of a curved crease).
/// Returns the number of feature edges without such a quad edge.
int uncovered_feature_edges(const QuadResult& r) {
  const double tolerance = 1e-9 * (r.flat.V.colwise().maxCoeff() - r.flat.V.colwise().minCoeff()).norm();
  std::vector<char> on(static_cast<std::size_t>(r.quads.V.rows()), 0);
  for (Eigen::Index v = 0; v < r.quads.V.rows(); ++v) on[static_cast<std::size_t>(v)] = on_feature(r, r.quads.V.row(v), tolerance);
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> chords;
  for (Eigen::Index q = 0; q < r.quads.Q.rows(); ++q)
    for (int k = 0; k < 4; ++k) {
      const int x = r.quads.Q(q, k), y = r.quads.Q(q, (k + 1) % 4);
      if (on[static_cast<std::size_t>(x)] && on[static_cast<std::size_t>(y)]) chords.emplace_back(r.quads.V.row(x), r.quads.V.row(y));
    }
  int uncovered = 0;
  for (const auto& [a, b] : r.flat.features.edges) {
    const Eigen::Vector3d pa = r.flat.V.row(a), pb = r.flat.V.row(b), mid = 0.5 * (pa + pb);
    bool covered = false;
    for (const auto& [x, y] : chords)
      covered = covered || (segment_distance(mid, x, y) <= 0.5 * (y - x).norm() &&
                            std::abs((y - x).normalized().dot((pb - pa).normalized())) > 0.9);
    uncovered += !covered;
  }
  return uncovered;
}

class FeatureQuads : public testing::TestWithParam<const char*> {};

TEST_P(FeatureQuads, EverySharpEdgeLiesOnQuadEdgesOfAValidMesh) {
  const LoadedInput input = load_input(test::shared_mesh(GetParam()));
  QuadOptions options;
  options.faces = 3000;
  options.flatten.features.mode = FeatureRequest::Mode::Angle;   // 35°
  const QuadResult r = quad_pipeline(input, cone_spec_for(input, ""), options);   // automatic cones
  ASSERT_FALSE(r.flat.features.empty()) << GetParam();
  EXPECT_EQ(r.quality.inverted, 0);
  EXPECT_TRUE(r.topology.conforming);
  EXPECT_EQ(r.topology.euler, r.flat.input.euler);
  // Every sharp edge of the input is a feature (none of these parts has short isolated creases).
  const Mesh mesh(static_cast<int>(input.V.rows()), input.F);
  EXPECT_EQ(sharp_edges(mesh, input.V, 35 * M_PI / 180).edges.size(), r.flat.features.edges.size()) << GetParam();
  EXPECT_EQ(uncovered_feature_edges(r), 0) << GetParam();
}

TEST(FeatureQuads, EveryCurveBetweenTwoCadSurfacesLiesOnQuadEdges) {
  const LoadedInput input = load_input(test::example("bracket.step"));   // 20+ faces, holes, fillets
  QuadOptions options;
  options.faces = 4000;
  const QuadResult r = quad_pipeline(input, cone_spec_for(input, ""), options);   // CAD curves are features always
  ASSERT_FALSE(r.flat.features.empty());
  EXPECT_EQ(r.quality.inverted, 0);
  EXPECT_TRUE(r.topology.conforming);
  EXPECT_EQ(r.topology.euler, r.flat.input.euler);
  EXPECT_GT(r.flat.seamless_metric.dependent_loops, 0);   // the holes' rims fix their handles' rotations
  EXPECT_EQ(uncovered_feature_edges(r), 0);
}

INSTANTIATE_TEST_SUITE_P(MechanicalParts, FeatureQuads, testing::Values("fandisk.off", "joint_rem_p.obj"));

}  // namespace
}  // namespace rq
