// Feature curves as skeleton arcs (docs/design.md §8–§10): on small analytic seamless maps with
// feature edges, the skeleton holds every feature curve as Feature arcs, its patches are
// rectangles, and the extracted quad mesh is valid with every feature edge covered by quad edges.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <functional>
#include <set>

#include "../extract/quad_checks.h"
#include "ricciquad/extract/extract_quads.h"
#include "ricciquad/extract/grid_transitions.h"
#include "ricciquad/mesh/feature_edges.h"
#include "ricciquad/quantize/quantize.h"
#include "ricciquad/trace/skeleton.h"
#include "synthetic_maps.h"

namespace rq {
namespace {

using Pred = std::function<bool(const Eigen::Vector2d&, const Eigen::Vector2d&)>;

/// Per edge, 1 on the interior edges whose two uv ends in one of its faces' charts satisfy `on`.
EdgeData<char> feature_flags(const Mesh& m, const CornerData<Eigen::Vector2d>& uv, const Pred& on) {
  EdgeData<char> flags(static_cast<std::size_t>(m.nEdges()), 0);
  for (int h = 0; h < m.nInteriorHalfedges(); ++h) {
    const Halfedge he{h};
    if (!m.isBoundary(m.edge(he)) && on(uv[h], uv[m.next(he).idx])) flags[m.edge(he)] = 1;
  }
  return flags;
}

struct FeatureCase {
  test::SeamlessCase c;
  SeamlessMap map;
  Skeleton skeleton;
};

FeatureCase traced_with_features(test::SeamlessCase c, const Pred& on) {
  FeatureCase f{std::move(c), {}, {}};
  f.map = test::map_of(f.c);
  f.map.feature = feature_flags(f.map.mesh, f.map.layout.uv, on);
  EXPECT_TRUE(any_feature(f.map.feature));
  f.skeleton = trace_skeleton(f.map, f.c.valence);
  return f;
}

int count_arcs(const Skeleton& s, ArcKind kind) {
  int n = 0;
  for (const SkeletonArc& a : s.arcs) n += a.kind == kind;
  return n;
}

int count_nodes(const Skeleton& s, NodeKind kind) {
  int n = 0;
  for (const SkeletonNode& node : s.nodes) n += node.kind == kind;
  return n;
}

/// Total uv length of the feature edges.
double feature_length(const FeatureCase& f) {
  const Mesh& m = f.map.mesh;
  double total = 0;
  for (int e = 0; e < m.nEdges(); ++e)
    if (f.map.feature[e]) {
      const Halfedge h = m.halfedge(Edge{e});
      total += (f.map.layout.uv[m.next(h).idx] - f.map.layout.uv[h.idx]).norm();
    }
  return total;
}

double distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * d)).norm();
}

/// Re-derives from positions alone that every feature edge is covered by quad edges lying on
/// the feature curves: quad edges with both ends and the midpoint on feature edges are the
/// feature's quad edges, and points along every feature edge lie on one of them.
void expect_features_on_quad_edges(const FeatureCase& f, const QuadMesh& q) {
  const Mesh& m = f.map.mesh;
  const Eigen::MatrixXd& V = f.c.V;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> segments;
  for (int e = 0; e < m.nEdges(); ++e)
    if (f.map.feature[e]) {
      const Halfedge h = m.halfedge(Edge{e});
      segments.push_back({V.row(m.tail(h).idx).transpose(), V.row(m.head(h).idx).transpose()});
    }
  const double tol = 1e-9;
  auto on_feature = [&](const Eigen::Vector3d& p) {
    for (const auto& [a, b] : segments)
      if (distance_to_segment(p, a, b) < tol) return true;
    return false;
  };
  std::set<std::pair<int, int>> edges;
  for (int k = 0; k < q.Q.rows(); ++k)
    for (int i = 0; i < 4; ++i) {
      const int a = q.Q(k, i), b = q.Q(k, (i + 1) % 4);
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> quad_edges_on_features;
  for (const auto& [a, b] : edges) {
    const Eigen::Vector3d pa = q.V.row(a).transpose(), pb = q.V.row(b).transpose();
    if (on_feature(pa) && on_feature(pb) && on_feature((pa + pb) / 2)) quad_edges_on_features.push_back({pa, pb});
  }
  for (const auto& [a, b] : segments)
    for (double t : {0.0, 0.13, 0.5, 0.87, 1.0}) {
      const Eigen::Vector3d p = a + t * (b - a);
      bool covered = false;
      for (const auto& [qa, qb] : quad_edges_on_features) covered = covered || distance_to_segment(p, qa, qb) < tol;
      EXPECT_TRUE(covered) << "feature point (" << p.transpose() << ") is on no quad edge";
    }
  for (int v : q.feature_vertices) EXPECT_TRUE(on_feature(q.V.row(v).transpose())) << "feature vertex " << v;
}

/// Quantizes and extracts `f` at size h and checks the quad mesh: all quads, manifold with the
/// input's χ and boundary loops, counter-clockwise in the plane, integer chart changes between
/// the grids, and the features on quad edges.
QuadMesh expect_valid_quads(const FeatureCase& f, double h) {
  const Quantization quantization = quantize_skeleton(f.skeleton, h);
  for (std::size_t a = 0; a < f.skeleton.arcs.size(); ++a)
    if (f.skeleton.arcs[a].kind == ArcKind::Feature) {
      EXPECT_GE(quantization.segments[a], 1) << "feature arc " << a;
      EXPECT_FALSE(quantization.may_be_zero[a]) << "feature arc " << a;
    }
  const QuadMesh q = extract_quads(f.map, f.c.V, f.skeleton, quantization);
  const test::QuadTopology t = test::check_quad_topology(q);
  const Mesh& m = f.map.mesh;
  EXPECT_EQ(t.euler(), m.nVertices() - m.nEdges() + m.nFaces());
  EXPECT_EQ(t.boundary_loops, static_cast<int>(m.boundaryLoops().size()));
  for (int k = 0; k < q.Q.rows(); ++k)
    for (int i = 0; i < 4; ++i) {   // every corner convex and counter-clockwise about +z
      const Eigen::Vector3d a = q.V.row(q.Q(k, i)), b = q.V.row(q.Q(k, (i + 1) % 4)), c = q.V.row(q.Q(k, (i + 3) % 4));
      EXPECT_GT((b - a).cross(c - a).z(), 0) << "quad " << k << " corner " << i;
    }
  EXPECT_NO_THROW(grid_transitions(q));
  EXPECT_FALSE(q.feature_vertices.empty());
  expect_features_on_quad_edges(f, q);
  return q;
}

void expect_feature_arcs_cover_features(const FeatureCase& f) {
  double length = 0;
  for (const SkeletonArc& a : f.skeleton.arcs)
    if (a.kind == ArcKind::Feature) length += a.uv_length;
  EXPECT_NEAR(length, feature_length(f), 1e-12);
  EXPECT_TRUE(f.skeleton.all_rectangles);
  for (const std::string& w : f.skeleton.warnings.messages) ADD_FAILURE() << w;
}

test::SeamlessCase square(int cells, int n) { return test::cell_domain(cells, cells, n, [](int, int) { return true; }); }

TEST(TraceFeatures, StraightFeatureAcrossTheRectangleSplitsItIntoTwoPatches) {
  const FeatureCase f = traced_with_features(square(2, 4), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() == 1 && b.x() == 1;
  });
  EXPECT_EQ(f.skeleton.prongs, 0);
  EXPECT_EQ(count_nodes(f.skeleton, NodeKind::FeatureCorner), 2);   // where it meets the boundary
  EXPECT_EQ(count_arcs(f.skeleton, ArcKind::Feature), 1);
  EXPECT_EQ(f.skeleton.patches.size(), 2u);
  for (const SkeletonPatch& p : f.skeleton.patches) EXPECT_TRUE(p.rectangle);
  expect_feature_arcs_cover_features(f);
  expect_valid_quads(f, 0.25);
  expect_valid_quads(f, 0.7);
}

TEST(TraceFeatures, LShapedFeatureSendsProngsFromItsEndsAndItsCorner) {
  // (0.5, 0.5) → (1.5, 0.5) → (1.5, 1.25): a quarter turn at a regular vertex.
  const FeatureCase f = traced_with_features(square(2, 4), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    auto low = [](const Eigen::Vector2d& p) { return p.y() == 0.5 && p.x() >= 0.5 && p.x() <= 1.5; };
    auto right = [](const Eigen::Vector2d& p) { return p.x() == 1.5 && p.y() >= 0.5 && p.y() <= 1.25; };
    return (low(a) && low(b)) || (right(a) && right(b));
  });
  EXPECT_EQ(f.skeleton.prongs, 3 + 2 + 3);   // a dart end sends 3, the corner 2 into its 3π/2 sector
  EXPECT_EQ(count_nodes(f.skeleton, NodeKind::FeatureCorner), 3);
  EXPECT_EQ(count_arcs(f.skeleton, ArcKind::Feature), 2);
  expect_feature_arcs_cover_features(f);
  expect_valid_quads(f, 0.25);
  expect_valid_quads(f, 0.4);
}

TEST(TraceFeatures, FeatureEndingInsideIsADart) {
  // From the left boundary at y = 1 to (1.25, 1).
  const FeatureCase f = traced_with_features(square(2, 4), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.y() == 1 && b.y() == 1 && a.x() <= 1.25 && b.x() <= 1.25;
  });
  EXPECT_EQ(f.skeleton.prongs, 3);
  EXPECT_EQ(f.skeleton.patches.size(), 4u);
  expect_feature_arcs_cover_features(f);
  expect_valid_quads(f, 0.25);
  expect_valid_quads(f, 0.6);
}

TEST(TraceFeatures, ClosedSquareFeatureLoopInside) {
  const FeatureCase f = traced_with_features(square(2, 4), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    auto in = [](double x) { return x >= 0.5 && x <= 1.5; };
    auto side = [&](const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
      return ((p.x() == 0.5 || p.x() == 1.5) && p.x() == q.x() && in(p.y()) && in(q.y())) ||
             ((p.y() == 0.5 || p.y() == 1.5) && p.y() == q.y() && in(p.x()) && in(q.x()));
    };
    return side(a, b);
  });
  EXPECT_EQ(f.skeleton.prongs, 8);   // two outwards from each corner
  EXPECT_EQ(count_arcs(f.skeleton, ArcKind::Feature), 4);
  EXPECT_EQ(f.skeleton.patches.size(), 9u);
  expect_feature_arcs_cover_features(f);
  expect_valid_quads(f, 0.25);
  expect_valid_quads(f, 0.5);
}

TEST(TraceFeatures, ProngStopsAtAVertexOfAFeature) {
  // A straight feature at y = 1 across the rectangle and a dart from the bottom up to (1, 0.5),
  // whose end's upward prong meets the feature at its vertex (1, 1).
  const FeatureCase f = traced_with_features(square(2, 4), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.y() == 1 && b.y() == 1) || (a.x() == 1 && b.x() == 1 && a.y() <= 0.5 && b.y() <= 0.5);
  });
  ASSERT_EQ(count_nodes(f.skeleton, NodeKind::FeatureHit), 1);
  for (const SkeletonNode& n : f.skeleton.nodes)
    if (n.kind == NodeKind::FeatureHit) {
      EXPECT_GE(n.point.vertex, 0);
    }
  expect_feature_arcs_cover_features(f);
  expect_valid_quads(f, 0.25);
}

TEST(TraceFeatures, ProngStopsInsideAFeatureEdge) {
  // The same on a jittered lattice whose feature lines are straightened again (y = 1 across,
  // x = 1 below y = 0.6): the row y = 1 keeps its jittered x, so the prong up x = 1 crosses the
  // feature strictly inside an edge, at a 2π FeatureHit with three arcs.
  const test::SeamlessCase jittered = test::cell_domain(2, 2, 4, [](int, int) { return true; }, 0.2, 3);
  Eigen::MatrixXd V = jittered.V;
  for (int v = 0; v < V.rows(); ++v) {
    if (std::abs(V(v, 1) - 1) < 0.1) V(v, 1) = 1;
    if (std::abs(V(v, 0) - 1) < 0.1 && V(v, 1) < 0.6) V(v, 0) = 1;
  }
  const FeatureCase f = traced_with_features(test::planar_map(V, jittered.F), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.y() == 1 && b.y() == 1) || (a.x() == 1 && b.x() == 1 && a.y() < 0.6 && b.y() < 0.6);
  });
  ASSERT_EQ(count_nodes(f.skeleton, NodeKind::FeatureHit), 1);
  for (const SkeletonNode& n : f.skeleton.nodes)
    if (n.kind == NodeKind::FeatureHit) {
      EXPECT_LT(n.point.vertex, 0);
      EXPECT_EQ(n.degree, 3);
      EXPECT_DOUBLE_EQ(n.total_angle, 2 * M_PI);
    }
  expect_feature_arcs_cover_features(f);
  expect_valid_quads(f, 0.25);
  expect_valid_quads(f, 0.45);
}

TEST(TraceFeatures, FeaturesThroughAConeAlongItsSpokes) {
  // Five squares around a cone of valence 5; the features are the spokes with uv v = 0 in some
  // chart (spokes 0, 2 and 4; spoke 0 is the map's cut), leaving sectors π, π and π/2.
  const FeatureCase f = traced_with_features(test::cone_disk(5, 4), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.y() == 0 && b.y() == 0;
  });
  EXPECT_EQ(count_nodes(f.skeleton, NodeKind::Cone), 1);
  EXPECT_EQ(f.skeleton.prongs, 2);
  EXPECT_EQ(count_arcs(f.skeleton, ArcKind::Feature), 3);
  expect_feature_arcs_cover_features(f);
  const QuadMesh q = expect_valid_quads(f, 0.25);
  EXPECT_EQ(q.singular_vertices.size(), 1u + 5u);   // the cone and the five square corners
}

TEST(TraceFeatures, ClosedFeatureWithoutNodeGetsASeedThatCutsTheCylinderOpen) {
  // A ring of the flat torus (no cone): traced once, the feature is one closed Feature arc at a
  // loop point and the torus cut along it is a cylinder, not rectangles; a seed on the ring then
  // sends one prong around the torus the other way on each side, which cuts it into a rectangle.
  test::SeamlessCase c = test::flat_torus(6, 5);
  SeamlessMap map = test::map_of(c);
  map.feature = feature_flags(map.mesh, map.layout.uv, [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.y() == 2 && b.y() == 2;
  });
  const Skeleton s = trace_skeleton(map, c.valence);
  EXPECT_EQ(s.seeds, 1);
  EXPECT_TRUE(s.all_rectangles);
  double feature_length = 0;
  for (const SkeletonArc& a : s.arcs)
    if (a.kind == ArcKind::Feature) feature_length += a.uv_length;
  EXPECT_NEAR(feature_length, 6.0, 1e-12);   // the whole ring, once
}

TEST(TraceFeatures, AllZeroFlagsChangeNothing) {
  const test::SeamlessCase c = test::cell_domain(2, 2, 5, [](int i, int j) { return !(i == 1 && j == 1); });
  SeamlessMap map = test::map_of(c);
  const Skeleton plain = trace_skeleton(map, c.valence);
  map.feature = EdgeData<char>(static_cast<std::size_t>(map.mesh.nEdges()), 0);
  const Skeleton zero = trace_skeleton(map, c.valence);
  ASSERT_EQ(plain.nodes.size(), zero.nodes.size());
  ASSERT_EQ(plain.arcs.size(), zero.arcs.size());
  for (std::size_t a = 0; a < plain.arcs.size(); ++a) {
    EXPECT_EQ(plain.arcs[a].uv_length, zero.arcs[a].uv_length);
    EXPECT_EQ(plain.arcs[a].from_angle, zero.arcs[a].from_angle);
    EXPECT_EQ(plain.arcs[a].points.size(), zero.arcs[a].points.size());
  }
}

TEST(TraceFeatures, FeatureOffTheAxesIsRefused) {
  const test::SeamlessCase c = square(2, 4);
  SeamlessMap map = test::map_of(c);
  map.feature = feature_flags(map.mesh, map.layout.uv, [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() != b.x() && a.y() != b.y() && a.x() < 0.3 && b.x() < 0.3;   // diagonals
  });
  EXPECT_THROW(trace_skeleton(map, c.valence), std::logic_error);
}

}  // namespace
}  // namespace rq
