// Holonomy report: rigid motions across cut segments and boundary-chain alignment on flat metrics.
#include "ricciquad/layout/layout.h"

#include <gtest/gtest.h>

#include <cmath>

#include "flat_meshes.h"
#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {
namespace {

/// The 8 corners of cube_surface(n, false): its cone vertices (angle 3π/2).
std::vector<int> cube_corners(const TriangleArrays& cube) {
  std::vector<int> corners;
  for (int v = 0; v < cube.V.rows(); ++v)
    if (cube.V.row(v).cwiseAbs().minCoeff() == 1.0) corners.push_back(v);
  return corners;
}

/// Largest distance between a segment side's uv mapped by the segment's motion and the other side.
double max_side_mismatch(const Mesh& mesh, const Layout& l, const CutSegment& s) {
  const RigidMotion motion{s.rotation, s.translation};
  const std::vector<Eigen::Vector2d> a = path_uv(mesh, l, s.halfedges), b = path_uv(mesh, l, s.halfedges, true);
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (motion.apply(a[i]) - b[i]).norm());
  return worst;
}

TEST(Holonomy, FlatSquareHasAlignedChainsAndNoSegments) {
  const TriangleArrays g = grid_rectangle(6, 4, 3.0, 2.0);
  const Mesh mesh(static_cast<int>(g.V.rows()), g.F);
  const EdgeData<double> lengths = edge_lengths(mesh, g.V);
  VertexData<char> corner(static_cast<std::size_t>(mesh.nVertices()), 0);
  for (int v : {0, 6, 28, 34}) corner[v] = 1;
  const CutGraph cut = cut_graph(mesh, lengths, {});
  const Layout l = layout(mesh, lengths, cut, corner);
  const Holonomy h = holonomy(mesh, cut, l, corner);
  EXPECT_TRUE(h.segments.empty());
  ASSERT_EQ(h.chains.size(), 4u);
  for (const BoundaryChain& c : h.chains) {
    EXPECT_FALSE(c.closed);
    EXPECT_LT(c.alignment_error, 1e-12);
  }
  EXPECT_LT(h.max_alignment_error, 1e-12);
  EXPECT_EQ(h.max_rotation_error, 0.0);
}

TEST(Holonomy, FlatTorusHasTrivialRotations) {
  const test::FlatMesh m = test::flat_torus(9, 7, 1.0, 1.4, 0.35);
  const CutGraph cut = cut_graph(m.mesh, m.lengths, {});
  const VertexData<char> singular = singular_vertices(m.mesh, m.lengths);
  for (char s : singular.raw()) EXPECT_EQ(s, 0);
  const Layout l = layout(m.mesh, m.lengths, cut, singular);
  const Holonomy h = holonomy(m.mesh, cut, l, singular);
  ASSERT_FALSE(h.segments.empty());
  EXPECT_TRUE(h.chains.empty());
  for (const CutSegment& s : h.segments) {
    EXPECT_LT(std::abs(s.rotation), 1e-12);
    EXPECT_EQ(s.quarter_turns, 0);
    EXPECT_LT(max_side_mismatch(m.mesh, l, s), 1e-12);
    // A translation by a lattice period: a·i + shear·j along u, b·j along v.
    EXPECT_GT(s.translation.norm(), 0.9);
  }
  EXPECT_LT(h.max_rotation_error, 1e-12);
}

TEST(Holonomy, CubeHasQuarterTurnRotations) {
  const TriangleArrays cube = cube_surface(6, false);
  const Mesh mesh(static_cast<int>(cube.V.rows()), cube.F);
  const EdgeData<double> lengths = edge_lengths(mesh, cube.V);
  const std::vector<int> cones = cube_corners(cube);
  VertexData<char> singular(static_cast<std::size_t>(mesh.nVertices()), 0);
  for (int v : cones) singular[v] = 1;
  const CutGraph cut = cut_graph(mesh, lengths, cones);
  const Layout l = layout(mesh, lengths, cut, singular);
  const Holonomy h = holonomy(mesh, cut, l, singular);
  ASSERT_FALSE(h.segments.empty());
  int turning = 0;
  for (const CutSegment& s : h.segments) {
    EXPECT_LT(s.rotation_error, 1e-12);
    EXPECT_LT(max_side_mismatch(mesh, l, s), 1e-12);
    turning += s.quarter_turns != 0;
  }
  EXPECT_GT(turning, 0);   // going around a cube corner turns by a quarter
  EXPECT_LT(h.max_rotation_error, 1e-12);
}

TEST(Holonomy, ConeOfNineTenthsTurnRotatesByItsDeficit) {
  const double deficit = 2 * M_PI / 10;
  const test::FlatMesh m = test::cone_fan(40, 5, 2 * M_PI - deficit);
  VertexData<char> singular(static_cast<std::size_t>(m.mesh.nVertices()), 0);
  singular[0] = 1;
  const CutGraph cut = cut_graph(m.mesh, m.lengths, {0});
  const Layout l = layout(m.mesh, m.lengths, cut, singular);
  const Holonomy h = holonomy(m.mesh, cut, l, singular);
  ASSERT_EQ(h.segments.size(), 1u);
  const CutSegment& s = h.segments.front();
  EXPECT_NEAR(std::abs(s.rotation), deficit, 1e-12);
  EXPECT_NEAR(s.rotation_error, deficit, 1e-12);   // 2π/10 is nearer to 0 than to π/2
  EXPECT_LT(max_side_mismatch(m.mesh, l, s), 1e-12);
  EXPECT_NEAR(h.max_rotation_error, deficit, 1e-12);
  // The rotation fixes the cone: it is the centre of the motion.
  const Eigen::Vector2d apex = l.uv[m.mesh.halfedge(Vertex{0}).idx];
  EXPECT_LT((RigidMotion{s.rotation, s.translation}.apply(apex) - apex).norm(), 1e-12);
}

TEST(Holonomy, ConeOfValenceFiveRotatesByAQuarterTurn) {
  const test::FlatMesh m = test::cone_fan(50, 4, 5 * M_PI / 2);   // angle excess: curvature −π/2
  VertexData<char> singular(static_cast<std::size_t>(m.mesh.nVertices()), 0);
  singular[0] = 1;
  const CutGraph cut = cut_graph(m.mesh, m.lengths, {0});
  const Layout l = layout(m.mesh, m.lengths, cut, singular);
  const Holonomy h = holonomy(m.mesh, cut, l, singular);
  ASSERT_EQ(h.segments.size(), 1u);
  EXPECT_NEAR(std::abs(h.segments.front().rotation), M_PI / 2, 1e-12);
  EXPECT_NE(h.segments.front().quarter_turns, 0);
  EXPECT_NE(h.segments.front().quarter_turns, 2);
  EXPECT_LT(h.max_rotation_error, 1e-12);
}

TEST(Holonomy, EdgeTransitionMatchesItsSegmentAndIsTrivialOffTheCut) {
  const TriangleArrays cube = cube_surface(3, false);
  const Mesh mesh(static_cast<int>(cube.V.rows()), cube.F);
  const EdgeData<double> lengths = edge_lengths(mesh, cube.V);
  const std::vector<int> cones = cube_corners(cube);
  const CutGraph cut = cut_graph(mesh, lengths, cones);
  const VertexData<char> singular = singular_vertices(mesh, lengths);
  const Layout l = layout(mesh, lengths, cut, singular);
  const Holonomy h = holonomy(mesh, cut, l, singular);
  for (const CutSegment& s : h.segments)
    for (Halfedge e : s.halfedges) {
      const RigidMotion t = edge_transition(mesh, l, e);
      EXPECT_LT(std::abs(std::remainder(t.rotation - s.rotation, 2 * M_PI)), 1e-12);
      EXPECT_LT((t.translation - s.translation).norm(), 1e-12);
    }
  for (int e = 0; e < mesh.nEdges(); ++e) {
    if (cut.is_cut[e]) continue;
    const RigidMotion t = edge_transition(mesh, l, mesh.halfedge(Edge{e}));
    EXPECT_EQ(t.rotation, 0.0);
    EXPECT_EQ(t.translation, Eigen::Vector2d::Zero());
  }
}

TEST(Holonomy, BoundaryTransitionAndMismatchedLayoutAreRefused) {
  const TriangleArrays g = grid_rectangle(2, 2, 1.0, 1.0);
  const Mesh mesh(static_cast<int>(g.V.rows()), g.F);
  const EdgeData<double> lengths = edge_lengths(mesh, g.V);
  const CutGraph cut = cut_graph(mesh, lengths, {});
  const Layout l = layout(mesh, lengths, cut);
  int boundary_edge = 0;
  while (!mesh.isBoundary(Edge{boundary_edge})) ++boundary_edge;
  EXPECT_THROW(edge_transition(mesh, l, mesh.halfedge(Edge{boundary_edge})), InputError);
  EXPECT_THROW(holonomy(mesh, cut, Layout{}, singular_vertices(mesh, lengths)), InputError);
}

}  // namespace
}  // namespace rq
