// Cone refinement: input indices kept, manifold, χ unchanged, face counts reached.
#include "ricciquad/conformal/cone_refinement.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/mesh.h"
#include "ricciquad/mesh/topology.h"

namespace rq {
namespace {

int faces_at(const Mesh& m, int v) { return static_cast<int>(m.outgoingHalfedges(Vertex{v}).size()); }

/// Checks the properties of refine_around_cones on (g, cones) and returns the refined arrays.
TriangleArrays refine_and_check(const TriangleArrays& g, const std::vector<std::pair<int, double>>& cones) {
  const Mesh before(static_cast<int>(g.V.rows()), g.F);
  const TriangleArrays r = refine_around_cones(g.V, g.F, cones);
  EXPECT_GE(r.V.rows(), g.V.rows());
  EXPECT_EQ(r.V.topRows(g.V.rows()), g.V);   // input vertices keep their indices and positions
  const Mesh after(static_cast<int>(r.V.rows()), r.F);   // throws unless an oriented manifold
  const Topology tb = topology(before, g.V), ta = topology(after, r.V);
  EXPECT_EQ(ta.euler, tb.euler);
  EXPECT_EQ(ta.boundary_loop_sizes.size(), tb.boundary_loop_sizes.size());
  for (const auto& [v, target] : cones) EXPECT_GE(faces_at(after, v), faces_needed_at_cone(target)) << "cone " << v;
  return r;
}

TEST(ConeRefinement, FacesNeeded) {
  EXPECT_EQ(faces_needed_at_cone(2 * M_PI), 5);
  EXPECT_EQ(faces_needed_at_cone(3 * M_PI / 2), 4);
  EXPECT_EQ(faces_needed_at_cone(6 * M_PI), 13);
  EXPECT_EQ(faces_needed_at_cone(M_PI / 2), 2);
}

TEST(ConeRefinement, InteriorConeOfValenceTwelveOnATorus) {
  const TriangleArrays g = torus(12, 8, 2.0, 0.7);
  const TriangleArrays r = refine_and_check(g, {{0, 6 * M_PI}, {50, 3 * M_PI / 2}});
  const Mesh after(static_cast<int>(r.V.rows()), r.F);
  EXPECT_EQ(faces_at(after, 0), 24);   // 6 faces doubled twice: the first count ≥ 13
  // The link of a cone above 2π: each of its vertices gets ≥ 2 + faces_needed(π + 6π/24) faces.
  for (Halfedge h : after.outgoingHalfedges(Vertex{0}))
    EXPECT_GE(faces_at(after, after.head(h).idx), 2 + faces_needed_at_cone(M_PI + 6 * M_PI / 24));
}

TEST(ConeRefinement, BoundaryCornersAndNeighbouringCones) {
  const TriangleArrays g = grid_rectangle(4, 3, 4.0, 3.0);
  // Corner 0 has one face in the grid; 6 is a boundary vertex next to the interior vertex 1+5.
  refine_and_check(g, {{0, 3 * M_PI / 2}, {4, M_PI / 2}, {6, 5 * M_PI / 2}, {7, 4 * M_PI}});
}

TEST(ConeRefinement, NothingToDoKeepsTheMesh) {
  const TriangleArrays g = torus(10, 6, 2.0, 0.7);
  const TriangleArrays r = refine_and_check(g, {{3, 3 * M_PI / 2}, {20, 5 * M_PI / 2}});
  EXPECT_EQ(r.V, g.V);
  EXPECT_EQ(r.F, g.F);
}

TEST(ConeRefinement, BadConesAreInputErrors) {
  const TriangleArrays g = torus(6, 6, 2.0, 0.7);
  EXPECT_THROW(refine_around_cones(g.V, g.F, {{36, M_PI}}), InputError);
  EXPECT_THROW(refine_around_cones(g.V, g.F, {{-1, M_PI}}), InputError);
  EXPECT_THROW(refine_around_cones(g.V, g.F, {{0, 0.0}}), InputError);
}

TEST(SplitOppositeEdges, SplitsOncePerValidPairKeepingTopology) {
  const TriangleArrays g = torus(8, 6, 2.0, 0.7);
  const Mesh before(static_cast<int>(g.V.rows()), g.F);
  // Face 0's vertex 0, face 20's first vertex, and a pair whose face lacks the vertex (skipped).
  const TriangleArrays r = split_opposite_edges(g.V, g.F, {{0, g.F(0, 0)}, {20, g.F(20, 1)}, {30, -5}});
  EXPECT_EQ(r.V.rows(), g.V.rows() + 2);
  EXPECT_EQ(r.F.rows(), g.F.rows() + 4);
  EXPECT_EQ(r.V.topRows(g.V.rows()), g.V);
  const Mesh after(static_cast<int>(r.V.rows()), r.F);
  EXPECT_EQ(topology(after, r.V).euler, topology(before, g.V).euler);
  const Eigen::RowVector3d midpoint = 0.5 * (g.V.row(g.F(0, 1)) + g.V.row(g.F(0, 2)));
  EXPECT_EQ(r.V.row(g.V.rows()), midpoint);
}

}  // namespace
}  // namespace rq
