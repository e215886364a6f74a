// Ricci flow: analytic cases (flat grids, flat cube, flat torus) and its failures.
#include "ricciquad/conformal/ricci_flow.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ricciquad/conformal/cone_refinement.h"
#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {
namespace {

/// The regular target of every vertex: 2π inside, π on the boundary.
VertexData<double> regular_targets(const Mesh& m) {
  VertexData<double> t(static_cast<std::size_t>(m.nVertices()));
  for (int v = 0; v < m.nVertices(); ++v) t[v] = m.isBoundary(Vertex{v}) ? M_PI : 2 * M_PI;
  return t;
}

/// Angle sums of the metric `lengths`.
VertexData<double> sums_of(const Mesh& m, const EdgeData<double>& lengths) {
  return angle_sums(m, corner_angles(m, lengths));
}

/// Indices of the vertices of V nearest to each of the 8 cube corners (±1,±1,±1)/√3.
std::vector<int> cube_corners(const Eigen::MatrixXd& V) {
  std::vector<int> out;
  for (int s = 0; s < 8; ++s) {
    const Eigen::RowVector3d c((s & 1) ? 1 : -1, (s & 2) ? 1 : -1, (s & 4) ? 1 : -1);
    Eigen::Index best;
    (V.rowwise() - c.normalized()).rowwise().squaredNorm().minCoeff(&best);
    out.push_back(static_cast<int>(best));
  }
  return out;
}

void expect_decreasing(const std::vector<double>& history) {
  ASSERT_FALSE(history.empty());
  for (std::size_t i = 1; i < history.size(); ++i) EXPECT_LT(history[i], history[i - 1]) << "iteration " << i;
}

TEST(RicciFlow, PlanarGridWithItsOwnAnglesStaysAtZero) {
  const TriangleArrays g = grid_rectangle(6, 4, 3.0, 2.0);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  const EdgeData<double> l0 = edge_lengths(m, g.V);
  const ConeMetric metric = ricci_flow(m, l0, sums_of(m, l0));
  EXPECT_LE(metric.iterations, 1);
  for (int v = 0; v < m.nVertices(); ++v) EXPECT_NEAR(metric.u[v], 0.0, 1e-12);
  EXPECT_LE(metric.max_angle_error, 1e-10);
  EXPECT_EQ(metric.residual_history.size(), static_cast<std::size_t>(metric.iterations) + 1);
}

TEST(RicciFlow, FlatSquareWithFourCornersKeepsItsMetric) {
  const TriangleArrays g = grid_rectangle(5, 5, 1.0, 1.0);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  VertexData<double> targets = regular_targets(m);
  for (int corner : {0, 5, 30, 35}) targets[corner] = M_PI / 2;
  const ConeMetric metric = ricci_flow(m, edge_lengths(m, g.V), targets);
  EXPECT_LE(metric.iterations, 1);
  for (int v = 0; v < m.nVertices(); ++v) EXPECT_NEAR(metric.u[v], metric.u[0], 1e-12);
}

TEST(RicciFlow, BumpedSquareWithFourCornersBecomesFlat) {
  TriangleArrays g = grid_rectangle(12, 12, 1.0, 1.0);
  for (int v = 0; v < g.V.rows(); ++v) g.V(v, 2) = 0.4 * std::sin(M_PI * g.V(v, 0)) * std::sin(M_PI * g.V(v, 1));
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  VertexData<double> targets = regular_targets(m);
  for (int corner : {0, 12, 156, 168}) targets[corner] = M_PI / 2;
  const ConeMetric metric = ricci_flow(m, edge_lengths(m, g.V), targets);
  const VertexData<double> sums = sums_of(m, metric.lengths);
  for (int v = 0; v < m.nVertices(); ++v) EXPECT_NEAR(sums[v], targets[v], 1e-10) << "vertex " << v;
  EXPECT_GT(metric.iterations, 1);
  EXPECT_LT(metric.iterations, 30);
  expect_decreasing(metric.residual_history);
}

TEST(RicciFlow, SphericalCubeWithEightConesBecomesFlatCube) {
  const TriangleArrays g = cube_surface(10, true);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  VertexData<double> targets = regular_targets(m);
  const std::vector<int> corners = cube_corners(g.V);
  for (int c : corners) targets[c] = 3 * M_PI / 2;
  std::vector<std::string> progress;
  RicciFlowOptions options;
  options.progress = [&](const std::string& line) { progress.push_back(line); };
  const ConeMetric metric = ricci_flow(m, edge_lengths(m, g.V), targets, options);
  const VertexData<double> sums = sums_of(m, metric.lengths);
  for (int v = 0; v < m.nVertices(); ++v) EXPECT_NEAR(sums[v], targets[v], 1e-9) << "vertex " << v;
  for (int c : corners) EXPECT_NEAR(sums[c], 3 * M_PI / 2, 1e-9);
  EXPECT_LT(metric.iterations, 30);
  EXPECT_EQ(progress.size(), static_cast<std::size_t>(metric.iterations));
  EXPECT_LE(metric.max_angle_error, 1e-10);
  expect_decreasing(metric.residual_history);
}

TEST(RicciFlow, TorusWithoutConesBecomesFlat) {
  const TriangleArrays g = torus(30, 12, 2.0, 0.7);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  for (LinearSolver solver : {LinearSolver::Cholmod, LinearSolver::SimplicialLDLT}) {
    RicciFlowOptions options;
    options.solver = solver;
    const ConeMetric metric = ricci_flow(m, edge_lengths(m, g.V), regular_targets(m), options);
    const VertexData<double> sums = sums_of(m, metric.lengths);
    for (int v = 0; v < m.nVertices(); ++v) EXPECT_NEAR(sums[v], 2 * M_PI, 1e-10) << "vertex " << v;
    EXPECT_GT(metric.iterations, 1);
    EXPECT_LT(metric.iterations, 30);
    expect_decreasing(metric.residual_history);
  }
}

TEST(RicciFlow, GaugeVertexKeepsScaleZero) {
  const TriangleArrays g = torus(16, 8, 2.0, 0.7);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  const ConeMetric metric = ricci_flow(m, edge_lengths(m, g.V), regular_targets(m));
  EXPECT_EQ(metric.u[0], 0.0);
}

TEST(RicciFlow, GaugeVertexCarriesTheTargetsGaussBonnetDefect) {
  const TriangleArrays g = cube_surface(8, true);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  VertexData<double> targets = regular_targets(m);
  for (int c : cube_corners(g.V)) targets[c] = 3 * M_PI / 2;
  targets[5] += 5e-10;   // within the Gauss–Bonnet tolerance, far above the flow's
  const ConeMetric metric = ricci_flow(m, edge_lengths(m, g.V), targets);
  const VertexData<double> sums = sums_of(m, metric.lengths);
  long double defect = 0;   // Σ Θ̂ − Σ Θ: independent of the metric
  for (int v = 0; v < m.nVertices(); ++v) defect += static_cast<long double>(targets[v]) - sums[v];
  EXPECT_NEAR(metric.gauss_bonnet_defect, static_cast<double>(std::abs(defect)), 1e-11);
  EXPECT_NEAR(metric.gauss_bonnet_defect, 5e-10, 1e-11);
  EXPECT_LE(metric.max_angle_error, 1e-10);
  for (int v = 1; v < m.nVertices(); ++v) EXPECT_NEAR(sums[v], targets[v], 1e-10) << "vertex " << v;
}

TEST(RicciFlow, GaussBonnetViolationIsInputError) {
  const TriangleArrays g = cube_surface(4, true);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  VertexData<double> targets = regular_targets(m);   // Σ curvature 0, but χ = 2 needs 4π
  EXPECT_THROW(ricci_flow(m, edge_lengths(m, g.V), targets), InputError);
  const std::vector<int> corners = cube_corners(g.V);
  for (int c : corners) targets[c] = 3 * M_PI / 2;
  EXPECT_NO_THROW(ricci_flow(m, edge_lengths(m, g.V), targets));
  targets[corners[0]] += 1e-8;   // off by 10× the tolerance
  EXPECT_THROW(ricci_flow(m, edge_lengths(m, g.V), targets), InputError);
}

TEST(RicciFlow, MismatchedSizesAndBadLengthsAreInputErrors) {
  const TriangleArrays g = torus(8, 6, 2.0, 0.7);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  EdgeData<double> l0 = edge_lengths(m, g.V);
  EXPECT_THROW(ricci_flow(m, l0, VertexData<double>(3, 2 * M_PI)), InputError);
  EXPECT_THROW(ricci_flow(m, EdgeData<double>(5, 1.0), regular_targets(m)), InputError);
  l0[7] = -1;
  EXPECT_THROW(ricci_flow(m, l0, regular_targets(m)), InputError);
}

// The energy is convex with one minimiser in the gauge (design §5): from the metric of nearby
// cones (an editor's previous edit) Newton reaches the same u as from 0, in fewer iterations.
TEST(RicciFlow, WarmStartFromNearbyConesGivesTheSameMetric) {
  const TriangleArrays g = cube_surface(10, true);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  const EdgeData<double> l0 = edge_lengths(m, g.V);
  VertexData<double> before = regular_targets(m), after = regular_targets(m);
  const std::vector<int> corners = cube_corners(g.V);
  for (int c : corners) before[c] = after[c] = 3 * M_PI / 2;
  const int moved = m.head(m.halfedge(Vertex{corners[0]})).idx;   // the first cone moved to a neighbour
  std::swap(after[corners[0]], after[moved]);
  RicciFlowOptions warm;
  warm.initial_u = ricci_flow(m, l0, before).u;
  warm.initial_u[0] += 0.3;   // the gauge vertex's start is ignored (it stays at 0)
  const ConeMetric cold = ricci_flow(m, l0, after), hot = ricci_flow(m, l0, after, warm);
  EXPECT_LT(hot.iterations, cold.iterations);
  EXPECT_LE(hot.max_angle_error, 1e-10);
  for (int v = 0; v < m.nVertices(); ++v) EXPECT_NEAR(hot.u[v], cold.u[v], 1e-8) << "vertex " << v;
  warm.initial_u = VertexData<double>(3, 0.0);
  EXPECT_THROW(ricci_flow(m, l0, after, warm), InputError);
}

TEST(RicciFlow, TooFewIterationsIsNumericalError) {
  const TriangleArrays g = cube_surface(6, true);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  VertexData<double> targets = regular_targets(m);
  for (int c : cube_corners(g.V)) targets[c] = 3 * M_PI / 2;
  RicciFlowOptions options;
  options.max_iterations = 1;
  EXPECT_THROW(ricci_flow(m, edge_lengths(m, g.V), targets, options), NumericalError);
}

/// cube_surface(12, true) with a cone of valence 8 (4π) at the degree-6 vertex on top, the cube
/// corners with valence 2 (x > 0) or 3 (x < 0): curvatures −2π + 4π + 2π = 4π = 2πχ.
struct LargeConeOnSphere {
  TriangleArrays g = cube_surface(12, true);
  std::vector<std::pair<int, double>> cones;
  LargeConeOnSphere() {
    Eigen::Index top;
    (g.V.rowwise() - Eigen::RowVector3d(0, 0, 1)).rowwise().squaredNorm().minCoeff(&top);
    cones.push_back({static_cast<int>(top), 4 * M_PI});
    for (int c : cube_corners(g.V)) cones.push_back({c, g.V(c, 0) > 0 ? M_PI : 3 * M_PI / 2});
  }
  VertexData<double> targets(const Mesh& m) const {
    VertexData<double> t = regular_targets(m);
    for (const auto& [v, angle] : cones) t[v] = angle;
    return t;
  }
};

TEST(RicciFlow, LargeConeNeedsRefinement) {
  const LargeConeOnSphere c;
  const Mesh m(static_cast<int>(c.g.V.rows()), c.g.F);
  ASSERT_EQ(m.degree(Vertex{c.cones[0].first}), 6);
  EXPECT_THROW(ricci_flow(m, edge_lengths(m, c.g.V), c.targets(m)), NumericalError);

  const TriangleArrays r = refine_around_cones(c.g.V, c.g.F, c.cones);
  const Mesh refined(static_cast<int>(r.V.rows()), r.F);
  const VertexData<double> targets = c.targets(refined);
  const ConeMetric metric = ricci_flow(refined, edge_lengths(refined, r.V), targets);
  const VertexData<double> sums = sums_of(refined, metric.lengths);
  for (int v = 0; v < refined.nVertices(); ++v) EXPECT_NEAR(sums[v], targets[v], 1e-10) << "vertex " << v;
  EXPECT_LT(metric.iterations, 30);
}

}  // namespace
}  // namespace rq
