// Edge-connected components: one for a connected mesh, separate parts counted, vertex contact apart.
#include "ricciquad/mesh/face_components.h"

#include <gtest/gtest.h>

#include "ricciquad/mesh/generators.h"

namespace rq {
namespace {

TEST(FaceComponents, ConnectedMeshIsOneComponent) {
  const TriangleArrays t = torus(8, 5, 2.0, 0.5);
  const FaceComponents c = face_components(t.F, group_halfedges_by_edge(t.F, static_cast<int>(t.V.rows())));
  ASSERT_EQ(c.sizes.size(), 1u);
  EXPECT_EQ(c.sizes[0], t.F.rows());
}

TEST(FaceComponents, DisjointPartsAndVertexContactsAreSeparate) {
  const TriangleArrays g = grid_rectangle(2, 1, 1.0, 1.0);   // 6 vertices, 4 faces
  Eigen::MatrixXi F(7, 3);
  F.topRows(4) = g.F;
  F.row(4) << 0, 7, 6;    // touches the grid at vertex 0 only
  F.row(5) << 8, 9, 10;   // two triangles sharing an edge, apart from the rest
  F.row(6) << 8, 10, 11;
  const FaceComponents c = face_components(F, group_halfedges_by_edge(F, 12));
  ASSERT_EQ(c.sizes, (std::vector<int>{4, 1, 2}));
  EXPECT_EQ(c.component[4], 1);
  EXPECT_EQ(c.component[5], c.component[6]);
}

}  // namespace
}  // namespace rq
