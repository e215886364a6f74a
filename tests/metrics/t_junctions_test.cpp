#include "ricciquad/metrics/t_junctions.h"

#include <gtest/gtest.h>

#include "quad_fixtures.h"
#include "ricciquad/metrics/quad_generators.h"
#include "ricciquad/mesh/generators.h"

namespace rq {
namespace {

// A unit quad and a triangle whose corner `tip` sits at (1, y, 0) against the quad's right edge.
void quad_and_triangle(double x, double y, Eigen::MatrixXd& V, Eigen::MatrixXi& F) {
  V.resize(7, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, x, y, 0, 2, 0, 0, 2, 1, 0;
  F.resize(2, 4);
  F << 0, 1, 2, 3, 4, 5, 6, 6;   // the second row is the triangle 4 5 6 as a polygon with a repeated corner
}

TEST(TJunctions, VertexInsideAnotherEdgeIsFound) {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  quad_and_triangle(1.0, 0.25, V, F);
  EXPECT_EQ(t_junction_vertices(V, F, 1e-12), std::vector<int>{4});
}

TEST(TJunctions, VertexNearButOffTheEdgeIsNot) {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  quad_and_triangle(1.0 + 1e-6, 0.25, V, F);
  EXPECT_TRUE(t_junction_vertices(V, F, 1e-12).empty());
  quad_and_triangle(1.0, 1.5, V, F);   // on the edge's line, beyond its endpoint
  EXPECT_TRUE(t_junction_vertices(V, F, 1e-12).empty());
  quad_and_triangle(1.0, 1.0, V, F);   // at the endpoint: a duplicated vertex, not a T-junction
  EXPECT_TRUE(t_junction_vertices(V, F, 1e-12).empty());
}

TEST(TJunctions, ConformingMeshesHaveNone) {
  const QuadArrays grid = quad_grid(40, 30, 4.0, 3.0);
  EXPECT_TRUE(t_junction_vertices(grid.V, grid.Q, 1e-12).empty());
  const TriangleArrays sphere = cube_surface(12, true);
  EXPECT_TRUE(t_junction_vertices(sphere.V, sphere.F, 1e-12).empty());
}

TEST(TJunctions, EveryMidpointOfARefinedHalfIsFound) {
  // A 4×4 grid whose left half is refined to 4×8 rows without refining the right half: the
  // left half's new vertices on the middle column lie inside the right half's edges.
  const QuadArrays fine = quad_grid(4, 8, 1.0, 2.0);     // x in [0,1]
  QuadArrays coarse = quad_grid(2, 4, 1.0, 2.0);         // shifted to x in [1,2]
  coarse.V.col(0).array() += 1.0;
  Eigen::MatrixXd V(fine.V.rows() + coarse.V.rows(), 3);
  V << fine.V, coarse.V;
  Eigen::MatrixXi Q(fine.Q.rows() + coarse.Q.rows(), 4);
  Q << fine.Q, (coarse.Q.array() + static_cast<int>(fine.V.rows())).matrix();
  const std::vector<int> found = t_junction_vertices(V, Q, 1e-12);
  // Fine vertices at x = 1 with odd row j (y = j/4) lie inside coarse edges; even rows coincide
  // with coarse vertices (duplicates, not T-junctions); coarse vertices never lie inside fine edges.
  std::vector<int> expected;
  for (int j = 1; j < 8; j += 2) expected.push_back(j * 5 + 4);
  EXPECT_EQ(found, expected);
}

}  // namespace
}  // namespace rq
