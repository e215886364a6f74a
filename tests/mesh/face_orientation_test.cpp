// Orientation propagation: consistent input untouched, flipped faces found, majority kept, Möbius.
#include "ricciquad/mesh/face_orientation.h"

#include <gtest/gtest.h>

#include <numeric>

#include "ricciquad/mesh/generators.h"

namespace rq {
namespace {

int flips(const FaceOrientation& o) { return std::accumulate(o.flip.begin(), o.flip.end(), 0); }

void reverse(Eigen::MatrixXi& F, int t) { std::swap(F(t, 1), F(t, 2)); }

TEST(FaceOrientation, ConsistentTorusNeedsNoFlip) {
  const TriangleArrays t = torus(10, 6, 2.0, 0.5);
  const FaceOrientation o = orient_faces(t.F, group_halfedges_by_edge(t.F, static_cast<int>(t.V.rows())));
  EXPECT_EQ(flips(o), 0);
  EXPECT_TRUE(o.conflict_halfedges.empty());
}

TEST(FaceOrientation, FindsTheFlippedFacesAndKeepsTheMajority) {
  TriangleArrays g = grid_rectangle(4, 4, 1.0, 1.0);
  reverse(g.F, 3);
  reverse(g.F, 20);
  const FaceOrientation o = orient_faces(g.F, group_halfedges_by_edge(g.F, static_cast<int>(g.V.rows())));
  EXPECT_EQ(flips(o), 2);
  EXPECT_TRUE(o.flip[3]);
  EXPECT_TRUE(o.flip[20]);
  // Reversing every face but one: the single unreversed face is now the odd one out.
  TriangleArrays h = grid_rectangle(4, 4, 1.0, 1.0);
  for (int t = 1; t < h.F.rows(); ++t) reverse(h.F, t);
  const FaceOrientation o2 = orient_faces(h.F, group_halfedges_by_edge(h.F, static_cast<int>(h.V.rows())));
  EXPECT_EQ(flips(o2), 1);
  EXPECT_TRUE(o2.flip[0]);
}

TEST(FaceOrientation, MoebiusStripHasAConflict) {
  // A strip of n quads (two triangles each) whose last quad is glued back with a half twist.
  const int n = 6;
  Eigen::MatrixXi F(2 * n, 3);
  for (int i = 0; i < n; ++i) {
    const int a = i, b = n + i;   // top and bottom vertex of column i
    int c = (i + 1) % n, d = n + (i + 1) % n;
    if (i == n - 1) std::swap(c, d);
    F.row(2 * i) << a, b, d;
    F.row(2 * i + 1) << a, d, c;
  }
  const FaceOrientation o = orient_faces(F, group_halfedges_by_edge(F, 2 * n));
  EXPECT_EQ(o.conflict_halfedges.size(), 1u);
}

}  // namespace
}  // namespace rq
