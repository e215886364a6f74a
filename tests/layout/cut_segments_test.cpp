// Cut segments: they partition the cut, run between nodes, and walk consistently.
#include "ricciquad/layout/layout.h"

#include <gtest/gtest.h>

#include "flat_meshes.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {
namespace {

void expect_segments_partition_the_cut(const Mesh& mesh, const CutGraph& cut, const VertexData<char>& singular) {
  const std::vector<CutSegment> segments = cut_segments(mesh, cut, singular);
  const VertexData<int> degree = cut_degree(mesh, cut);
  EdgeData<int> covered(static_cast<std::size_t>(mesh.nEdges()), 0);
  for (const CutSegment& s : segments) {
    ASSERT_FALSE(s.halfedges.empty());
    for (std::size_t i = 0; i < s.halfedges.size(); ++i) {
      ++covered[mesh.edge(s.halfedges[i])];
      EXPECT_FALSE(mesh.isBoundary(s.halfedges[i]));
      if (i + 1 == s.halfedges.size()) break;
      const Vertex w = mesh.head(s.halfedges[i]);
      EXPECT_EQ(w, mesh.tail(s.halfedges[i + 1]));
      // An inner vertex of a segment is a regular, interior vertex of cut degree 2.
      EXPECT_EQ(degree[w], 2);
      EXPECT_FALSE(singular[w]);
      EXPECT_FALSE(mesh.isBoundary(w));
    }
  }
  for (int e = 0; e < mesh.nEdges(); ++e) EXPECT_EQ(covered[e], cut.is_cut[e] ? 1 : 0) << "edge " << e;
}

TEST(CutSegments, CubeCutSplitsAtItsCorners) {
  const TriangleArrays cube = cube_surface(5, false);
  const Mesh mesh(static_cast<int>(cube.V.rows()), cube.F);
  const EdgeData<double> lengths = edge_lengths(mesh, cube.V);
  const VertexData<char> singular = singular_vertices(mesh, lengths);
  std::vector<int> cones;
  for (int v = 0; v < mesh.nVertices(); ++v)
    if (singular[v]) cones.push_back(v);
  const CutGraph cut = cut_graph(mesh, lengths, cones);
  expect_segments_partition_the_cut(mesh, cut, singular);
  // A tree through 8 cones has at least 7 segments.
  EXPECT_GE(cut_segments(mesh, cut, singular).size(), 7u);
}

TEST(CutSegments, TorusGeneratorsAndGridSlit) {
  const test::FlatMesh t = test::flat_torus(8, 6, 1.0, 1.0, 0.2);
  expect_segments_partition_the_cut(t.mesh, cut_graph(t.mesh, t.lengths, {}),
                                    VertexData<char>(static_cast<std::size_t>(t.mesh.nVertices()), 0));
  const TriangleArrays g = grid_rectangle(6, 6, 1.0, 1.0);
  const Mesh mesh(static_cast<int>(g.V.rows()), g.F);
  const EdgeData<double> lengths = edge_lengths(mesh, g.V);
  const CutGraph slit = cut_graph(mesh, lengths, {3 * 7 + 3});
  VertexData<char> singular(static_cast<std::size_t>(mesh.nVertices()), 0);
  singular[3 * 7 + 3] = 1;
  expect_segments_partition_the_cut(mesh, slit, singular);
  const std::vector<CutSegment> segments = cut_segments(mesh, slit, singular);
  ASSERT_EQ(segments.size(), 1u);
  EXPECT_EQ(segments.front().halfedges.size(), 3u);
}

TEST(CutSegments, CycleWithoutNodesIsOneClosedSegment) {
  const test::FlatMesh t = test::flat_torus(6, 5, 1.0, 1.0, 0.0);
  // One horizontal lattice circle j = 2: vertices 12..17.
  CutGraph cut{EdgeData<char>(static_cast<std::size_t>(t.mesh.nEdges()), 0)};
  for (int i = 0; i < 6; ++i)
    for (Halfedge h : t.mesh.outgoingHalfedges(Vertex{12 + i}))
      if (t.mesh.head(h).idx == 12 + (i + 1) % 6) cut.is_cut[t.mesh.edge(h)] = 1;
  const std::vector<CutSegment> segments =
      cut_segments(t.mesh, cut, VertexData<char>(static_cast<std::size_t>(t.mesh.nVertices()), 0));
  ASSERT_EQ(segments.size(), 1u);
  EXPECT_TRUE(segments.front().closed);
  EXPECT_EQ(segments.front().halfedges.size(), 6u);
  EXPECT_EQ(t.mesh.head(segments.front().halfedges.back()), t.mesh.tail(segments.front().halfedges.front()));
}

}  // namespace
}  // namespace rq
