// Boundary chains: split at corners and where the cut meets the boundary.
#include "ricciquad/layout/layout.h"

#include <gtest/gtest.h>

#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {
namespace {

struct Grid {
  Mesh mesh;
  EdgeData<double> lengths;
};

Grid grid(int nx, int ny) {
  const TriangleArrays g = grid_rectangle(nx, ny, 1.0, 1.0);
  Mesh m(static_cast<int>(g.V.rows()), g.F);
  EdgeData<double> l = edge_lengths(m, g.V);
  return {std::move(m), std::move(l)};
}

void expect_consecutive_boundary_runs(const Mesh& mesh, const std::vector<BoundaryChain>& chains) {
  std::size_t total = 0;
  for (const BoundaryChain& c : chains) {
    total += c.halfedges.size();
    for (std::size_t i = 0; i + 1 < c.halfedges.size(); ++i) {
      EXPECT_TRUE(mesh.isBoundary(c.halfedges[i]));
      EXPECT_EQ(mesh.next(c.halfedges[i]), c.halfedges[i + 1]);
    }
  }
  EXPECT_EQ(total, static_cast<std::size_t>(mesh.nHalfedges() - mesh.nInteriorHalfedges()));
}

TEST(BoundaryChains, RectangleSplitsAtItsCorners) {
  const Grid g = grid(5, 3);
  const CutGraph cut = cut_graph(g.mesh, g.lengths, {});
  const std::vector<BoundaryChain> chains = boundary_chains(g.mesh, cut, singular_vertices(g.mesh, g.lengths));
  ASSERT_EQ(chains.size(), 4u);
  expect_consecutive_boundary_runs(g.mesh, chains);
  std::vector<std::size_t> sizes;
  for (const BoundaryChain& c : chains) {
    sizes.push_back(c.halfedges.size());
    EXPECT_FALSE(c.closed);
  }
  std::sort(sizes.begin(), sizes.end());
  EXPECT_EQ(sizes, (std::vector<std::size_t>{3, 3, 5, 5}));
}

TEST(BoundaryChains, LoopWithoutCornersIsOneClosedChain) {
  const Grid g = grid(4, 4);
  const CutGraph cut = cut_graph(g.mesh, g.lengths, {});
  const std::vector<BoundaryChain> chains =
      boundary_chains(g.mesh, cut, VertexData<char>(static_cast<std::size_t>(g.mesh.nVertices()), 0));
  ASSERT_EQ(chains.size(), 1u);
  EXPECT_TRUE(chains.front().closed);
  EXPECT_EQ(chains.front().halfedges.size(), 16u);
}

TEST(BoundaryChains, CutMeetingTheBoundarySplitsIt) {
  const Grid g = grid(6, 6);
  const CutGraph cut = cut_graph(g.mesh, g.lengths, {3 * 7 + 2});   // a slit to the left side
  const std::vector<BoundaryChain> chains =
      boundary_chains(g.mesh, cut, VertexData<char>(static_cast<std::size_t>(g.mesh.nVertices()), 0));
  ASSERT_EQ(chains.size(), 1u);   // one cut point: the loop opens into one chain
  EXPECT_FALSE(chains.front().closed);
  expect_consecutive_boundary_runs(g.mesh, chains);
  EXPECT_EQ(cut_degree(g.mesh, cut)[g.mesh.tail(chains.front().halfedges.front())], 1);
}

}  // namespace
}  // namespace rq
