// Layout: isometric, non-inverted, accurate on large meshes, aligned to the first chain.
#include "ricciquad/layout/layout.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "flat_meshes.h"
#include "ricciquad/conformal/ricci_flow.h"
#include "ricciquad/core/error.h"
#include "ricciquad/io/read_mesh.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"
#include "ricciquad/mesh/topology.h"
#include "ricciquad/mesh/validate.h"
#include "test_support.h"

namespace rq {
namespace {

double signed_area(const Layout& l, int f) {
  const Eigen::Vector2d a = l.uv[3 * f], b = l.uv[3 * f + 1], c = l.uv[3 * f + 2];
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

/// Largest |uv edge length − metric length| / metric length over all interior halfedges.
double max_relative_length_error(const Mesh& mesh, const EdgeData<double>& lengths, const Layout& l) {
  double worst = 0;
  for (int h = 0; h < mesh.nInteriorHalfedges(); ++h) {
    const double uv_length = (l.uv[mesh.next(Halfedge{h}).idx] - l.uv[h]).norm();
    worst = std::max(worst, std::abs(uv_length - lengths[mesh.edge(Halfedge{h})]) / lengths[mesh.edge(Halfedge{h})]);
  }
  return worst;
}

/// Largest |angle sum from uv − angle sum from lengths| / angle sum over all vertices.
double max_relative_angle_sum_error(const Mesh& mesh, const EdgeData<double>& lengths, const Layout& l) {
  CornerData<double> uv_angles(static_cast<std::size_t>(mesh.nCorners()));
  for (int c = 0; c < mesh.nCorners(); ++c) {
    const Halfedge h{c};
    const Eigen::Vector2d u = l.uv[mesh.next(h).idx] - l.uv[c], v = l.uv[mesh.prev(h).idx] - l.uv[c];
    uv_angles[c] = std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
  }
  const VertexData<double> from_uv = angle_sums(mesh, uv_angles);
  const VertexData<double> from_lengths = angle_sums(mesh, corner_angles(mesh, lengths));
  double worst = 0;
  for (int v = 0; v < mesh.nVertices(); ++v)
    worst = std::max(worst, std::abs(from_uv[v] - from_lengths[v]) / from_lengths[v]);
  return worst;
}

CutGraph no_cut(const Mesh& mesh) { return {EdgeData<char>(static_cast<std::size_t>(mesh.nEdges()), 0)}; }

TEST(Layout, FlatSquareReproducesTheGridUpToARigidMotion) {
  const TriangleArrays g = grid_rectangle(5, 3, 2.5, 1.5);
  const Mesh mesh(static_cast<int>(g.V.rows()), g.F);
  const EdgeData<double> lengths = edge_lengths(mesh, g.V);
  const Layout l = layout(mesh, lengths, no_cut(mesh));
  std::vector<Eigen::Vector2d> grid_points, uv_points;
  for (int c = 0; c < mesh.nCorners(); ++c) {
    grid_points.push_back(g.V.row(mesh.vertex(Corner{c}).idx).head<2>().transpose());
    uv_points.push_back(l.uv[c]);
  }
  const RigidMotion motion = fit_rigid_motion(grid_points, uv_points);
  for (std::size_t i = 0; i < grid_points.size(); ++i)
    EXPECT_LT((motion.apply(grid_points[i]) - uv_points[i]).norm(), 1e-14);
  EXPECT_LT(quarter_turn_distance(motion.rotation), 1e-15);
  // The first chain (between two corners of the rectangle) runs along +u from the origin.
  const std::vector<BoundaryChain> chains = boundary_chains(mesh, no_cut(mesh), singular_vertices(mesh, lengths));
  ASSERT_EQ(chains.size(), 4u);
  const std::vector<Eigen::Vector2d> first = path_uv(mesh, l, chains.front().halfedges);
  EXPECT_LT(first.front().norm(), 1e-15);
  for (std::size_t i = 1; i < first.size(); ++i) {
    EXPECT_NEAR(first[i].y(), 0.0, 1e-15);
    EXPECT_GT(first[i].x(), first[i - 1].x());
  }
}

TEST(Layout, CornersOfOneCutVertexShareTheirUv) {
  const test::FlatMesh m = test::flat_torus(7, 5, 1.0, 1.3, 0.4);
  const CutGraph cut = cut_graph(m.mesh, m.lengths, {});
  const Layout l = layout(m.mesh, m.lengths, cut);
  const CutVertices cv = cut_vertices(m.mesh, cut);
  std::vector<int> first(static_cast<std::size_t>(cv.count), -1);
  for (int c = 0; c < m.mesh.nCorners(); ++c) {
    if (first[cv.id[c]] < 0) first[cv.id[c]] = c;
    EXPECT_EQ(l.uv[c], l.uv[first[cv.id[c]]]);
  }
}

TEST(Layout, PerturbedPlanarGridOf20kFacesStaysAccurate) {
  TriangleArrays g = grid_rectangle(100, 100, 1.0, 1.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.3 / 100, 0.3 / 100);
  for (int v = 0; v < g.V.rows(); ++v) {
    const double x = g.V(v, 0), y = g.V(v, 1);
    if (x > 0 && x < 1) g.V(v, 0) += jitter(rng);
    if (y > 0 && y < 1) g.V(v, 1) += jitter(rng);
  }
  const Mesh mesh(static_cast<int>(g.V.rows()), g.F);
  ASSERT_EQ(mesh.nFaces(), 20000);
  const EdgeData<double> lengths = edge_lengths(mesh, g.V);
  const Layout l = layout(mesh, lengths, no_cut(mesh));
  EXPECT_LT(max_relative_angle_sum_error(mesh, lengths, l), 1e-11);
  EXPECT_LT(max_relative_length_error(mesh, lengths, l), 1e-11);
  for (int f = 0; f < mesh.nFaces(); ++f) ASSERT_GT(signed_area(l, f), 0) << "face " << f;
}

TEST(Layout, CubeOf20kFacesIsIsometricAndNotInverted) {
  const TriangleArrays cube = cube_surface(41, false);
  const Mesh mesh(static_cast<int>(cube.V.rows()), cube.F);
  ASSERT_GT(mesh.nFaces(), 20000);
  const EdgeData<double> lengths = edge_lengths(mesh, cube.V);
  std::vector<int> cones;
  for (int v = 0; v < cube.V.rows(); ++v)
    if (cube.V.row(v).cwiseAbs().minCoeff() == 1.0) cones.push_back(v);
  const Layout l = layout(mesh, lengths, cut_graph(mesh, lengths, cones));
  EXPECT_LT(max_relative_angle_sum_error(mesh, lengths, l), 1e-11);
  EXPECT_LT(max_relative_length_error(mesh, lengths, l), 1e-12);
  for (int f = 0; f < mesh.nFaces(); ++f) ASSERT_GT(signed_area(l, f), 0) << "face " << f;
}

TEST(Layout, ConeFansAreIsometricAndNotInverted) {
  for (double cone_angle : {2 * M_PI * 0.9, 2.5 * M_PI}) {
    const test::FlatMesh m = test::cone_fan(30, 6, cone_angle);
    const Layout l = layout(m.mesh, m.lengths, cut_graph(m.mesh, m.lengths, {0}));
    EXPECT_LT(max_relative_length_error(m.mesh, m.lengths, l), 1e-13);
    for (int f = 0; f < m.mesh.nFaces(); ++f) EXPECT_GT(signed_area(l, f), 0) << "face " << f;
  }
}

TEST(Layout, NearlyFlatMetricSpreadsItsClosureError) {
  // An uncut disk whose centre has angle 2π(1 + δ): the fan cannot close up in the plane. Placed
  // face by face, one seam would absorb a rotation of 2πδ times its distance from the centre in
  // edge lengths (≈ 6e-8 here); spread out, no edge is off by more than about the defect itself.
  const double delta = 1e-9;
  const test::FlatMesh m = test::cone_fan(40, 10, 2 * M_PI * (1 + delta));
  const Layout l = layout(m.mesh, m.lengths, no_cut(m.mesh));
  EXPECT_LT(max_relative_length_error(m.mesh, m.lengths, l), 2 * M_PI * delta);
  for (int f = 0; f < m.mesh.nFaces(); ++f) EXPECT_GT(signed_area(l, f), 0) << "face " << f;
}

TEST(Layout, PlanarSharedMeshesAreReproducedUpToARigidMotion) {
  int planar = 0;
  for (const std::string& name : test::shared_mesh_names()) {
    if (name == "cow_nonmanifold.obj") continue;   // refused by validation
    const ValidatedMesh valid = require_valid(read_mesh(test::shared_mesh(name)));
    if (valid.V.col(2).cwiseAbs().maxCoeff() != 0.0) continue;   // only z = 0 meshes are flat as given
    SCOPED_TRACE(name);
    ++planar;
    const Mesh mesh(static_cast<int>(valid.V.rows()), valid.F);
    const EdgeData<double> lengths = edge_lengths(mesh, valid.V);
    const Layout l = layout(mesh, lengths, cut_graph(mesh, lengths, {}));
    std::vector<Eigen::Vector2d> plane, uv;
    for (int c = 0; c < mesh.nCorners(); ++c) {
      plane.push_back(valid.V.row(mesh.vertex(Corner{c}).idx).head<2>().transpose());
      uv.push_back(l.uv[c]);
    }
    const RigidMotion motion = fit_rigid_motion(plane, uv);
    double worst = 0, extent = 0;
    for (std::size_t i = 0; i < plane.size(); ++i) {
      worst = std::max(worst, (motion.apply(plane[i]) - uv[i]).norm());
      extent = std::max(extent, uv[i].norm());
    }
    EXPECT_LT(worst, 1e-12 * extent);
    EXPECT_LT(max_relative_angle_sum_error(mesh, lengths, l), 1e-11);
    for (int f = 0; f < mesh.nFaces(); ++f) ASSERT_GT(signed_area(l, f), 0) << "face " << f;
  }
  EXPECT_GE(planar, 2);   // mouth.obj (an annulus: its cut joins the loops) and robot.obj
}

TEST(Layout, RicciFlatMetricsOfSharedMeshesLayOutFaithfully) {
  // Cones valid for Gauss–Bonnet: 8 of valence 3 on a closed genus-0 surface, none on a torus,
  // 4 boundary corners of valence 1 on a disk, 2 interior cones of valence 6 on head (χ = −1).
  for (const char* name : {"kitten.off", "torus.obj", "fandisk.off", "spot.obj", "nefertiti.off", "head.off"}) {
    SCOPED_TRACE(name);
    const ValidatedMesh valid = require_valid(read_mesh(test::shared_mesh(name)));
    const Mesh mesh(static_cast<int>(valid.V.rows()), valid.F);
    const Topology t = topology(mesh, valid.V);
    std::vector<int> interior, boundary, cones;
    for (int v = 0; v < mesh.nVertices(); ++v) (mesh.isBoundary(Vertex{v}) ? boundary : interior).push_back(v);
    VertexData<double> target(static_cast<std::size_t>(mesh.nVertices()));
    VertexData<char> singular(static_cast<std::size_t>(mesh.nVertices()), 0);
    for (int v = 0; v < mesh.nVertices(); ++v) target[v] = mesh.isBoundary(Vertex{v}) ? M_PI : 2 * M_PI;
    if (t.boundary_loop_sizes.empty() && t.genus == 0) {
      cones = test::farthest_point_sample(valid.V, interior, 8);
      for (int c : cones) target[c] = 3 * M_PI / 2;
    } else if (t.boundary_loop_sizes.size() == 1) {
      for (int c : test::farthest_point_sample(valid.V, boundary, 4)) {
        target[c] = M_PI / 2;
        singular[c] = 1;
      }
    } else if (t.euler == -1) {
      cones = test::farthest_point_sample(valid.V, interior, 2);
      for (int c : cones) target[c] = 3 * M_PI;
    }
    for (int c : cones) singular[c] = 1;
    const ConeMetric metric = ricci_flow(mesh, edge_lengths(mesh, valid.V), target);
    const CutGraph cut = cut_graph(mesh, metric.lengths, cones);
    const Layout l = layout(mesh, metric.lengths, cut, singular);
    for (int f = 0; f < mesh.nFaces(); ++f) ASSERT_GT(signed_area(l, f), 0) << "face " << f;
    CornerData<double> uv_angles(static_cast<std::size_t>(mesh.nCorners()));
    for (int c = 0; c < mesh.nCorners(); ++c) {
      const Eigen::Vector2d u = l.uv[mesh.next(Halfedge{c}).idx] - l.uv[c], v = l.uv[mesh.prev(Halfedge{c}).idx] - l.uv[c];
      uv_angles[c] = std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
    }
    const VertexData<double> sums = angle_sums(mesh, uv_angles);
    for (int v = 0; v < mesh.nVertices(); ++v) ASSERT_NEAR(sums[v], target[v], 1e-9) << "vertex " << v;
    // Cone rotations are quarter turns; only head's cut between its boundary loops may turn freely.
    if (t.boundary_loop_sizes.empty()) { EXPECT_LT(holonomy(mesh, cut, l, singular).max_rotation_error, 1e-9); }
  }
}

TEST(Layout, ClosedSurfaceIsAlignedToItsFirstCutSegment) {
  const test::FlatMesh m = test::flat_torus(6, 5, 1.0, 1.0, 0.3);
  const CutGraph cut = cut_graph(m.mesh, m.lengths, {});
  const VertexData<char> singular = singular_vertices(m.mesh, m.lengths);
  const Layout l = layout(m.mesh, m.lengths, cut, singular);
  const std::vector<CutSegment> segments = cut_segments(m.mesh, cut, singular);
  ASSERT_FALSE(segments.empty());
  const std::vector<Eigen::Vector2d> side = path_uv(m.mesh, l, segments.front().halfedges);
  EXPECT_LT(side.front().norm(), 1e-15);
  EXPECT_NEAR(chord_direction(side), 0.0, 1e-15);
}

TEST(Layout, SingleTriangleHasItsSideLengths) {
  Eigen::MatrixXi F(1, 3);
  F << 0, 1, 2;
  const Mesh mesh(3, F);
  EdgeData<double> lengths(3);
  for (int h = 0; h < 3; ++h) lengths[mesh.edge(Halfedge{h})] = 3.0 + h;   // sides 3, 4, 5
  const Layout l = layout(mesh, lengths, no_cut(mesh));
  EXPECT_LT(max_relative_length_error(mesh, lengths, l), 1e-15);
  EXPECT_NEAR(signed_area(l, 0), 6.0, 1e-14);
}

TEST(Layout, TriangleBreakingTheTriangleInequalityStaysFinite) {
  Eigen::MatrixXi F(1, 3);
  F << 0, 1, 2;
  const Mesh mesh(3, F);
  EdgeData<double> lengths(3);
  for (int h = 0; h < 3; ++h) lengths[mesh.edge(Halfedge{h})] = h == 0 ? 3.0 : 1.0;
  const Layout l = layout(mesh, lengths, no_cut(mesh));
  for (const Eigen::Vector2d& p : l.uv.raw()) EXPECT_TRUE(p.allFinite());
  EXPECT_NEAR(signed_area(l, 0), 0.0, 1e-15);   // the extended angles (π, 0, 0) flatten it
}

TEST(Layout, CutThatLeavesNoDiskIsRefused) {
  const test::FlatMesh m = test::flat_torus(5, 5, 1.0, 1.0, 0.0);
  EXPECT_THROW(layout(m.mesh, m.lengths, no_cut(m.mesh)), InputError);
  EXPECT_THROW(layout(m.mesh, EdgeData<double>(4, 1.0), no_cut(m.mesh)), InputError);
  EXPECT_THROW(layout(m.mesh, m.lengths, cut_graph(m.mesh, m.lengths, {}), VertexData<char>(2, 0)), InputError);
}

}  // namespace
}  // namespace rq
