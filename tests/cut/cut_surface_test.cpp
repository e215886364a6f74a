// Cut-surface vertices, cut degrees and Euler characteristic on hand-made cuts.
#include "ricciquad/cut/cut_graph.h"

#include <gtest/gtest.h>

#include "ricciquad/mesh/generators.h"

namespace rq {
namespace {

Mesh grid_mesh(int n) {
  const TriangleArrays g = grid_rectangle(n, n, 1.0, 1.0);
  return Mesh(static_cast<int>(g.V.rows()), g.F);
}

/// Index of the edge between vertices a and b.
int edge_between(const Mesh& mesh, int a, int b) {
  for (Halfedge h : mesh.outgoingHalfedges(Vertex{a}))
    if (mesh.head(h).idx == b) return mesh.edge(h).idx;
  for (Halfedge h : mesh.outgoingHalfedges(Vertex{b}))
    if (mesh.head(h).idx == a) return mesh.edge(h).idx;
  return -1;
}

TEST(CutSurface, EmptyCutKeepsEveryVertex) {
  const Mesh mesh = grid_mesh(4);
  const CutGraph cut{EdgeData<char>(static_cast<std::size_t>(mesh.nEdges()), 0)};
  const CutVertices cv = cut_vertices(mesh, cut);
  EXPECT_EQ(cv.count, mesh.nVertices());
  for (int c = 0; c < mesh.nCorners(); ++c) EXPECT_EQ(cv.id[c], cv.id[mesh.corner(mesh.halfedge(mesh.vertex(Corner{c})))]);
  EXPECT_EQ(cut_surface_euler(mesh, cut), 1);
}

TEST(CutSurface, SlitFromTheBoundaryDoublesAllButItsTip) {
  const Mesh mesh = grid_mesh(4);   // vertex (i, j) has index 5j + i
  CutGraph cut{EdgeData<char>(static_cast<std::size_t>(mesh.nEdges()), 0)};
  cut.is_cut[edge_between(mesh, 2, 7)] = 1;    // (2,0)–(2,1), from the boundary
  cut.is_cut[edge_between(mesh, 7, 12)] = 1;   // (2,1)–(2,2), tip at the centre
  const VertexData<int> degree = cut_degree(mesh, cut);
  EXPECT_EQ(degree[2], 1);
  EXPECT_EQ(degree[7], 2);
  EXPECT_EQ(degree[12], 1);
  const CutVertices cv = cut_vertices(mesh, cut);
  EXPECT_EQ(cv.count, mesh.nVertices() + 2);
  EXPECT_EQ(cut_surface_euler(mesh, cut), 1);
  // The corners of vertex 7 fall into two groups, left and right of the slit.
  std::vector<int> ids;
  for (Halfedge h : mesh.outgoingHalfedges(Vertex{7})) ids.push_back(cv.id[mesh.corner(h)]);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  EXPECT_EQ(ids.size(), 2u);
}

TEST(CutSurface, CutAcrossTheDiskDisconnectsIt) {
  const Mesh mesh = grid_mesh(2);   // vertex (i, j) has index 3j + i
  CutGraph cut{EdgeData<char>(static_cast<std::size_t>(mesh.nEdges()), 0)};
  cut.is_cut[edge_between(mesh, 1, 4)] = 1;
  cut.is_cut[edge_between(mesh, 4, 7)] = 1;
  EXPECT_EQ(cut_surface_euler(mesh, cut), 2);   // two disks
}

TEST(CutSurface, UncutTorusHasEulerCharacteristicZero) {
  const TriangleArrays t = torus(8, 5, 2.0, 0.5);
  const Mesh mesh(static_cast<int>(t.V.rows()), t.F);
  const CutGraph cut{EdgeData<char>(static_cast<std::size_t>(mesh.nEdges()), 0)};
  EXPECT_EQ(cut_surface_euler(mesh, cut), 0);
}

}  // namespace
}  // namespace rq
