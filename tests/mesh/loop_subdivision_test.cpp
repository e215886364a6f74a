// Loop subdivision: analytic masks, counts, topology, boundaries, corners, vertex order.
#include "ricciquad/mesh/loop_subdivision.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ricciquad/core/error.h"
#include "ricciquad/io/read_mesh.h"
#include "ricciquad/mesh/mesh.h"
#include "ricciquad/mesh/topology.h"
#include "ricciquad/mesh/validate.h"
#include "test_support.h"

namespace rq {
namespace {

Topology topology_of(const TriangleArrays& m) { return topology(Mesh(static_cast<int>(m.V.rows()), m.F), m.V); }

TriangleArrays octahedron() {
  TriangleArrays m;
  m.V.resize(6, 3);
  m.V << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
  m.F.resize(8, 3);
  m.F << 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5;
  return m;
}

// Fan of n triangles around the origin with its rim on the unit circle.
TriangleArrays disk_fan(int n) {
  TriangleArrays m;
  m.V.resize(n + 1, 3);
  m.V.row(0) << 0, 0, 0;
  for (int i = 0; i < n; ++i) m.V.row(i + 1) << std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), 0;
  m.F.resize(n, 3);
  for (int i = 0; i < n; ++i) m.F.row(i) << 0, 1 + i, 1 + (i + 1) % n;
  return m;
}

TEST(LoopSubdivision, OctahedronMatchesTheMasks) {
  const TriangleArrays o = octahedron();
  const TriangleArrays s = loop_subdivision(o.V, o.F, 1);
  // Even vertex of valence 4: β = 3/32, neighbours sum to 0, so v' = (1 − 4β)·v.
  for (int v = 0; v < 6; ++v) EXPECT_LT((s.V.row(v) - (1 - 4 * 3.0 / 32) * o.V.row(v)).norm(), 1e-15);
  // Odd vertex of edge (0, 2): 3/8·(e_x + e_y) + 1/8·(e_z − e_z).
  const Mesh mesh(6, o.F);
  const int e = mesh.edge(Halfedge{0}).idx;   // halfedge 0 runs from vertex 0 to vertex 2
  EXPECT_LT((s.V.row(6 + e) - Eigen::RowVector3d(0.375, 0.375, 0)).norm(), 1e-15);
}

TEST(LoopSubdivision, TetrahedronUsesWarrenValenceThreeWeight) {
  TriangleArrays t;
  t.V.resize(4, 3);
  t.V << 1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1;   // centroid at the origin
  t.F.resize(4, 3);
  t.F << 0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2;
  const TriangleArrays s = loop_subdivision(t.V, t.F, 1);
  // β = 3/16 and the three neighbours sum to −v: v' = (1 − 9/16)·v − 3/16·v = v/4.
  for (int v = 0; v < 4; ++v) EXPECT_LT((s.V.row(v) - 0.25 * t.V.row(v)).norm(), 1e-15);
}

TEST(LoopSubdivision, CountsAndEulerCharacteristicOverRounds) {
  const TriangleArrays base = torus(8, 5, 2.0, 0.5);
  const Topology t0 = topology_of(base);
  for (int times = 0; times <= 3; ++times) {
    const TriangleArrays s = loop_subdivision(base.V, base.F, times);
    const Topology t = topology_of(s);
    // Each round: V += E, E = 2E + 3F, F = 4F.
    int V = t0.vertices, E = t0.edges, F = t0.faces;
    for (int r = 0; r < times; ++r) {
      V += E;
      E = 2 * E + 3 * F;
      F *= 4;
    }
    EXPECT_EQ(t.vertices, V);
    EXPECT_EQ(t.faces, F);
    EXPECT_EQ(s.F.rows(), base.F.rows() * (1 << (2 * times)));
    EXPECT_EQ(t.euler, t0.euler);
    EXPECT_TRUE(t.boundary_loop_sizes.empty());   // closed stays closed
  }
}

TEST(LoopSubdivision, OriginalVerticesKeepTheirIndicesAndFaceOrder) {
  const TriangleArrays base = cube_surface(2, true);
  const TriangleArrays s = loop_subdivision(base.V, base.F, 1);
  const int nV = static_cast<int>(base.V.rows());
  for (int f = 0; f < base.F.rows(); ++f) {
    // Child 4f+k for k < 3 holds original corner k of face f; child 4f+3 is the middle face.
    EXPECT_EQ(s.F(4 * f + 0, 0), base.F(f, 0));
    EXPECT_EQ(s.F(4 * f + 1, 1), base.F(f, 1));
    EXPECT_EQ(s.F(4 * f + 2, 2), base.F(f, 2));
    for (int k = 0; k < 3; ++k) EXPECT_GE(s.F(4 * f + 3, k), nV);
  }
  // Each original vertex moves by less than its shortest edge.
  for (int v = 0; v < nV; ++v) EXPECT_LT((s.V.row(v) - base.V.row(v)).norm(), 0.3) << "vertex " << v;
}

TEST(LoopSubdivision, PlanarGridStaysPlanarRectangleWithFixedCorners) {
  const double w = 3.0, h = 2.0;
  const TriangleArrays g = grid_rectangle(3, 2, w, h);
  const TriangleArrays s = loop_subdivision(g.V, g.F, 3);
  const Topology t = topology_of(s);
  ASSERT_EQ(t.boundary_loop_sizes.size(), 1u);
  EXPECT_EQ(t.euler, 1);
  EXPECT_NEAR(t.boundary_loop_lengths[0], 2 * (w + h), 1e-12);
  for (int v = 0; v < s.V.rows(); ++v) {
    EXPECT_EQ(s.V(v, 2), 0.0);
    EXPECT_GE(s.V(v, 0), -1e-15);
    EXPECT_LE(s.V(v, 0), w + 1e-15);
    EXPECT_GE(s.V(v, 1), -1e-15);
    EXPECT_LE(s.V(v, 1), h + 1e-15);
  }
  for (int corner : {0, 3, 8, 11}) EXPECT_EQ(s.V.row(corner), g.V.row(corner)) << "corner " << corner;
  // Every boundary vertex of the result lies on the rectangle's boundary.
  const Mesh mesh(static_cast<int>(s.V.rows()), s.F);
  for (Halfedge b : mesh.boundaryLoop(0)) {
    const Eigen::RowVector3d p = s.V.row(mesh.tail(b).idx);
    const double gap = std::min({std::abs(p.x()), std::abs(p.x() - w), std::abs(p.y()), std::abs(p.y() - h)});
    EXPECT_LT(gap, 1e-14) << "boundary vertex " << mesh.tail(b).idx;
  }
}

TEST(LoopSubdivision, SmoothBoundaryUsesTheBSplineRuleAndSharpOneStaysFixed) {
  const TriangleArrays smooth = disk_fan(16);   // rim bends by 22.5° per vertex
  const TriangleArrays s = loop_subdivision(smooth.V, smooth.F, 1);
  EXPECT_LT(s.V.row(0).norm(), 1e-15);   // interior centre of valence 16: symmetric ring
  for (int i = 0; i < 16; ++i) {
    const int v = 1 + i, prev = 1 + (i + 15) % 16, next = 1 + (i + 1) % 16;
    const Eigen::RowVector3d expected = 0.75 * smooth.V.row(v) + 0.125 * (smooth.V.row(prev) + smooth.V.row(next));
    EXPECT_LT((s.V.row(v) - expected).norm(), 1e-15);
  }
  const TriangleArrays sharp = disk_fan(6);     // rim bends by 60°: corners
  const TriangleArrays t = loop_subdivision(sharp.V, sharp.F, 2);
  for (int v = 1; v <= 6; ++v) EXPECT_EQ(t.V.row(v), sharp.V.row(v));
}

TEST(LoopSubdivision, BadArgumentsAreInputErrors) {
  const TriangleArrays g = grid_rectangle(1, 1, 1.0, 1.0);
  EXPECT_THROW(loop_subdivision(g.V, g.F, -1), InputError);
  EXPECT_THROW(loop_subdivision(g.V, g.F, 40), InputError);
  Eigen::MatrixXi nonManifold(3, 3);
  nonManifold << 0, 1, 2, 1, 0, 3, 0, 1, 3;
  Eigen::MatrixXd V = Eigen::MatrixXd::Random(4, 3);
  EXPECT_THROW(loop_subdivision(V, nonManifold, 1), InputError);
  const TriangleArrays same = loop_subdivision(g.V, g.F, 0);
  EXPECT_EQ(same.V, g.V);
  EXPECT_EQ(same.F, g.F);
}

// Property over the shared meshes: one round keeps χ, genus and the number of boundary loops,
// planar meshes stay exactly planar.
TEST(LoopSubdivision, SharedMeshesKeepTheirTopology) {
  int planar = 0;
  for (const std::string& name : test::shared_mesh_names()) {
    if (name == "cow_nonmanifold.obj") continue;
    const ValidatedMesh m = require_valid(read_mesh(test::shared_mesh(name)));
    const Topology before = topology(Mesh(static_cast<int>(m.V.rows()), m.F), m.V);
    const TriangleArrays s = loop_subdivision(m.V, m.F, 1);
    const Topology after = topology_of(s);
    EXPECT_EQ(after.euler, before.euler) << name;
    EXPECT_EQ(after.genus, before.genus) << name;
    EXPECT_EQ(after.boundary_loop_sizes.size(), before.boundary_loop_sizes.size()) << name;
    if (m.V.col(2).cwiseAbs().maxCoeff() == 0.0) {
      EXPECT_EQ(s.V.col(2).cwiseAbs().maxCoeff(), 0.0) << name;
      ++planar;
    }
  }
  EXPECT_EQ(planar, 2);   // mouth.obj and robot.obj
}

TEST(LoopSubdivision, SharedEightThreeTimesReachesThePaperSize) {
  const ValidatedMesh eight = require_valid(read_mesh(test::shared_mesh("eight.off")));
  const TriangleArrays s = loop_subdivision(eight.V, eight.F, 3);
  const Topology t = topology_of(s);
  EXPECT_EQ(t.faces, eight.F.rows() * 64);
  EXPECT_EQ(t.euler, -2);
  EXPECT_EQ(t.genus, 2);
  EXPECT_GT(t.vertices, 19000);
  EXPECT_LT(t.vertices, 21000);
}

}  // namespace
}  // namespace rq
