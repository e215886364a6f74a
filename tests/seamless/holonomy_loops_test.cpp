// Dual-loop basis: counts per topology, strip consistency, Z2-independence, flat rotations.
#include "ricciquad/seamless/holonomy_loops.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "ricciquad/conformal/delaunay_flips.h"
#include "ricciquad/core/error.h"
#include "ricciquad/pipeline/load_input.h"
#include "bad_triangulations.h"
#include "ricciquad/mesh/feature_edges.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"
#include "ricciquad/seamless/seamless.h"
#include "seamless_fixtures.h"
#include "test_support.h"

namespace rq {
namespace {

Mesh mesh_of(const TriangleArrays& a) { return Mesh(static_cast<int>(a.V.rows()), a.F); }

/// Each step stays in one face and the next step enters across the edge this one leaves by.
void expect_consistent_strip(const Mesh& mesh, const HolonomyLoop& loop) {
  ASSERT_FALSE(loop.strip.empty());
  for (std::size_t i = 0; i < loop.strip.size(); ++i) {
    const HolonomyLoop::Step& s = loop.strip[i];
    EXPECT_EQ(mesh.face(s.enter).idx, mesh.face(s.leave).idx);
    EXPECT_NE(s.enter.idx, s.leave.idx);
    if (i + 1 < loop.strip.size()) { EXPECT_EQ(loop.strip[i + 1].enter.idx, mesh.twin(s.leave).idx); }
  }
  const HolonomyLoop::Step &first = loop.strip.front(), &last = loop.strip.back();
  if (loop.kind == HolonomyLoop::Kind::Handle) {
    EXPECT_EQ(first.enter.idx, mesh.twin(last.leave).idx);
  } else {
    EXPECT_TRUE(mesh.isBoundary(mesh.twin(first.enter)));
    EXPECT_TRUE(mesh.isBoundary(mesh.twin(last.leave)));
  }
  EXPECT_EQ(loop.terms.size(), loop.strip.size());
}

/// A set of dual loops is Z2-null-homologous exactly when the edges it crosses an odd number of
/// times disconnect the vertex graph; check that no non-empty subset does.
void expect_independent_in_homology(const Mesh& mesh, const std::vector<HolonomyLoop>& loops) {
  const int n = static_cast<int>(loops.size());
  for (int subset = 1; subset < (1 << n); ++subset) {
    std::vector<int> crossings(mesh.nEdges(), 0);
    for (int i = 0; i < n; ++i)
      if (subset & (1 << i))
        for (const HolonomyLoop::Step& s : loops[i].strip) crossings[mesh.edge(s.leave).idx] ^= 1;
    std::vector<int> parent(mesh.nVertices());
    std::iota(parent.begin(), parent.end(), 0);
    auto root = [&](int v) {
      while (parent[v] != v) v = parent[v];
      return v;
    };
    int components = mesh.nVertices();
    for (int e = 0; e < mesh.nEdges(); ++e) {
      if (crossings[e]) continue;
      const Halfedge h = mesh.halfedge(Edge{e});
      const int a = root(mesh.tail(h).idx), b = root(mesh.head(h).idx);
      if (a != b) parent[a] = b, --components;
    }
    EXPECT_EQ(components, 1) << "loop subset " << subset << " is null-homologous";
  }
}

TEST(HolonomyLoops, TorusHasTwoIndependentHandleLoops) {
  const Mesh mesh = mesh_of(torus(16, 9, 2.0, 0.7));
  const std::vector<HolonomyLoop> loops = holonomy_loops(mesh);
  ASSERT_EQ(loops.size(), 2u);
  for (const HolonomyLoop& loop : loops) {
    EXPECT_EQ(loop.kind, HolonomyLoop::Kind::Handle);
    expect_consistent_strip(mesh, loop);
  }
  expect_independent_in_homology(mesh, loops);
}

TEST(HolonomyLoops, EightHasFourIndependentHandleLoops) {
  const TriangleArrays a = test::read_triangles(test::shared_mesh("eight.off"));
  const Mesh mesh = mesh_of(a);
  const std::vector<HolonomyLoop> loops = holonomy_loops(mesh);
  ASSERT_EQ(loops.size(), 4u);
  for (const HolonomyLoop& loop : loops) expect_consistent_strip(mesh, loop);
  expect_independent_in_homology(mesh, loops);
}

TEST(HolonomyLoops, DiskAndSphereHaveNone) {
  EXPECT_TRUE(holonomy_loops(mesh_of(grid_rectangle(5, 4, 1.0, 1.0))).empty());
  EXPECT_TRUE(holonomy_loops(mesh_of(cube_surface(4, true))).empty());
}

TEST(HolonomyLoops, AnnulusHasOneBoundaryPathAlignedWhenFlatAndSquare) {
  const Mesh mesh = mesh_of(test::square_annulus(20, 0.0));
  const std::vector<HolonomyLoop> loops = holonomy_loops(mesh);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].kind, HolonomyLoop::Kind::BoundaryPath);
  EXPECT_EQ(loops[0].boundary_loop, 1);
  expect_consistent_strip(mesh, loops[0]);
  const TriangleArrays a = test::square_annulus(20, 0.0);
  const double rotation = loop_rotation(loops[0], corner_angles(mesh, edge_lengths(mesh, a.V)));
  EXPECT_NEAR(rotation, nearest_quarter_turn(rotation), 1e-12);
}

TEST(HolonomyLoops, TwistedAnnulusPathRotationIsOffByTheTwist) {
  for (const double twist : {0.1, -0.3, 0.6}) {
    const TriangleArrays a = test::square_annulus(20, twist);
    const Mesh mesh = mesh_of(a);
    const std::vector<HolonomyLoop> loops = holonomy_loops(mesh);
    ASSERT_EQ(loops.size(), 1u);
    const double rotation = loop_rotation(loops[0], corner_angles(mesh, edge_lengths(mesh, a.V)));
    EXPECT_NEAR(std::abs(rotation - nearest_quarter_turn(rotation)), std::abs(twist), 1e-12) << twist;
  }
}

TEST(HolonomyLoops, DisconnectedMeshIsRefused) {
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 3, 4, 5;
  EXPECT_THROW(holonomy_loops(Mesh(6, F)), InputError);
}

// Metric-preserving flips keep the surface and transport_loops keeps each strip's curve, so every
// loop's rotation is unchanged, for any metric (here a torus and a disk with holes with their own
// edge lengths, badly triangulated so that many edges flip).
TEST(HolonomyLoops, TransportedThroughFlipsKeepTheirRotations) {
  const TriangleArrays torus_mesh = test::randomly_flipped(torus(16, 8, 2.0, 0.7), 0.3, 4);
  const LoadedInput holes = load_input(test::shared_mesh("3holes.off"));
  for (const TriangleArrays& g : {torus_mesh, test::randomly_flipped({holes.V, holes.F}, 0.3, 2)}) {
    Mesh mesh = mesh_of(g);
    EdgeData<double> lengths = edge_lengths(mesh, g.V);
    std::vector<HolonomyLoop> loops = holonomy_loops(mesh);
    ASSERT_FALSE(loops.empty());
    std::vector<double> before;
    for (const HolonomyLoop& loop : loops) before.push_back(loop_rotation(loop, corner_angles(mesh, lengths)));
    Mesh replay = mesh;
    FlipHistory history;
    ASSERT_GT(flip_to_delaunay(mesh, lengths, history), 10);
    transport_loops(replay, history, 0, loops);
    EXPECT_EQ(replay.faces(), mesh.faces());   // the replay reaches the same triangulation
    const CornerData<double> angles = corner_angles(mesh, lengths);
    for (std::size_t i = 0; i < loops.size(); ++i) {
      expect_consistent_strip(mesh, loops[i]);
      EXPECT_NEAR(loop_rotation(loops[i], angles), before[i], 1e-10) << i;
    }
  }
}

TEST(HolonomyLoops, FeatureCurvesJoinTheBoundaryLoopsTheyTouchAndGetOnePathPerGroup) {
  const TriangleArrays grid = grid_rectangle(6, 6, 1, 1);
  const Mesh mesh = mesh_of(grid);
  // A feature from the boundary (vertex 3) up to vertex 24 needs no path: the sector angles at
  // its boundary end fix its direction. A separate inner segment 29–30 needs one.
  const EdgeData<char> touching = feature_edge_flags(mesh, make_feature_curves({{3, 10}, {10, 17}, {17, 24}}));
  EXPECT_TRUE(holonomy_loops(mesh, touching).empty());
  const EdgeData<char> floating =
      feature_edge_flags(mesh, make_feature_curves({{3, 10}, {10, 17}, {17, 24}, {29, 30}}));
  const std::vector<HolonomyLoop> loops = holonomy_loops(mesh, floating);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].kind, HolonomyLoop::Kind::FeaturePath);
  const HolonomyLoop::Step& last = loops[0].strip.back();
  EXPECT_TRUE(floating[mesh.edge(last.leave)]);   // it ends across the floating feature
  EXPECT_TRUE(mesh.isBoundary(mesh.twin(loops[0].strip.front().enter)));
  // Without boundary the first feature curve is the reference: a box's one connected network needs no path.
  const TriangleArrays box = cube_surface(3, false);
  const Mesh closed = mesh_of(box);
  EXPECT_TRUE(holonomy_loops(closed, feature_edge_flags(closed, sharp_edges(closed, box.V, 0.6))).empty());
}

}  // namespace
}  // namespace rq
