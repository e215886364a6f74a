// Halfedge grouping: every halfedge in exactly one group, groups are undirected edges, E of a grid.
#include "ricciquad/mesh/edge_groups.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "ricciquad/mesh/generators.h"

namespace rq {
namespace {

TEST(EdgeGroups, GridHasItsEdgeCountAndEveryHalfedgeOnce) {
  const TriangleArrays g = grid_rectangle(4, 3, 1.0, 1.0);
  const EdgeGroups groups = group_halfedges_by_edge(g.F, static_cast<int>(g.V.rows()));
  // Grid with nx×ny squares: nx(ny+1) + ny(nx+1) axis edges + nx·ny diagonals.
  EXPECT_EQ(groups.size(), 4 * 4 + 3 * 5 + 12);
  std::vector<int> seen = groups.halfedges;
  std::sort(seen.begin(), seen.end());
  for (int h = 0; h < static_cast<int>(seen.size()); ++h) EXPECT_EQ(seen[h], h);
  int boundary = 0;
  for (int g2 = 0; g2 < groups.size(); ++g2) {
    ASSERT_GE(groups.count(g2), 1);
    ASSERT_LE(groups.count(g2), 2);
    const int h0 = groups.halfedge(g2, 0);
    const int lo = std::min(halfedge_tail(g.F, h0), halfedge_head(g.F, h0));
    const int hi = std::max(halfedge_tail(g.F, h0), halfedge_head(g.F, h0));
    for (int i = 1; i < groups.count(g2); ++i) {
      const int h = groups.halfedge(g2, i);
      EXPECT_EQ(std::min(halfedge_tail(g.F, h), halfedge_head(g.F, h)), lo);
      EXPECT_EQ(std::max(halfedge_tail(g.F, h), halfedge_head(g.F, h)), hi);
    }
    if (groups.count(g2) == 1) ++boundary;
  }
  EXPECT_EQ(boundary, 2 * (4 + 3));
}

TEST(EdgeGroups, ThreeFacesOnOneEdgeFormOneGroup) {
  Eigen::MatrixXi F(3, 3);
  F << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  const EdgeGroups groups = group_halfedges_by_edge(F, 5);
  int triple = 0;
  for (int g = 0; g < groups.size(); ++g)
    if (groups.count(g) == 3) {
      ++triple;
      EXPECT_EQ(std::min(halfedge_tail(F, groups.halfedge(g, 0)), halfedge_head(F, groups.halfedge(g, 0))), 0);
    }
  EXPECT_EQ(triple, 1);
  EXPECT_EQ(groups.size(), 7);
}

}  // namespace
}  // namespace rq
