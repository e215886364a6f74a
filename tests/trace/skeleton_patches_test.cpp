// Tests of the patch traversal on hand-made skeleton graphs.
#include "ricciquad/trace/skeleton_patches.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hand_skeletons.h"

namespace rq {
namespace {

constexpr double Q = M_PI / 2;

SkeletonArc arc(ArcKind kind, int from, int to, double from_angle, double to_angle) {
  return test::skeleton_arc(kind, from, to, from_angle, to_angle);
}

Skeleton with_corners(int n, double total) {
  Skeleton s;
  for (int i = 0; i < n; ++i) {
    SkeletonNode node;
    node.kind = NodeKind::Corner;
    node.total_angle = total;
    s.nodes.push_back(node);
  }
  return s;
}

TEST(SkeletonPatches, SquareBoundaryIsOneRectangle) {
  Skeleton s = with_corners(4, Q);
  for (int i = 0; i < 4; ++i) s.arcs.push_back(arc(ArcKind::Boundary, i, (i + 1) % 4, 0, Q));
  skeleton_patches(s);
  ASSERT_EQ(s.patches.size(), 1u);
  EXPECT_TRUE(s.patches[0].rectangle);
  EXPECT_EQ(s.patches[0].corner_quarters, (std::vector<int>{1, 1, 1, 1}));
}

TEST(SkeletonPatches, RectangleSplitByOneSeparatrixGivesTwoRectangles) {
  // Corners 0..3, boundary hits 4 (bottom side) and 5 (top side), separatrix 4 → 5.
  Skeleton s = with_corners(4, Q);
  for (int i = 0; i < 2; ++i) {
    SkeletonNode hit;
    hit.kind = NodeKind::BoundaryHit;
    hit.total_angle = M_PI;
    s.nodes.push_back(hit);
  }
  s.arcs = {arc(ArcKind::Boundary, 0, 4, 0, M_PI), arc(ArcKind::Boundary, 4, 1, 0, Q),
            arc(ArcKind::Boundary, 1, 2, 0, Q),    arc(ArcKind::Boundary, 2, 5, 0, M_PI),
            arc(ArcKind::Boundary, 5, 3, 0, Q),    arc(ArcKind::Boundary, 3, 0, 0, Q),
            arc(ArcKind::Separatrix, 4, 5, Q, Q)};
  skeleton_patches(s);
  ASSERT_EQ(s.patches.size(), 2u);
  for (const SkeletonPatch& p : s.patches) {
    EXPECT_TRUE(p.rectangle);
    EXPECT_EQ(p.arcs.size(), 4u);
    ASSERT_EQ(p.sides.size(), 4u);
    for (const auto& side : p.sides) EXPECT_EQ(side.size(), 1u);
  }
}

TEST(SkeletonPatches, SideWithATJunctionHoldsTwoArcs) {
  // A rectangle whose top side is split by a T-junction node 4 (straight angle inside).
  Skeleton s = with_corners(4, Q);
  SkeletonNode t;
  t.kind = NodeKind::BoundaryHit;
  t.total_angle = M_PI;
  s.nodes.push_back(t);
  s.arcs = {arc(ArcKind::Boundary, 0, 1, 0, Q), arc(ArcKind::Boundary, 1, 2, 0, Q), arc(ArcKind::Boundary, 2, 4, 0, M_PI),
            arc(ArcKind::Boundary, 4, 3, 0, Q), arc(ArcKind::Boundary, 3, 0, 0, Q)};
  skeleton_patches(s);
  ASSERT_EQ(s.patches.size(), 1u);
  const SkeletonPatch& p = s.patches[0];
  EXPECT_TRUE(p.rectangle);
  ASSERT_EQ(p.sides.size(), 4u);
  std::vector<std::size_t> sizes;
  for (const auto& side : p.sides) sizes.push_back(side.size());
  std::sort(sizes.begin(), sizes.end());
  EXPECT_EQ(sizes, (std::vector<std::size_t>{1, 1, 1, 2}));
  EXPECT_TRUE(s.patches[0].corner_quarters[2] == 2);   // the dart into the T-junction: straight
}

TEST(SkeletonPatches, TriangleAndPentagonShapesAreNotRectangles) {
  Skeleton tri = with_corners(3, Q);
  for (int i = 0; i < 3; ++i) tri.arcs.push_back(arc(ArcKind::Boundary, i, (i + 1) % 3, 0, Q));
  skeleton_patches(tri);
  ASSERT_EQ(tri.patches.size(), 1u);
  EXPECT_FALSE(tri.patches[0].rectangle);
  EXPECT_TRUE(tri.patches[0].sides.empty());
  EXPECT_EQ(tri.patches[0].corners, 3);

  Skeleton concave = with_corners(6, Q);   // an L: five convex corners and one of 3π/2
  concave.nodes[3].total_angle = 3 * Q;
  for (int i = 0; i < 6; ++i)
    concave.arcs.push_back(arc(ArcKind::Boundary, i, (i + 1) % 6, 0, concave.nodes[static_cast<std::size_t>((i + 1) % 6)].total_angle));
  skeleton_patches(concave);
  ASSERT_EQ(concave.patches.size(), 1u);
  EXPECT_FALSE(concave.patches[0].rectangle);
  EXPECT_EQ(concave.patches[0].corner_quarters[2], 3);
}

}  // namespace
}  // namespace rq
