// merge_near_nodes with feature arcs (docs/design.md §8): nodes on a feature stay on it, feature
// corners are never merged away, and a feature arc survives the removal of duplicated arcs.
#include <gtest/gtest.h>

#include <cmath>

#include "hand_skeletons.h"
#include "ricciquad/trace/merge_near_nodes.h"

namespace rq {
namespace {

int add_node(Skeleton& s, NodeKind kind, double total = 2 * M_PI) {
  SkeletonNode n;
  n.kind = kind;
  n.total_angle = total;
  s.nodes.push_back(n);
  return static_cast<int>(s.nodes.size()) - 1;
}

int add_arc(Skeleton& s, ArcKind kind, int from, double from_angle, int to, double to_angle, double length) {
  s.arcs.push_back(test::skeleton_arc(kind, from, to, from_angle, to_angle, length));
  s.arcs.back().points.resize(2);
  return static_cast<int>(s.arcs.size()) - 1;
}

/// merge_near_nodes on the unit square's map (the polylines here are never cut).
NodeMerges merge(Skeleton& s, double distance) {
  static const Eigen::MatrixXi F = (Eigen::MatrixXi(2, 3) << 0, 1, 2, 0, 2, 3).finished();
  static const Mesh mesh(4, F);
  static const CornerData<Eigen::Vector2d> uv(6, Eigen::Vector2d::Zero());
  return merge_near_nodes(s, distance, mesh, uv);
}

TEST(MergeFeatures, AHitBesideAFeatureCornerBecomesTheCorner) {
  // Feature corner C (a quarter turn: its feature arcs leave at 0 and π/2), a prong's hit H 1e-9
  // along the feature at angle 0, the feature going on from H to corner D.
  Skeleton s;
  const int C = add_node(s, NodeKind::FeatureCorner), H = add_node(s, NodeKind::FeatureHit);
  const int D = add_node(s, NodeKind::FeatureCorner), X = add_node(s, NodeKind::BoundaryHit, M_PI);
  add_arc(s, ArcKind::Feature, C, 0.0, H, M_PI, 1e-9);
  add_arc(s, ArcKind::Feature, H, 0.0, D, M_PI, 5.0);
  add_arc(s, ArcKind::Separatrix, H, M_PI / 2, X, M_PI / 2, 3.0);
  add_arc(s, ArcKind::Feature, C, M_PI / 2, D, 0.0, 7.0);
  const NodeMerges m = merge(s, 1e-3);
  EXPECT_EQ(m.contracted_arcs, 1);
  ASSERT_EQ(s.nodes.size(), 3u);
  EXPECT_EQ(s.nodes[0].kind, NodeKind::FeatureCorner);
  int features = 0;
  for (const SkeletonArc& a : s.arcs) features += a.kind == ArcKind::Feature;
  EXPECT_EQ(features, 2);
}

TEST(MergeFeatures, ANodeOffTheFeatureIsNotPulledOntoIt) {
  // A T-junction T 1e-9 from the hit H on a feature, joined by a separatrix: kept apart.
  Skeleton s;
  const int A = add_node(s, NodeKind::FeatureCorner), H = add_node(s, NodeKind::FeatureHit);
  const int B = add_node(s, NodeKind::FeatureCorner), T = add_node(s, NodeKind::TJunction);
  add_arc(s, ArcKind::Feature, A, 0.0, H, M_PI, 2.0);
  add_arc(s, ArcKind::Feature, H, 0.0, B, M_PI, 2.0);
  add_arc(s, ArcKind::Separatrix, H, M_PI / 2, T, 3 * M_PI / 2, 1e-9);
  EXPECT_EQ(merge(s, 1e-3).contracted_arcs, 0);
  EXPECT_EQ(s.nodes.size(), 4u);
}

TEST(MergeFeatures, TwoFeatureCornersAreNeverMerged) {
  Skeleton s;
  const int A = add_node(s, NodeKind::FeatureCorner), B = add_node(s, NodeKind::FeatureCorner);
  add_arc(s, ArcKind::Feature, A, 0.0, B, M_PI, 1e-9);
  EXPECT_EQ(merge(s, 1e-3).contracted_arcs, 0);
  EXPECT_EQ(s.nodes.size(), 2u);
}

TEST(MergeFeatures, TheFeatureArcIsKeptOfTwoDuplicates) {
  // A separatrix joining the same node directions as a feature arc is the same curve.
  Skeleton s;
  const int A = add_node(s, NodeKind::Cone, 5 * M_PI / 2), B = add_node(s, NodeKind::FeatureCorner);
  add_arc(s, ArcKind::Separatrix, A, 0.0, B, M_PI, 2.0);
  add_arc(s, ArcKind::Feature, A, 0.0, B, M_PI, 2.0);
  EXPECT_EQ(merge(s, 1e-3).duplicate_arcs, 1);
  ASSERT_EQ(s.arcs.size(), 1u);
  EXPECT_EQ(s.arcs[0].kind, ArcKind::Feature);
}

}  // namespace
}  // namespace rq
