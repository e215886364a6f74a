// Seamless metric: twisted annulus gets aligned, flat inputs take 0 steps, bad inputs are refused.
#include "ricciquad/seamless/seamless.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/conformal/ricci_flow.h"
#include "ricciquad/cut/cut_graph.h"
#include "ricciquad/domain/domain.h"
#include "ricciquad/layout/layout.h"
#include "ricciquad/mesh/topology.h"
#include "ricciquad/mesh/validate.h"
#include "ricciquad/seamless/distortion.h"
#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"
#include "ricciquad/seamless/holonomy_loops.h"
#include "seamless_fixtures.h"
#include "test_support.h"

namespace rq {
namespace {

Mesh mesh_of(const TriangleArrays& a) { return Mesh(static_cast<int>(a.V.rows()), a.F); }

/// The angle sums of a flat planar mesh, each rounded to k·π/2 (they are exact already).
VertexData<double> rounded_angle_sums(const Mesh& mesh, const EdgeData<double>& lengths) {
  VertexData<double> sums = angle_sums(mesh, corner_angles(mesh, lengths));
  for (double& s : sums.raw()) s = nearest_quarter_turn(s);
  return sums;
}

/// Every vertex angle sum at its target and every loop rotation a multiple of π/2, recomputed.
void expect_seamless(const Mesh& mesh, const EdgeData<double>& lengths, const VertexData<double>& targets) {
  const CornerData<double> angles = corner_angles(mesh, lengths);
  const VertexData<double> sums = angle_sums(mesh, angles);
  for (int v = 0; v < mesh.nVertices(); ++v) ASSERT_NEAR(sums[v], targets[v], 1e-9) << "vertex " << v;
  for (const HolonomyLoop& loop : holonomy_loops(mesh)) {
    const double r = loop_rotation(loop, angles);
    EXPECT_NEAR(r, nearest_quarter_turn(r), 1e-9);
  }
}

/// What the written seamless uv shows: holonomy errors, angle sums recomputed from uv, distortion.
struct UvCheck {
  double rotation_error = 0, alignment_error = 0, angle_error = 0;
  Distortion distortion;
};

/// Cuts and lays out `lengths` (the flatten pipeline's layout stage) and measures the result.
UvCheck check_uv(const Mesh& mesh, const Eigen::MatrixXd& V, const EdgeData<double>& lengths,
                 const VertexData<double>& targets) {
  const VertexData<char> singular = singular_vertices(mesh, lengths);
  std::vector<int> cones;
  for (int v = 0; v < mesh.nVertices(); ++v)
    if (singular[v]) cones.push_back(v);
  const CutGraph cut = cut_graph(mesh, lengths, cones);
  const Layout uv = layout(mesh, lengths, cut, singular);
  const Holonomy h = holonomy(mesh, cut, uv, singular);
  UvCheck out;
  out.rotation_error = h.max_rotation_error;
  out.alignment_error = h.max_alignment_error;
  VertexData<double> sums(static_cast<std::size_t>(mesh.nVertices()), 0.0);
  for (int c = 0; c < mesh.nCorners(); ++c) {
    const int f = c / 3, k = c % 3;
    const Eigen::Vector2d p = uv.uv[c], a = uv.uv[mesh.corner(Face{f}, (k + 1) % 3)] - p,
                          b = uv.uv[mesh.corner(Face{f}, (k + 2) % 3)] - p;
    sums[mesh.vertex(Corner{c})] += std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
  }
  for (int v = 0; v < mesh.nVertices(); ++v) out.angle_error = std::max(out.angle_error, std::abs(sums[v] - targets[v]));
  out.distortion = conformal_distortion(mesh, V, uv);
  return out;
}

void expect_seamless_uv(const UvCheck& c) {
  EXPECT_LE(c.rotation_error, 1e-9);
  EXPECT_LE(c.alignment_error, 1e-9);
  EXPECT_LE(c.angle_error, 1e-9);
  EXPECT_EQ(c.distortion.inverted, 0);
  EXPECT_GE(c.distortion.mean, 1.0);
  EXPECT_LE(c.distortion.mean, c.distortion.max);
}

TEST(SeamlessMetric, NearestQuarterTurn) {
  EXPECT_DOUBLE_EQ(nearest_quarter_turn(0.1), 0.0);
  EXPECT_DOUBLE_EQ(nearest_quarter_turn(1.5), M_PI_2);
  EXPECT_DOUBLE_EQ(nearest_quarter_turn(-2.5), -M_PI);
}

TEST(SeamlessMetric, AlignedAnnulusNeedsNoIteration) {
  const TriangleArrays a = test::square_annulus(20, 0.0);
  const Mesh mesh = mesh_of(a);
  const EdgeData<double> l = edge_lengths(mesh, a.V);
  const SeamlessMetric s = seamless_metric(mesh, l, rounded_angle_sums(mesh, l));
  EXPECT_EQ(s.iterations, 0);
  EXPECT_EQ(s.boundary_paths, 1);
  EXPECT_EQ(s.handle_loops, 0);
  EXPECT_LE(s.max_constraint_error, 1e-12);
  for (int e = 0; e < mesh.nEdges(); ++e) EXPECT_EQ(s.lengths[e], l[e]);
}

TEST(SeamlessMetric, TwistedAnnulusBecomesAligned) {
  const double twist = 0.3;
  const TriangleArrays a = test::square_annulus(20, twist);
  const Mesh mesh = mesh_of(a);
  const EdgeData<double> l = edge_lengths(mesh, a.V);
  const VertexData<double> targets = rounded_angle_sums(mesh, l);
  const SeamlessMetric s = seamless_metric(mesh, l, targets);
  EXPECT_NEAR(s.initial_alignment_error, twist, 1e-12);
  EXPECT_LE(s.initial_angle_error, 1e-12);
  EXPECT_GT(s.iterations, 0);
  EXPECT_LE(s.iterations, 20);
  EXPECT_LE(s.max_constraint_error, 1e-12);
  ASSERT_EQ(s.residual_history.size(), static_cast<std::size_t>(s.iterations + 1));
  expect_seamless(mesh, s.lengths, targets);
  const UvCheck before = check_uv(mesh, a.V, l, targets), after = check_uv(mesh, a.V, s.lengths, targets);
  EXPECT_NEAR(before.alignment_error, twist, 1e-9);
  expect_seamless_uv(after);
}

TEST(SeamlessMetric, EuclideanTorusBecomesFlatWithTrivialHolonomy) {
  const TriangleArrays t = torus(24, 12, 2.0, 0.8);
  const Mesh mesh = mesh_of(t);
  const VertexData<double> targets(static_cast<std::size_t>(mesh.nVertices()), 2 * M_PI);
  const SeamlessMetric s = seamless_metric(mesh, edge_lengths(mesh, t.V), targets);
  EXPECT_EQ(s.handle_loops, 2);
  EXPECT_GT(s.initial_angle_error, 0.1);
  EXPECT_LE(s.max_constraint_error, 1e-12);
  expect_seamless(mesh, s.lengths, targets);
}

TEST(SeamlessMetric, UnreachableAnglesAreRefusedNotReturned) {
  // A right angle at every corner of a triangle fan around one vertex with target 0: Gauss–Bonnet
  // holds, but the only way there degenerates the triangles.
  const TriangleArrays g = grid_rectangle(2, 2, 1.0, 1.0);
  const Mesh mesh = mesh_of(g);
  const EdgeData<double> l = edge_lengths(mesh, g.V);
  VertexData<double> targets = rounded_angle_sums(mesh, l);
  const int centre = 4;   // (0.5, 0.5)
  targets[centre] -= 2 * M_PI;
  for (int v : {1, 3, 5, 7}) targets[v] += M_PI_2;
  EXPECT_THROW(seamless_metric(mesh, l, targets), NumericalError);
}

TEST(SeamlessMetric, BadInputsNameTheProblem) {
  const TriangleArrays g = grid_rectangle(3, 3, 1.0, 1.0);
  const Mesh mesh = mesh_of(g);
  const EdgeData<double> l = edge_lengths(mesh, g.V);
  VertexData<double> targets = rounded_angle_sums(mesh, l);
  EXPECT_THROW(seamless_metric(mesh, EdgeData<double>(3, 1.0), targets), InputError);
  EXPECT_THROW(seamless_metric(mesh, l, VertexData<double>(2, 1.0)), InputError);
  EdgeData<double> bad = l;
  bad[5] = -1;
  EXPECT_THROW(seamless_metric(mesh, bad, targets), InputError);
  targets[0] += M_PI_2;   // breaks Gauss–Bonnet
  try {
    seamless_metric(mesh, l, targets);
    FAIL() << "Gauss–Bonnet violation accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Gauss"), std::string::npos);
  }
}

/// Targets 2π everywhere except valence·π/2 at `cones`.
VertexData<double> cone_targets(const Mesh& mesh, const std::vector<int>& cones, int valence) {
  VertexData<double> t(static_cast<std::size_t>(mesh.nVertices()), 2 * M_PI);
  for (const int c : cones) t[c] = valence * M_PI_2;
  return t;
}

TEST(SeamlessMetric, FlatTorusFromRicciFlowNeedsNoIteration) {
  const TriangleArrays t = torus(30, 14, 2.0, 0.8);
  const Mesh mesh = mesh_of(t);
  const VertexData<double> targets = cone_targets(mesh, {}, 4);
  RicciFlowOptions flow;
  flow.tolerance = 1e-13;
  const ConeMetric metric = ricci_flow(mesh, edge_lengths(mesh, t.V), targets, flow);
  const SeamlessMetric s = seamless_metric(mesh, metric.lengths, targets);
  EXPECT_EQ(s.iterations, 0);
  EXPECT_LE(s.initial_rotation_error, 1e-12);
}

/// Rectangle [0,4]×[0,2] with two round holes (the paper's domain) and two valence-6 cones placed
/// off its symmetry axes, so the holes' alignment fails before the deformation (cf. the paper's
/// "2saddle_twisted").
TEST(SeamlessMetric, AsymmetricConesOnTheRectangleWithTwoHolesGetAligned) {
  const DomainSpec spec = parse_domain_spec(R"({
    "outer": {"polygon": [[0, 0], [4, 0], [4, 2], [0, 2]]},
    "holes": [{"circle": {"center": [1, 1], "radius": 0.4}}, {"circle": {"center": [3, 1], "radius": 0.4}}],
    "target_vertices": 2000,
    "cones": [{"position": [1.7, 0.45], "valence": 6}, {"position": [2.6, 1.6], "valence": 6}],
    "corners": "none"})", "test domain");
  const DomainMesh d = triangulate_domain(spec);
  const Mesh mesh(static_cast<int>(d.V.rows()), d.F);
  const ConeSet cones = resolve_cones(d.cones, mesh, d.V);
  const ConeMetric metric = ricci_flow(mesh, edge_lengths(mesh, d.V), cones.target_angle);
  const SeamlessMetric s = seamless_metric(mesh, metric.lengths, cones.target_angle);
  EXPECT_EQ(s.boundary_paths, 2);
  EXPECT_GT(s.initial_alignment_error, 1e-3);
  EXPECT_GT(check_uv(mesh, d.V, metric.lengths, cones.target_angle).alignment_error, 1e-3);
  expect_seamless(mesh, s.lengths, cones.target_angle);
  const UvCheck uv = check_uv(mesh, d.V, s.lengths, cones.target_angle);
  expect_seamless_uv(uv);
  std::printf("rectangle with two holes, asymmetric cones: %d iterations, %.3f s, distortion mean %.4f max %.3f\n",
              s.iterations, s.seconds, uv.distortion.mean, uv.distortion.max);
}

/// Every closed shared mesh that needs no cone (χ = 0: the tori) gets a seamless uv from the
/// Ricci metric; the others need a cone spec (the eight's are tested below; an annulus such as
/// mouth.obj needs its boundary corners, which is the cone stage's business).
TEST(SeamlessMetric, SharedToriBecomeSeamless) {
  int tested = 0;
  for (const std::string& name : test::shared_mesh_names()) {
    ValidatedMesh m;
    try {
      m = require_valid(read_mesh(test::shared_mesh(name)));
    } catch (const InputError&) {
      continue;   // the deliberately broken inputs
    }
    const Mesh mesh(static_cast<int>(m.V.rows()), m.F);
    const Topology t = topology(mesh, m.V);
    if (t.euler != 0 || !t.boundary_loop_sizes.empty()) continue;
    const VertexData<double> targets = cone_targets(mesh, {}, 4);
    const ConeMetric metric = ricci_flow(mesh, edge_lengths(mesh, m.V), targets);
    const SeamlessMetric s = seamless_metric(mesh, metric.lengths, targets);
    EXPECT_LE(s.max_constraint_error, 1e-11) << name;
    EXPECT_LE(s.iterations, 5) << name;   // a flat torus or cylinder is seamless already
    expect_seamless_uv(check_uv(mesh, m.V, s.lengths, targets));
    ++tested;
  }
  EXPECT_GE(tested, 2);   // kitten, torus
}

/// The shared eight (genus 2), midpoint-subdivided once (1266 vertices).
TriangleArrays eight() { return test::midpoint_subdivision(test::read_triangles(test::shared_mesh("eight.off"))); }

struct EightCase {
  int cones, valence;
};

class SeamlessEight : public ::testing::TestWithParam<EightCase> {};

TEST_P(SeamlessEight, RicciMetricBecomesSeamless) {
  const TriangleArrays a = eight();
  const Mesh mesh = mesh_of(a);
  const VertexData<double> targets =
      cone_targets(mesh, test::saddle_vertices(mesh, a.V, GetParam().cones, 0.15), GetParam().valence);
  const ConeMetric metric = ricci_flow(mesh, edge_lengths(mesh, a.V), targets);
  const SeamlessMetric s = seamless_metric(mesh, metric.lengths, targets);
  EXPECT_EQ(s.handle_loops, 4);
  EXPECT_EQ(s.boundary_paths, 0);
  EXPECT_GT(s.initial_rotation_error, 1e-3);   // the Ricci metric alone is not seamless here
  EXPECT_LE(s.max_constraint_error, 1e-12);
  EXPECT_LE(s.iterations, 30);
  expect_seamless(mesh, s.lengths, targets);
  const UvCheck uv = check_uv(mesh, a.V, s.lengths, targets);
  EXPECT_GT(check_uv(mesh, a.V, metric.lengths, targets).rotation_error, 1e-3);
  expect_seamless_uv(uv);
  std::printf("eight %d×valence %d: %d iterations, %.3f s, distortion mean %.4f max %.3f\n", GetParam().cones,
              GetParam().valence, s.iterations, s.seconds, uv.distortion.mean, uv.distortion.max);
  // The barrier keeps every corner open: no triangle is near degenerate.
  const CornerData<double> angles = corner_angles(mesh, s.lengths);
  for (const double angle : angles.raw()) EXPECT_GT(angle, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Cones, SeamlessEight, ::testing::Values(EightCase{4, 6}, EightCase{8, 5}));

TEST(SeamlessMetric, EightWithOneValenceTwelveConeIsRefused) {
  // Angle 6π at one vertex: the conformal stage cannot carry it on this triangulation, and the
  // seamless Newton started from the input metric does not reach it either; both say so.
  TriangleArrays a = eight();
  const int cone = test::saddle_vertices(mesh_of(a), a.V, 1, 0.0)[0];
  a = test::star_refinement(a, cone);
  const Mesh mesh = mesh_of(a);
  const VertexData<double> targets = cone_targets(mesh, {cone}, 12);
  EXPECT_THROW(ricci_flow(mesh, edge_lengths(mesh, a.V), targets), NumericalError);
  SeamlessOptions options;
  options.max_iterations = 20;
  try {
    seamless_metric(mesh, edge_lengths(mesh, a.V), targets, options);
    FAIL() << "a valence-12 cone on the eight was accepted";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be met with this cone set"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rq
