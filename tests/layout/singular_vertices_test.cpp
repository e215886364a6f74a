// Singular vertices read off a metric: rectangle corners, cube corners, none on a flat torus.
#include "ricciquad/layout/layout.h"

#include <gtest/gtest.h>

#include "flat_meshes.h"
#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {
namespace {

std::vector<int> flagged(const VertexData<char>& s) {
  std::vector<int> out;
  for (int v = 0; v < static_cast<int>(s.size()); ++v)
    if (s[v]) out.push_back(v);
  return out;
}

TEST(SingularVertices, RectangleHasItsFourCorners) {
  const TriangleArrays g = grid_rectangle(4, 3, 2.0, 1.0);
  const Mesh mesh(static_cast<int>(g.V.rows()), g.F);
  EXPECT_EQ(flagged(singular_vertices(mesh, edge_lengths(mesh, g.V))), (std::vector<int>{0, 4, 15, 19}));
}

TEST(SingularVertices, CubeHasItsEightCorners) {
  const TriangleArrays cube = cube_surface(3, false);
  const Mesh mesh(static_cast<int>(cube.V.rows()), cube.F);
  const std::vector<int> s = flagged(singular_vertices(mesh, edge_lengths(mesh, cube.V)));
  ASSERT_EQ(s.size(), 8u);
  for (int v : s) EXPECT_EQ(cube.V.row(v).cwiseAbs().minCoeff(), 1.0);
}

TEST(SingularVertices, FlatTorusHasNone) {
  const test::FlatMesh m = test::flat_torus(5, 4, 1.0, 2.0, 0.5);
  EXPECT_TRUE(flagged(singular_vertices(m.mesh, m.lengths)).empty());
}

TEST(SingularVertices, FlagsMustMatchTheMesh) {
  const test::FlatMesh m = test::flat_torus(4, 4, 1.0, 1.0, 0.0);
  EXPECT_NO_THROW(require_vertex_flags(m.mesh, VertexData<char>(16, 0)));
  EXPECT_THROW(require_vertex_flags(m.mesh, VertexData<char>(15, 0)), InputError);
}

}  // namespace
}  // namespace rq
