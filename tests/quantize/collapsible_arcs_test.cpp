// Thin patches (a near-saddle connection) collapse: their short sides may take 0 segments.
#include <gtest/gtest.h>

#include "ricciquad/quantize/quantize.h"
#include "ricciquad/trace/skeleton.h"

namespace rq {
namespace {

/// One rectangle patch with sides of uv lengths long, thin, long, thin (arcs 0..3 around it,
/// node i at the start of arc i); `kinds` are the four nodes' kinds.
Skeleton thin_rectangle(double long_side, double thin_side, std::array<NodeKind, 4> kinds,
                        ArcKind arc_kind = ArcKind::Separatrix) {
  Skeleton s;
  for (NodeKind k : kinds) {
    SkeletonNode n;
    n.kind = k;
    s.nodes.push_back(n);
  }
  for (int i = 0; i < 4; ++i) {
    SkeletonArc a;
    a.kind = arc_kind;
    a.from = i;
    a.to = (i + 1) % 4;
    a.uv_length = i % 2 == 0 ? long_side : thin_side;
    s.arcs.push_back(a);
  }
  SkeletonPatch p;
  p.arcs = {0, 1, 2, 3};
  p.forward = {1, 1, 1, 1};
  p.corner_quarters = {1, 1, 1, 1};
  p.corners = 4;
  p.rectangle = true;
  p.sides = {{0}, {1}, {2}, {3}};
  s.patches.push_back(p);
  s.all_rectangles = true;
  return s;
}

constexpr std::array<NodeKind, 4> kTJunctions{NodeKind::TJunction, NodeKind::TJunction, NodeKind::TJunction,
                                              NodeKind::TJunction};

TEST(CollapsibleArcs, ThinSidesOfAThinPatchMayVanish) {
  const Skeleton s = thin_rectangle(3.0, 0.01, kTJunctions);
  EXPECT_EQ(collapsible_arcs(s, 1.0), (std::vector<char>{0, 1, 0, 1}));
  const Quantization q = quantize_skeleton(s, 1.0);
  EXPECT_EQ(q.segments, (std::vector<int>{3, 0, 3, 0}));
  EXPECT_EQ(q.collapsed_patches, 1);
  EXPECT_EQ(q.may_be_zero, (std::vector<char>{0, 1, 0, 1}));
}

TEST(CollapsibleArcs, NotWhenTheSidesAreNotThinOrTheOthersAreShortToo) {
  EXPECT_EQ(collapsible_arcs(thin_rectangle(3.0, 0.3, kTJunctions), 1.0), (std::vector<char>(4, 0)));
  EXPECT_EQ(collapsible_arcs(thin_rectangle(0.4, 0.01, kTJunctions), 1.0), (std::vector<char>(4, 0)));
  EXPECT_EQ(quantize_skeleton(thin_rectangle(3.0, 0.3, kTJunctions), 1.0).collapsed_patches, 0);
}

TEST(CollapsibleArcs, NeverJoinsTwoConesOrCollapsesABoundaryArc) {
  // Arc 1 runs from node 1 to node 2: both cones, so the patch keeps its row of quads.
  const Skeleton cones = thin_rectangle(3.0, 0.01, {NodeKind::TJunction, NodeKind::Cone, NodeKind::Cone, NodeKind::TJunction});
  EXPECT_EQ(collapsible_arcs(cones, 1.0), (std::vector<char>(4, 0)));
  EXPECT_EQ(quantize_skeleton(cones, 1.0).segments[1], 1);
  const Skeleton boundary = thin_rectangle(3.0, 0.01, kTJunctions, ArcKind::Boundary);
  EXPECT_EQ(collapsible_arcs(boundary, 1.0), (std::vector<char>(4, 0)));
}

TEST(CollapsibleArcs, NeverGluesAConeOntoTheBoundary) {
  // Long side 0 is a boundary run, long side 2 starts at a cone (node 2): collapsing would glue
  // the cone onto the boundary, a pinched vertex; with a T-junction there it may collapse.
  Skeleton s = thin_rectangle(3.0, 0.01, {NodeKind::BoundaryHit, NodeKind::BoundaryHit, NodeKind::Cone, NodeKind::TJunction});
  s.arcs[0].kind = ArcKind::Boundary;
  EXPECT_EQ(collapsible_arcs(s, 1.0), (std::vector<char>(4, 0)));
  s.nodes[2].kind = NodeKind::TJunction;
  EXPECT_EQ(collapsible_arcs(s, 1.0), (std::vector<char>{0, 1, 0, 1}));
  // Nor a short side from a cone to a boundary node.
  Skeleton corner = thin_rectangle(3.0, 0.01, {NodeKind::TJunction, NodeKind::Cone, NodeKind::Feature, NodeKind::TJunction});
  EXPECT_EQ(collapsible_arcs(corner, 1.0), (std::vector<char>(4, 0)));
  // Two boundary runs are never glued together either.
  s.arcs[2].kind = ArcKind::Boundary;
  EXPECT_EQ(collapsible_arcs(s, 1.0), (std::vector<char>(4, 0)));
}

}  // namespace
}  // namespace rq
