// Adaptive Ricci flow: every shared mesh with spread cones reaches its targets.
#include "ricciquad/conformal/adaptive_ricci_flow.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "ricciquad/conformal/degenerate_triangles.h"
#include "ricciquad/core/error.h"
#include "ricciquad/io/read_mesh.h"
#include "ricciquad/mesh/intrinsic_geometry.h"
#include "ricciquad/mesh/topology.h"
#include "ricciquad/mesh/validate.h"
#include "test_support.h"

namespace rq {
namespace {

/// `count` interior vertices spread by farthest-point sampling (Euclidean).
std::vector<int> spread_interior_vertices(const Mesh& m, const Eigen::MatrixXd& V, int count) {
  std::vector<int> picked;
  Eigen::VectorXd distance = Eigen::VectorXd::Constant(V.rows(), std::numeric_limits<double>::infinity());
  auto exclude_boundary = [&] {
    for (int v = 0; v < m.nVertices(); ++v)
      if (m.isBoundary(Vertex{v})) distance[v] = -1;
  };
  exclude_boundary();
  Eigen::Index next;
  distance.maxCoeff(&next);
  for (int k = 0; k < count; ++k) {
    picked.push_back(static_cast<int>(next));
    distance = distance.cwiseMin((V.rowwise() - V.row(next)).rowwise().norm());
    exclude_boundary();
    distance.maxCoeff(&next);
  }
  return picked;
}

/// |4χ| spread interior cones of valence 3 (χ > 0) or 5 (χ < 0), straight boundary: Gauss–Bonnet.
std::vector<std::pair<int, double>> spread_cones(const Mesh& m, const Eigen::MatrixXd& V) {
  const int euler = topology(m, V).euler;
  std::vector<std::pair<int, double>> cones;
  for (int v : spread_interior_vertices(m, V, std::abs(4 * euler)))
    cones.push_back({v, (euler > 0 ? 3 : 5) * M_PI / 2});
  return cones;
}

/// Max |angle sum − target| of `result`: the cones, 2π elsewhere inside, π on the boundary.
double worst_angle_error(const AdaptiveConeMetric& result, const std::vector<std::pair<int, double>>& cones) {
  const Mesh m(static_cast<int>(result.mesh.V.rows()), result.mesh.F);
  VertexData<double> targets(static_cast<std::size_t>(m.nVertices()));
  for (int v = 0; v < m.nVertices(); ++v) targets[v] = m.isBoundary(Vertex{v}) ? M_PI : 2 * M_PI;
  for (const auto& [v, angle] : cones) targets[v] = angle;
  const VertexData<double> sums = angle_sums(m, corner_angles(m, result.metric.lengths));
  double worst = 0;
  for (int v = 0; v < m.nVertices(); ++v) worst = std::max(worst, std::abs(sums[v] - targets[v]));
  return worst;
}

// Property test over every shared mesh that validates (closed, disks, several boundary loops).
TEST(AdaptiveRicciFlow, EverySharedMeshReachesItsTargets) {
  int tested = 0;
  for (const std::string& name : test::shared_mesh_names()) {
    ValidatedMesh mesh;
    try {
      mesh = require_valid(read_mesh(test::shared_mesh(name)));
    } catch (const InputError&) {
      continue;   // the robustness meshes (non-manifold, polygonal) are io/validate's business
    }
    const Mesh input(static_cast<int>(mesh.V.rows()), mesh.F);
    SCOPED_TRACE(name);
    ++tested;
    const std::vector<std::pair<int, double>> cones = spread_cones(input, mesh.V);
    const AdaptiveConeMetric result = adaptive_ricci_flow(mesh.V, mesh.F, cones);
    EXPECT_EQ(result.mesh.V.topRows(mesh.V.rows()), mesh.V);   // input vertices keep their indices
    EXPECT_LE(worst_angle_error(result, cones), 1e-9);
    EXPECT_LT(result.metric.iterations, 30);
    EXPECT_LE(result.refinement_rounds, 3);
  }
  EXPECT_GE(tested, 12);
}

TEST(AdaptiveRicciFlow, NoRefinementWhenTheMetricIsFine) {
  const TriangleArrays g = torus(20, 10, 2.0, 0.7);
  const AdaptiveConeMetric result = adaptive_ricci_flow(g.V, g.F, {});
  EXPECT_EQ(result.refinement_rounds, 0);
  EXPECT_EQ(result.mesh.V, g.V);
  EXPECT_EQ(result.mesh.F, g.F);
  EXPECT_LE(worst_angle_error(result, {}), 1e-10);
}

// The paper's "eight" experiment: one cone of valence 12 (6π, curvature −4π = 2πχ) at a vertex of
// degree 6 is unreachable on the input triangulation and reached with intrinsic Delaunay flips.
TEST(AdaptiveRicciFlow, ValenceTwelveConeOnTheEight) {
  const ValidatedMesh mesh = require_valid(read_mesh(test::shared_mesh("eight.off")));
  const Mesh input(static_cast<int>(mesh.V.rows()), mesh.F);
  const int cone = 200;
  ASSERT_EQ(input.degree(Vertex{cone}), 6);
  VertexData<double> targets(static_cast<std::size_t>(input.nVertices()), 2 * M_PI);
  targets[cone] = 6 * M_PI;
  EXPECT_THROW(ricci_flow(input, edge_lengths(input, mesh.V), targets), NumericalError);

  const AdaptiveConeMetric result = adaptive_ricci_flow(mesh.V, mesh.F, {{cone, 6 * M_PI}});
  EXPECT_LE(worst_angle_error(result, {{cone, 6 * M_PI}}), 1e-9);
  EXPECT_EQ(result.refinement_rounds, 0);
  EXPECT_EQ(result.mesh.V, mesh.V);
  EXPECT_GT(result.flips.flips.size(), 0u);
  EXPECT_EQ(result.metric.flips, static_cast<int>(result.flips.flips.size()));
  EXPECT_TRUE(is_simplicial(Mesh(static_cast<int>(result.mesh.V.rows()), result.mesh.F)));
  EXPECT_LT(result.metric.iterations, 30);
}

// Bunny with 8 spread cones degenerates triangles on its own triangulation; the flips reach the
// targets on the input's vertices alone.
TEST(AdaptiveRicciFlow, FlipsInsteadOfRefinementOnTheBunny) {
  const ValidatedMesh mesh = require_valid(read_mesh(test::shared_mesh("bunny.off")));
  const Mesh input(static_cast<int>(mesh.V.rows()), mesh.F);
  const std::vector<std::pair<int, double>> cones = spread_cones(input, mesh.V);
  VertexData<double> targets(static_cast<std::size_t>(input.nVertices()), 2 * M_PI);
  for (const auto& [v, angle] : cones) targets[v] = angle;
  RicciFlowOptions unchecked;
  unchecked.check_degenerate = false;
  const ConeMetric fixed = ricci_flow(input, edge_lengths(input, mesh.V), targets, unchecked);
  EXPECT_FALSE(flattened_corners(input, corner_angles(input, fixed.lengths)).empty());

  const AdaptiveConeMetric result = adaptive_ricci_flow(mesh.V, mesh.F, cones, {}, 0);
  EXPECT_EQ(result.refinement_rounds, 0);
  EXPECT_EQ(result.mesh.V, mesh.V);
  EXPECT_GT(result.metric.flips, 0);
  EXPECT_LE(worst_angle_error(result, cones), 1e-9);
}

}  // namespace
}  // namespace rq
