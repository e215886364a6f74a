// merge_near_nodes on hand-built skeletons: contraction carries directions into the kept
// node's frame, an arc running along a shorter one from its start is shortened to start at the
// shorter's end, duplicated separatrices collapse into one critical arc, and nothing that the
// rule excludes (two cones, a boundary node with an interior one, a long arc) is merged.
#include "ricciquad/trace/merge_near_nodes.h"

#include <gtest/gtest.h>

#include <cmath>

#include "hand_skeletons.h"
#include "ricciquad/trace/polyline_pieces.h"

namespace rq {
namespace {

int add_node(Skeleton& s, NodeKind kind, double total) {
  SkeletonNode n;
  n.kind = kind;
  n.total_angle = total;
  s.nodes.push_back(n);
  return static_cast<int>(s.nodes.size()) - 1;
}

int add_arc(Skeleton& s, int from, double from_angle, int to, double to_angle, double length,
            ArcKind kind = ArcKind::Separatrix) {
  s.arcs.push_back(test::skeleton_arc(kind, from, to, from_angle, to_angle, length));
  s.arcs.back().points.resize(2);
  return static_cast<int>(s.arcs.size()) - 1;
}

CornerData<Eigen::Vector2d> corner_uv(const std::vector<Eigen::Vector2d>& corners) {
  CornerData<Eigen::Vector2d> uv(corners.size(), Eigen::Vector2d::Zero());
  uv.raw() = corners;
  return uv;
}

/// The unit square as two triangles (0,1,2) and (0,2,3), its uv the positions.
struct UnitSquare {
  Eigen::MatrixXi F = (Eigen::MatrixXi(2, 3) << 0, 1, 2, 0, 2, 3).finished();
  Mesh mesh{4, F};
  std::vector<Eigen::Vector2d> corners{{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
  CornerData<Eigen::Vector2d> uv = corner_uv(corners);
  /// The surface point at (x, y) in face f.
  SurfacePoint at(int f, double x, double y) const {
    const Eigen::Vector2d a = corners[3 * f], b = corners[3 * f + 1], c = corners[3 * f + 2];
    return face_point(f, face_vertex_indices(mesh, f), barycentric(a, b, c, Eigen::Vector2d(x, y)));
  }
};

/// merge_near_nodes for skeletons whose polylines are never cut (no arc runs along a shorter
/// one to a node a trail passes), on the unit square's map.
NodeMerges merge(Skeleton& s, double distance) {
  static const UnitSquare square;
  return merge_near_nodes(s, distance, square.mesh, square.uv);
}

TEST(MergeNearNodes, ATJunctionBesideAConeBecomesTheCone) {
  // Cone K (angle 5π/2); its prong at direction 1.0 stops after 1e-9 at a T-junction R, whose
  // trail continues to X; a separatrix from Y arrives at R from R's side at +π/2.
  Skeleton s;
  const int K = add_node(s, NodeKind::Cone, 2.5 * M_PI);
  const int R = add_node(s, NodeKind::TJunction, 2 * M_PI);
  const int X = add_node(s, NodeKind::BoundaryHit, M_PI);
  const int Y = add_node(s, NodeKind::Cone, 1.5 * M_PI);
  add_arc(s, K, 1.0, R, M_PI, 1e-9);              // back direction at R points at K: π
  add_arc(s, R, 0.0, X, M_PI / 2, 5.0);           // straight on
  add_arc(s, Y, 0.3, R, M_PI / 2, 7.0);           // from R's +π/2 side
  const NodeMerges m = merge(s, 1e-6);
  EXPECT_EQ(m.contracted_arcs, 1);
  EXPECT_EQ(m.duplicate_arcs, 0);
  ASSERT_EQ(s.nodes.size(), 3u);
  ASSERT_EQ(s.arcs.size(), 2u);
  // Node indices after renumbering: K 0, X 1, Y 2.
  EXPECT_EQ(s.arcs[0].from, 0);
  EXPECT_NEAR(s.arcs[0].from_angle, 1.0, 1e-12);   // the trail goes on in the prong's direction
  EXPECT_EQ(s.arcs[0].to, 1);
  EXPECT_EQ(s.arcs[1].to, 0);
  EXPECT_NEAR(s.arcs[1].to_angle, 1.0 + M_PI / 2, 1e-12);   // a quarter turn from it, on the same side
  EXPECT_EQ(s.nodes[0].degree, 2);
  EXPECT_EQ(s.nodes[0].kind, NodeKind::Cone);
  (void)K, (void)R, (void)X, (void)Y;
}

TEST(MergeNearNodes, TwoPronsOnOneLineBecomeOneCriticalArc) {
  // Cones A (5π/2) and B (3π/2) on one horizontal line that the discrete map misses by 1e-10:
  // A's prong (direction 0.5) passes B and stops on B's prong β1 = 2 at S, from S's +π/2 side;
  // B's prong β1 + π/2 passes A and stops on A's prong 0.5 − π/2 at T, likewise. Both trails
  // go on to the boundary (X, Y). Merged: A's arc arrives at B along β1 + π/2, B's at A along
  // 0.5 — the same separatrix twice, kept once as a critical arc.
  Skeleton s;
  const double total_a = 2.5 * M_PI, beta1 = 2.0, alpha = 0.5, alpha1 = alpha - M_PI / 2 + total_a;
  const int A = add_node(s, NodeKind::Cone, total_a);
  const int B = add_node(s, NodeKind::Cone, 1.5 * M_PI);
  const int S = add_node(s, NodeKind::TJunction, 2 * M_PI);
  const int T = add_node(s, NodeKind::TJunction, 2 * M_PI);
  const int X = add_node(s, NodeKind::BoundaryHit, M_PI);
  const int Y = add_node(s, NodeKind::BoundaryHit, M_PI);
  add_arc(s, A, alpha, S, M_PI / 2, 3.0);
  add_arc(s, B, beta1, S, M_PI, 1e-10);
  add_arc(s, S, 0.0, X, M_PI / 2, 2.0);
  add_arc(s, B, beta1 + M_PI / 2, T, M_PI / 2, 3.0 + 1e-9);
  add_arc(s, A, alpha1, T, M_PI, 1e-10);
  add_arc(s, T, 0.0, Y, M_PI / 2, 2.0);
  const NodeMerges m = merge(s, 1e-6);
  EXPECT_EQ(m.contracted_arcs, 2);
  EXPECT_EQ(m.duplicate_arcs, 1);
  ASSERT_EQ(s.nodes.size(), 4u);   // A, B, X, Y
  ASSERT_EQ(s.arcs.size(), 3u);
  const SkeletonArc& critical = s.arcs[0];
  EXPECT_EQ(critical.kind, ArcKind::Critical);
  EXPECT_EQ(critical.from, 0);
  EXPECT_EQ(critical.to, 1);
  EXPECT_NEAR(critical.to_angle, beta1 + M_PI / 2, 1e-12);
  EXPECT_NEAR(s.arcs[1].from_angle, beta1, 1e-12);    // B's first prong, now leaving B itself
  EXPECT_NEAR(s.arcs[2].from_angle, alpha1, 1e-12);   // A's other prong
  EXPECT_EQ(s.nodes[0].degree, 2);
  EXPECT_EQ(s.nodes[1].degree, 2);
  (void)A, (void)B, (void)S, (void)T, (void)X, (void)Y;
}

TEST(MergeNearNodes, AnArcAlongAShorterOneStartsAtItsEnd) {
  // Two trails leave T-junction P at (0.1, 0.3) in direction 0: S stops at T-junction Q at
  // (0.6, 0.3), L (the same line a hair's breadth away) goes on to the boundary at X (0.9, 0.3);
  // a third arc already joins Q to X along that line. L then starts at Q and duplicates it.
  const UnitSquare sq;
  Skeleton s;
  const int P = add_node(s, NodeKind::TJunction, 2 * M_PI);
  const int Q = add_node(s, NodeKind::TJunction, 2 * M_PI);
  const int X = add_node(s, NodeKind::BoundaryHit, M_PI);
  const int Y = add_node(s, NodeKind::BoundaryHit, M_PI);
  s.nodes[Q].point = sq.at(0, 0.6, 0.3);
  const int S = add_arc(s, P, 0.0, Q, M_PI, 0.5);
  s.arcs[S].points = {sq.at(1, 0.1, 0.3), sq.at(1, 0.3, 0.3), sq.at(0, 0.6, 0.3)};
  const int L = add_arc(s, P, 1e-9, X, M_PI / 2, 0.8);
  s.arcs[L].points = {sq.at(1, 0.1, 0.3), sq.at(1, 0.3, 0.3), sq.at(0, 0.9, 0.3)};
  add_arc(s, Q, 0.0, X, M_PI / 2, 0.3);
  add_arc(s, Y, M_PI / 2, P, M_PI / 2, 0.3);   // a third arc at P, another direction
  const NodeMerges m = merge_near_nodes(s, 1e-6, sq.mesh, sq.uv);
  EXPECT_EQ(m.contracted_arcs, 0);
  EXPECT_EQ(m.shortened_arcs, 1);
  EXPECT_EQ(m.duplicate_arcs, 1);
  ASSERT_EQ(s.arcs.size(), 3u);
  EXPECT_EQ(s.nodes[Q].degree, 2);
  EXPECT_EQ(s.nodes[X].degree, 1);
  const SkeletonArc& qx = s.arcs[1];   // L shortened, then merged with its duplicate
  EXPECT_EQ(qx.from, Q);
  EXPECT_EQ(qx.to, X);
  EXPECT_NEAR(qx.from_angle, 0.0, 1e-12);
  EXPECT_NEAR(qx.uv_length, 0.3, 1e-12);
  ASSERT_EQ(qx.points.size(), 2u);
  EXPECT_GE(common_face(sq.mesh, qx.points[0], qx.points[1]), 0);
  EXPECT_NEAR(qx.points[0].bary.x(), s.nodes[Q].point.bary.x(), 1e-15);
}

TEST(MergeNearNodes, ArcsAlongEachOtherToACornerAreNotCut) {
  // The shorter arc ends at a corner, which no straight trail passes through: nothing changes.
  Skeleton s;
  const int P = add_node(s, NodeKind::TJunction, 2 * M_PI);
  const int C = add_node(s, NodeKind::Corner, 1.5 * M_PI);
  const int X = add_node(s, NodeKind::BoundaryHit, M_PI);
  add_arc(s, P, 0.0, C, M_PI, 0.5);
  add_arc(s, P, 0.0, X, M_PI / 2, 0.8);
  const NodeMerges m = merge(s, 1e-6);
  EXPECT_EQ(m.shortened_arcs, 0);
  EXPECT_EQ(s.arcs.size(), 2u);
  EXPECT_EQ(s.arcs[1].from, P);
}

TEST(MergeNearNodes, DuplicateArcsAreDroppedAndMarkedCritical) {
  Skeleton s;
  const int A = add_node(s, NodeKind::Cone, 2.5 * M_PI);
  const int B = add_node(s, NodeKind::Corner, 1.5 * M_PI);
  add_arc(s, A, 0.25, B, 1.0, 4.0);
  add_arc(s, B, 1.0 + 1e-9, A, 0.25 - 1e-9, 4.2);   // the same line traced from B
  add_arc(s, A, 0.25 + M_PI / 2, B, 1.0, 4.0);       // leaves A another way: not a duplicate
  const NodeMerges m = merge(s, 1e-6);
  EXPECT_EQ(m.contracted_arcs, 0);
  EXPECT_EQ(m.duplicate_arcs, 1);
  ASSERT_EQ(s.arcs.size(), 2u);
  EXPECT_EQ(s.arcs[0].kind, ArcKind::Critical);
  EXPECT_NEAR(s.arcs[0].uv_length, 4.1, 1e-12);
  EXPECT_EQ(s.nodes[static_cast<std::size_t>(A)].degree, 2);
  EXPECT_EQ(s.nodes[static_cast<std::size_t>(B)].degree, 2);
}

TEST(MergeNearNodes, KeepsShortArcsTheRuleExcludes) {
  Skeleton s;
  const int A = add_node(s, NodeKind::Cone, 2.5 * M_PI);
  const int B = add_node(s, NodeKind::Cone, 1.5 * M_PI);
  const int H = add_node(s, NodeKind::BoundaryHit, M_PI);
  const int T = add_node(s, NodeKind::TJunction, 2 * M_PI);
  add_arc(s, A, 0.0, B, 0.0, 1e-9);   // two cones: never one node
  add_arc(s, T, 0.0, H, 0.0, 1e-9);   // interior with boundary: the prong would lie on the boundary
  add_arc(s, A, 1.0, T, 0.0, 0.5);    // long enough
  const NodeMerges m = merge(s, 1e-6);
  EXPECT_EQ(m.contracted_arcs, 0);
  EXPECT_EQ(s.nodes.size(), 4u);
  EXPECT_EQ(s.arcs.size(), 3u);
}

TEST(MergeNearNodes, AnArcAcrossManyFacesIsResolvedHoweverShortInUv) {
  // Two boundary features 1e-9 apart in uv, but the boundary between them runs along 6 mesh
  // edges: where the metric shrinks a boundary that much, the map still tells them apart.
  Skeleton s;
  const int A = add_node(s, NodeKind::Feature, M_PI);
  const int B = add_node(s, NodeKind::Feature, M_PI);
  add_arc(s, A, 0.0, B, M_PI, 1e-9, ArcKind::Boundary);
  s.arcs.back().points.resize(7);
  add_arc(s, B, 0.0, A, M_PI, 5.0, ArcKind::Boundary);
  const NodeMerges m = merge(s, 1e-6);
  EXPECT_EQ(m.contracted_arcs, 0);
  EXPECT_EQ(s.nodes.size(), 2u);
  (void)A, (void)B;
}

TEST(MergeNearNodes, ABoundaryHitBesideACornerBecomesTheCorner) {
  // Corner C (valence 3, 3π/2); a boundary arc C→H of length 1e-9 to a prong's boundary hit H;
  // H's prong arrives at π/2 in H's frame (perpendicular to the boundary) and the boundary goes on.
  Skeleton s;
  const int C = add_node(s, NodeKind::Corner, 1.5 * M_PI);
  const int H = add_node(s, NodeKind::BoundaryHit, M_PI);
  const int Z = add_node(s, NodeKind::Cone, 2.5 * M_PI);
  add_arc(s, C, 0.0, H, M_PI, 1e-9, ArcKind::Boundary);
  add_arc(s, H, 0.0, C, 1.5 * M_PI, 8.0, ArcKind::Boundary);
  add_arc(s, Z, 0.7, H, M_PI / 2, 2.0);
  const NodeMerges m = merge(s, 1e-6);
  EXPECT_EQ(m.contracted_arcs, 1);
  ASSERT_EQ(s.arcs.size(), 2u);
  EXPECT_EQ(s.arcs[0].from, s.arcs[0].to);              // the boundary loop now starts and ends at C
  EXPECT_NEAR(s.arcs[0].to_angle, 1.5 * M_PI, 1e-12);   // boundary convention: arrives at the total
  EXPECT_NEAR(s.arcs[1].to_angle, M_PI / 2, 1e-12);     // the prong keeps its angle from the boundary
  (void)Z;
}

}  // namespace
}  // namespace rq
