// Tree–cotree cut graph: the cut surface is a disk through every cone, on analytic and shared meshes.
#include "ricciquad/cut/cut_graph.h"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "ricciquad/core/error.h"
#include "ricciquad/io/read_mesh.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"
#include "ricciquad/mesh/topology.h"
#include "ricciquad/mesh/validate.h"
#include "test_support.h"

namespace rq {
namespace {

struct Surface {
  Mesh mesh;
  EdgeData<double> lengths;
};

Surface surface(const TriangleArrays& a) {
  Mesh m(static_cast<int>(a.V.rows()), a.F);
  EdgeData<double> l = edge_lengths(m, a.V);
  return {std::move(m), std::move(l)};
}

/// Faces reachable from face 0 across non-cut interior edges.
int reachable_faces(const Mesh& mesh, const CutGraph& cut) {
  std::vector<char> seen(static_cast<std::size_t>(mesh.nFaces()), 0);
  std::vector<int> stack{0};
  seen[0] = 1;
  int count = 0;
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    ++count;
    for (int k = 0; k < 3; ++k) {
      const Halfedge t = mesh.twin(Halfedge{3 * f + k});
      if (mesh.isBoundary(t) || cut.is_cut[mesh.edge(t)] || seen[mesh.face(t).idx]) continue;
      seen[mesh.face(t).idx] = 1;
      stack.push_back(mesh.face(t).idx);
    }
  }
  return count;
}

void expect_disk_through_cones(const Mesh& mesh, const CutGraph& cut, const std::vector<int>& cones) {
  EXPECT_EQ(cut_surface_euler(mesh, cut), 1);
  EXPECT_EQ(reachable_faces(mesh, cut), mesh.nFaces());
  const VertexData<int> degree = cut_degree(mesh, cut);
  for (int c : cones) EXPECT_TRUE(degree[c] > 0 || mesh.isBoundary(Vertex{c})) << "cone " << c;
  // No dangling edge is left at a regular interior vertex.
  std::vector<char> is_cone(static_cast<std::size_t>(mesh.nVertices()), 0);
  for (int c : cones) is_cone[c] = 1;
  for (int v = 0; v < mesh.nVertices(); ++v)
    if (degree[v] == 1 && !is_cone[v]) { EXPECT_TRUE(mesh.isBoundary(Vertex{v})) << "dangling at vertex " << v; }
}

int cut_edge_count(const CutGraph& cut) {
  int n = 0;
  for (char c : cut.is_cut.raw()) n += c;
  return n;
}

int cut_graph_vertex_count(const Mesh& mesh, const CutGraph& cut) {
  const VertexData<int> degree = cut_degree(mesh, cut);
  int n = 0;
  for (int d : degree.raw()) n += d > 0;
  return n;
}

TEST(CutGraph, DiskWithoutConesNeedsNoCut) {
  const Surface s = surface(grid_rectangle(6, 4, 3.0, 2.0));
  const CutGraph cut = cut_graph(s.mesh, s.lengths, {});
  EXPECT_EQ(cut_edge_count(cut), 0);
  expect_disk_through_cones(s.mesh, cut, {});
}

TEST(CutGraph, SingleConeOnDiskIsJoinedToTheBoundaryByAShortestPath) {
  const Surface s = surface(grid_rectangle(8, 8, 1.0, 1.0));
  const int cone = 4 * 9 + 3;   // grid point (3, 4): 3 steps from the left side
  const CutGraph cut = cut_graph(s.mesh, s.lengths, {cone});
  expect_disk_through_cones(s.mesh, cut, {cone});
  const VertexData<int> degree = cut_degree(s.mesh, cut);
  EXPECT_EQ(degree[cone], 1);
  int boundary_ends = 0;
  double length = 0;
  for (int v = 0; v < s.mesh.nVertices(); ++v) {
    if (v != cone && !s.mesh.isBoundary(Vertex{v})) { EXPECT_TRUE(degree[v] == 0 || degree[v] == 2); }
    if (s.mesh.isBoundary(Vertex{v})) boundary_ends += degree[v];
  }
  for (int e = 0; e < s.mesh.nEdges(); ++e) length += cut.is_cut[e] ? s.lengths[e] : 0.0;
  EXPECT_EQ(boundary_ends, 1);
  // The nearest boundary point is 3 grid steps of 1/8 away; a diagonal step is longer than a straight one.
  EXPECT_NEAR(length, 3.0 / 8.0, 1e-15);
}

TEST(CutGraph, ConesOnADiskAreAllOnTheCut) {
  const Surface s = surface(grid_rectangle(10, 7, 2.0, 1.4));
  const std::vector<int> cones{2 * 11 + 2, 3 * 11 + 7, 5 * 11 + 4};
  const CutGraph cut = cut_graph(s.mesh, s.lengths, cones);
  expect_disk_through_cones(s.mesh, cut, cones);
}

TEST(CutGraph, CubeWithEightConesIsCutAlongATreeThroughThem) {
  const TriangleArrays cube = cube_surface(5, false);
  const Surface s = surface(cube);
  std::vector<int> cones;
  for (int v = 0; v < cube.V.rows(); ++v)
    if (cube.V.row(v).cwiseAbs().minCoeff() == 1.0) cones.push_back(v);
  ASSERT_EQ(cones.size(), 8u);
  const CutGraph cut = cut_graph(s.mesh, s.lengths, cones);
  expect_disk_through_cones(s.mesh, cut, cones);
  EXPECT_EQ(cut_edge_count(cut), cut_graph_vertex_count(s.mesh, cut) - 1);   // a tree
}

TEST(CutGraph, SphereWithTwoConesIsCutAlongOnePath) {
  const Surface s = surface(cube_surface(4, true));
  const CutGraph cut = cut_graph(s.mesh, s.lengths, {0, 40});
  expect_disk_through_cones(s.mesh, cut, {0, 40});
  const VertexData<int> degree = cut_degree(s.mesh, cut);
  EXPECT_EQ(degree[0], 1);
  EXPECT_EQ(degree[40], 1);
  EXPECT_EQ(cut_edge_count(cut), cut_graph_vertex_count(s.mesh, cut) - 1);
}

TEST(CutGraph, SphereWithFewerThanTwoConesIsRefused) {
  const Surface s = surface(cube_surface(3, true));
  EXPECT_THROW(cut_graph(s.mesh, s.lengths, {}), InputError);
  EXPECT_THROW(cut_graph(s.mesh, s.lengths, {5, 5}), InputError);
}

TEST(CutGraph, TorusWithoutConesIsCutAlongTwoGenerators) {
  const Surface s = surface(torus(16, 9, 2.0, 0.7));
  const CutGraph cut = cut_graph(s.mesh, s.lengths, {});
  expect_disk_through_cones(s.mesh, cut, {});
  // Cycle rank 2g = 2 for a graph whose complement is a disk on a torus.
  EXPECT_EQ(cut_edge_count(cut) - cut_graph_vertex_count(s.mesh, cut) + 1, 2);
}

TEST(CutGraph, TorusWithConesKeepsGeneratorsAndConePaths) {
  const Surface s = surface(torus(16, 9, 2.0, 0.7));
  const std::vector<int> cones{3, 50, 101};
  const CutGraph cut = cut_graph(s.mesh, s.lengths, cones);
  expect_disk_through_cones(s.mesh, cut, cones);
  EXPECT_EQ(cut_edge_count(cut) - cut_graph_vertex_count(s.mesh, cut) + 1, 2);
}

TEST(CutGraph, PuncturedTorusIsCutIntoADiskThroughItsCones) {
  const TriangleArrays t = torus(12, 8, 2.0, 0.7);
  const Surface s = surface({t.V, t.F.bottomRows(t.F.rows() - 2)});   // one quad removed: a hole
  ASSERT_EQ(s.mesh.boundaryLoops().size(), 1u);
  const std::vector<int> cones{30, 61};
  const CutGraph cut = cut_graph(s.mesh, s.lengths, cones);
  expect_disk_through_cones(s.mesh, cut, cones);
  EXPECT_GT(cut_edge_count(cut), 0);   // the two handle generators run from the hole
}

TEST(CutGraph, AnnulusIsCutAlongAPathJoiningItsLoops) {
  // A square ring: the 7×7 grid with its middle cell removed.
  const TriangleArrays grid = grid_rectangle(7, 7, 1.0, 1.0);
  std::vector<int> kept;
  for (int f = 0; f < grid.F.rows(); ++f) {
    const Eigen::Vector3d c = (grid.V.row(grid.F(f, 0)) + grid.V.row(grid.F(f, 1)) + grid.V.row(grid.F(f, 2))) / 3;
    if (std::abs(c.x() - 0.5) > 0.5 / 7 || std::abs(c.y() - 0.5) > 0.5 / 7) kept.push_back(f);
  }
  Eigen::MatrixXi F(static_cast<int>(kept.size()), 3);
  for (std::size_t i = 0; i < kept.size(); ++i) F.row(static_cast<int>(i)) = grid.F.row(kept[i]);
  const Surface s = surface({grid.V, F});
  ASSERT_EQ(s.mesh.boundaryLoops().size(), 2u);
  const CutGraph cut = cut_graph(s.mesh, s.lengths, {});
  expect_disk_through_cones(s.mesh, cut, {});
  EXPECT_EQ(cut_edge_count(cut), 3);   // three grid steps separate the hole from the outer side
}

TEST(CutGraph, BadInputIsRefusedWithInputError) {
  Surface s = surface(grid_rectangle(3, 3, 1.0, 1.0));
  EXPECT_THROW(cut_graph(s.mesh, s.lengths, {16}), InputError);
  EXPECT_THROW(cut_graph(s.mesh, s.lengths, {-1}), InputError);
  EdgeData<double> short_lengths(3, 1.0);
  EXPECT_THROW(cut_graph(s.mesh, short_lengths, {}), InputError);
  s.lengths[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(cut_graph(s.mesh, s.lengths, {}), InputError);
}

/// k interior vertices far apart (farthest-point sampling by Euclidean distance from vertex 0's
/// nearest interior vertex).
std::vector<int> far_apart_interior_vertices(const Mesh& mesh, const Eigen::MatrixXd& V, int k) {
  std::vector<int> pool;
  for (int v = 0; v < mesh.nVertices(); ++v)
    if (!mesh.isBoundary(Vertex{v})) pool.push_back(v);
  return test::farthest_point_sample(V, pool, k);
}

TEST(CutGraph, EverySharedMeshIsCutIntoADiskThroughFarApartCones) {
  int meshes = 0;
  for (const std::string& name : test::shared_mesh_names()) {
    if (name == "cow_nonmanifold.obj") continue;   // refused by validation (its own test)
    SCOPED_TRACE(name);
    const ValidatedMesh valid = require_valid(read_mesh(test::shared_mesh(name)));
    const Surface s = surface({valid.V, valid.F});
    const std::vector<int> cones = far_apart_interior_vertices(s.mesh, valid.V, 5);
    const CutGraph cut = cut_graph(s.mesh, s.lengths, cones);
    expect_disk_through_cones(s.mesh, cut, cones);
    const Topology t = topology(s.mesh, valid.V);
    if (t.boundary_loop_sizes.empty()) {  // closed: the cut graph has cycle rank 2g
      EXPECT_EQ(cut_edge_count(cut) - cut_graph_vertex_count(s.mesh, cut) + 1, 2 * t.genus);
    }
    ++meshes;
  }
  EXPECT_GE(meshes, 13);
}

}  // namespace
}  // namespace rq
