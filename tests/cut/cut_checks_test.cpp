// Input checks of the cut and layout stages.
#include "ricciquad/cut/cut_graph.h"

#include <gtest/gtest.h>

#include <limits>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"

namespace rq {
namespace {

Mesh small_grid() {
  const TriangleArrays g = grid_rectangle(2, 2, 1.0, 1.0);
  return Mesh(static_cast<int>(g.V.rows()), g.F);
}

TEST(CutChecks, LengthsMustBeOnePositiveFiniteValuePerEdge) {
  const Mesh mesh = small_grid();
  EdgeData<double> lengths(static_cast<std::size_t>(mesh.nEdges()), 1.0);
  EXPECT_NO_THROW(require_edge_lengths(mesh, lengths, "test"));
  EXPECT_THROW(require_edge_lengths(mesh, EdgeData<double>(2, 1.0), "test"), InputError);
  lengths[3] = 0.0;
  EXPECT_THROW(require_edge_lengths(mesh, lengths, "test"), InputError);
  lengths[3] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(require_edge_lengths(mesh, lengths, "test"), InputError);
}

TEST(CutChecks, CutMustMatchTheMeshAndSpareTheBoundary) {
  const Mesh mesh = small_grid();
  CutGraph cut{EdgeData<char>(static_cast<std::size_t>(mesh.nEdges()), 0)};
  EXPECT_NO_THROW(require_cut_matches(mesh, cut));
  EXPECT_THROW(require_cut_matches(mesh, CutGraph{EdgeData<char>(1, 0)}), InputError);
  int boundary_edge = 0;
  while (!mesh.isBoundary(Edge{boundary_edge})) ++boundary_edge;
  cut.is_cut[boundary_edge] = 1;
  EXPECT_THROW(require_cut_matches(mesh, cut), InputError);
}

}  // namespace
}  // namespace rq
