// Halfedge structure: twin/next/prev consistency, boundary loops, topology of analytic meshes.
#include "ricciquad/mesh/mesh.h"

#include <gtest/gtest.h>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/topology.h"

namespace rq {
namespace {

void expect_consistent(const Mesh& m) {
  for (int i = 0; i < m.nHalfedges(); ++i) {
    const Halfedge h{i};
    EXPECT_EQ(m.twin(m.twin(h)), h);
    EXPECT_NE(m.twin(h), h);
    EXPECT_EQ(m.prev(m.next(h)), h);
    EXPECT_EQ(m.next(m.prev(h)), h);
    EXPECT_EQ(m.edge(h).idx, m.edge(m.twin(h)).idx);
    EXPECT_EQ(m.head(h), m.tail(m.twin(h)));
    EXPECT_FALSE(m.isBoundary(h) && m.isBoundary(m.twin(h)));
    if (!m.isBoundary(h)) {
      EXPECT_EQ(m.face(m.next(h)).idx, m.face(h).idx);
      EXPECT_EQ(m.next(m.next(m.next(h))), h);
    }
  }
  for (int v = 0; v < m.nVertices(); ++v) EXPECT_EQ(m.tail(m.halfedge(Vertex{v})).idx, v);
  // Every boundary loop closes, and loops partition the boundary halfedges.
  int boundary = 0;
  for (std::size_t i = 0; i < m.boundaryLoops().size(); ++i) {
    for (Halfedge h : m.boundaryLoop(static_cast<int>(i))) {
      EXPECT_TRUE(m.isBoundary(h));
      ++boundary;
    }
  }
  EXPECT_EQ(boundary, m.nHalfedges() - m.nInteriorHalfedges());
}

TEST(Mesh, GridHasOneClosedBoundaryLoop) {
  const TriangleArrays g = grid_rectangle(5, 3, 5.0, 3.0);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  expect_consistent(m);
  const Topology t = topology(m, g.V);
  EXPECT_EQ(t.euler, 1);
  EXPECT_EQ(t.genus, 0);
  ASSERT_EQ(t.boundary_loop_sizes.size(), 1u);
  EXPECT_EQ(t.boundary_loop_sizes[0], 16);
  EXPECT_NEAR(t.boundary_loop_lengths[0], 16.0, 1e-12);
}

TEST(Mesh, VertexFanCoversEveryIncidentFace) {
  const TriangleArrays g = grid_rectangle(4, 4, 1.0, 1.0);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  std::vector<int> count(m.nVertices(), 0);
  for (int f = 0; f < m.nFaces(); ++f)
    for (int k = 0; k < 3; ++k) ++count[m.vertex(Face{f}, k).idx];
  for (int v = 0; v < m.nVertices(); ++v) {
    EXPECT_EQ(static_cast<int>(m.outgoingHalfedges(Vertex{v}).size()), count[v]);
    if (m.isBoundary(Vertex{v})) {
      EXPECT_EQ(m.degree(Vertex{v}), count[v] + 1);
    } else {
      EXPECT_EQ(m.degree(Vertex{v}), count[v]);
    }
  }
}

TEST(Mesh, ClosedSurfacesHaveTheirEulerCharacteristic) {
  const TriangleArrays c = cube_surface(3, true);
  const Mesh mc(static_cast<int>(c.V.rows()), c.F);
  expect_consistent(mc);
  EXPECT_EQ(topology(mc, c.V).euler, 2);
  EXPECT_TRUE(mc.boundaryLoops().empty());
  const TriangleArrays t = torus(12, 8, 2.0, 0.5);
  const Mesh mt(static_cast<int>(t.V.rows()), t.F);
  expect_consistent(mt);
  const Topology tt = topology(mt, t.V);
  EXPECT_EQ(tt.euler, 0);
  EXPECT_EQ(tt.genus, 1);
}

TEST(Mesh, FacesRoundTrip) {
  const TriangleArrays g = grid_rectangle(3, 2, 1.0, 1.0);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  EXPECT_EQ(m.faces(), g.F);
}

TEST(Mesh, RejectsNonManifoldEdge) {
  Eigen::MatrixXi F(3, 3);
  F << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  EXPECT_THROW(Mesh(5, F), InputError);
}

TEST(Mesh, RejectsInconsistentOrientation) {
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 0, 1, 3;
  EXPECT_THROW(Mesh(4, F), InputError);
}

TEST(Mesh, RejectsBowTieVertex) {
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 0, 3, 4;
  try {
    Mesh(5, F);
    FAIL() << "bow-tie accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 0"), std::string::npos) << e.what();
  }
}

}  // namespace
/// Faces around every vertex are one fan, and a boundary vertex's halfedge starts it.
void expect_fans(const Mesh& m) {
  int corners = 0;
  for (int v = 0; v < m.nVertices(); ++v) {
    const Vertex x{v};
    if (m.isBoundary(x)) {
      EXPECT_TRUE(m.isBoundary(m.twin(m.halfedge(x))));
    }
    corners += static_cast<int>(m.outgoingHalfedges(x).size());
  }
  EXPECT_EQ(corners, m.nCorners());
}

TEST(Mesh, FlipTurnsTheDiagonalOfTwoTriangles) {
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2,   // i = 0, j = 1, k = 2
      1, 0, 3;    // l = 3
  Mesh m(4, F);
  Edge diagonal{-1};
  for (int e = 0; e < m.nEdges(); ++e)
    if (!m.isBoundary(Edge{e})) diagonal = Edge{e};
  const int slot = m.halfedge(diagonal).idx;
  ASSERT_TRUE(m.flip(diagonal));
  expect_consistent(m);
  expect_fans(m);
  EXPECT_EQ(m.halfedge(diagonal).idx, slot);
  EXPECT_EQ(m.tail(m.halfedge(diagonal)).idx, 2);   // now k → l
  EXPECT_EQ(m.head(m.halfedge(diagonal)).idx, 3);
  Eigen::MatrixXi expected(2, 3);
  expected << 2, 3, 1,   // (k, l, j)
      3, 2, 0;           // (l, k, i)
  EXPECT_EQ(m.faces(), expected);
  EXPECT_EQ(m.boundaryLoops().size(), 1u);
  EXPECT_TRUE(m.flip(diagonal));   // and back
  expect_consistent(m);
  EXPECT_FALSE(m.flip(m.edge(m.twin(m.boundaryLoops()[0]))));   // a boundary edge does not flip
}

TEST(Mesh, ManyFlipsKeepTheHalfedgeStructure) {
  const TriangleArrays g = grid_rectangle(6, 5, 1.0, 1.0);
  Mesh m(static_cast<int>(g.V.rows()), g.F);
  const Topology before = topology(m, g.V);
  int flipped = 0;
  for (int round = 0; round < 3; ++round)
    for (int e = 0; e < m.nEdges(); e += 3) flipped += m.flip(Edge{e}) ? 1 : 0;
  EXPECT_GT(flipped, 20);
  expect_consistent(m);
  expect_fans(m);
  const Topology after = topology(m, g.V);
  EXPECT_EQ(after.euler, before.euler);
  EXPECT_EQ(after.boundary_loop_sizes, before.boundary_loop_sizes);
}

TEST(Mesh, FlipsOnACoarseClosedMeshKeepTheStructure) {
  // The 12-triangle cube has vertices of degree 3: repeated flips reach faces sharing two edges
  // and degree-2 vertices, where a flip would make a loop edge and is refused, changing nothing.
  const TriangleArrays g = cube_surface(1, false);
  Mesh m(static_cast<int>(g.V.rows()), g.F);
  for (int round = 0; round < 4; ++round)
    for (int e = 0; e < m.nEdges(); ++e) {
      const Eigen::MatrixXi before = m.faces();
      if (!m.flip(Edge{e})) {
        EXPECT_EQ(m.faces(), before);
      }
      expect_consistent(m);
      expect_fans(m);
    }
  EXPECT_EQ(topology(m, g.V).euler, 2);
}

}  // namespace rq
