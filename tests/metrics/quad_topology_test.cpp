#include "ricciquad/metrics/quad_topology.h"

#include <gtest/gtest.h>

#include "quad_fixtures.h"
#include "ricciquad/metrics/quad_generators.h"
#include "ricciquad/core/error.h"

namespace rq {
namespace {

TEST(QuadTopology, GridIsAConformingDisk) {
  const QuadArrays m = quad_grid(2, 2);
  const QuadTopology t = quad_topology(m.V, m.Q);
  EXPECT_EQ(t.vertices, 9);
  EXPECT_EQ(t.edges, 12);
  EXPECT_EQ(t.faces, 4);
  EXPECT_EQ(t.euler, 1);
  EXPECT_EQ(t.components, 1);
  EXPECT_EQ(t.boundary_loops, 1);
  EXPECT_TRUE(t.manifold);
  EXPECT_TRUE(t.conforming);
}

TEST(QuadTopology, TorusIsClosedWithEulerZero) {
  const QuadArrays m = quad_torus(16, 8, 2.0, 0.5);
  const QuadTopology t = quad_topology(m.V, m.Q);
  EXPECT_EQ(t.euler, 0);
  EXPECT_EQ(t.boundary_loops, 0);
  EXPECT_TRUE(t.conforming);
}

TEST(QuadTopology, GridWithAHoleHasTwoBoundaryLoops) {
  const QuadArrays full = quad_grid(3, 3);
  Eigen::MatrixXi Q(8, 4);
  for (int q = 0, r = 0; q < 9; ++q)
    if (q != 4) Q.row(r++) = full.Q.row(q);
  const QuadTopology t = quad_topology(full.V, Q);
  EXPECT_EQ(t.euler, 0);
  EXPECT_EQ(t.boundary_loops, 2);
  EXPECT_TRUE(t.conforming);
}

TEST(QuadTopology, TJunctionIsNotConforming) {
  // Two quads on the left meet one quad on the right; (1, 0.5) lies inside the right quad's edge.
  Eigen::MatrixXd V(8, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 0.5, 0, 0, 0.5, 0, 1, 1, 0, 0, 1, 0, 2, 0, 0, 2, 1, 0;
  Eigen::MatrixXi Q(3, 4);
  Q << 0, 1, 2, 3, 3, 2, 4, 5, 1, 6, 7, 4;
  const QuadTopology t = quad_topology(V, Q);
  EXPECT_EQ(t.t_junctions, 1);
  EXPECT_EQ(t.duplicated_vertices, 0);
  // Combinatorially the right quad touches the left ones only at the vertices (1,0) and (1,1).
  EXPECT_EQ(t.non_manifold_vertices, 2);
  EXPECT_FALSE(t.conforming);
}

TEST(QuadTopology, DuplicatedVerticesAreNotConforming) {
  // Two unit quads side by side whose shared edge has its two vertices stored twice.
  Eigen::MatrixXd V(8, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 1, 0, 0, 2, 0, 0, 2, 1, 0, 1, 1, 0;
  Eigen::MatrixXi Q(2, 4);
  Q << 0, 1, 2, 3, 4, 5, 6, 7;
  const QuadTopology t = quad_topology(V, Q);
  EXPECT_EQ(t.duplicated_vertices, 2);
  EXPECT_EQ(t.components, 2);
  EXPECT_TRUE(t.manifold);
  EXPECT_FALSE(t.conforming);
  // Apart by 1e-9 of the diagonal they are distinct vertices (the T-junction test sees them
  // neither: each lies at an endpoint's distance, not inside an edge).
  V(4, 0) += 1e-9;
  V(7, 0) += 1e-9;
  EXPECT_EQ(quad_topology(V, Q).duplicated_vertices, 0);
}

TEST(QuadTopology, FlippedQuadMakesInconsistentEdges) {
  QuadArrays m = quad_grid(2, 2);
  m.Q.row(0) = m.Q.row(0).reverse().eval();
  const QuadTopology t = quad_topology(m.V, m.Q);
  EXPECT_EQ(t.inconsistent_edges, 2);
  EXPECT_FALSE(t.manifold);
  EXPECT_FALSE(t.conforming);
}

TEST(QuadTopology, ThreeQuadsOnOneEdgeAreNonManifold) {
  QuadArrays m = quad_grid(1, 1);
  m.V.conservativeResize(8, 3);
  m.V.row(4) << 1, 0, 1;
  m.V.row(5) << 1, 1, 1;
  m.V.row(6) << 1, 0, -1;
  m.V.row(7) << 1, 1, -1;
  m.Q.conservativeResize(3, 4);
  m.Q.row(1) << 1, 4, 5, 3;   // the grid's right edge is 1 → 3
  m.Q.row(2) << 3, 7, 6, 1;
  const QuadTopology t = quad_topology(m.V, m.Q);
  EXPECT_EQ(t.non_manifold_edges, 1);
  EXPECT_FALSE(t.manifold);
}

TEST(QuadTopology, QuadsTouchingAtOneVertexArePinched) {
  Eigen::MatrixXd V(7, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 1, 0, 2, 2, 0, 1, 2, 0;
  Eigen::MatrixXi Q(2, 4);
  Q << 0, 1, 2, 3, 2, 4, 5, 6;
  const QuadTopology t = quad_topology(V, Q);
  EXPECT_EQ(t.non_manifold_vertices, 1);
  EXPECT_EQ(t.components, 1);
  EXPECT_FALSE(t.manifold);
}

TEST(QuadTopology, DegenerateQuadAndUnreferencedVertexAreCounted) {
  QuadArrays m = quad_grid(2, 1);
  m.V.conservativeResize(m.V.rows() + 1, 3);
  m.V.row(m.V.rows() - 1) << 5, 5, 5;
  m.Q(1, 2) = m.Q(1, 1);
  const QuadTopology t = quad_topology(m.V, m.Q);
  EXPECT_EQ(t.degenerate_quads, 1);
  EXPECT_EQ(t.unreferenced_vertices, 2);   // the extra vertex and the dropped corner of quad 1
  EXPECT_FALSE(t.manifold);
}

TEST(QuadTopology, MalformedInputThrowsInputError) {
  const QuadArrays m = quad_grid(2, 2);
  EXPECT_THROW(quad_topology(m.V, m.Q.leftCols(3)), InputError);
  Eigen::MatrixXi bad = m.Q;
  bad(0, 0) = -1;
  EXPECT_THROW(quad_topology(m.V, bad), InputError);
}

}  // namespace
}  // namespace rq
