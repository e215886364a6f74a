// Contraction of tiny skeleton arcs and removal of duplicated separatrices.
#include "ricciquad/trace/merge_near_nodes.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "ricciquad/trace/polyline_pieces.h"
#include "ricciquad/trace/uv_fan.h"

namespace rq {
namespace {

constexpr double kSameDirection = 1e-6;   // radians: node directions are exact quarter turns apart
constexpr std::size_t kMostContractedPoints = 4;   // polyline points of an arc the map cannot resolve

bool singular(const SkeletonNode& n) { return n.kind == NodeKind::Cone || n.kind == NodeKind::Corner; }

/// Nodes that are prong origins at a vertex: cones, corners, seeds and feature corners.
bool prong_origin(const SkeletonNode& n) {
  return singular(n) || n.kind == NodeKind::Seed || n.kind == NodeKind::FeatureCorner;
}

bool on_boundary(const SkeletonNode& n) {
  return n.kind == NodeKind::Corner || n.kind == NodeKind::BoundaryHit || n.kind == NodeKind::LoopPoint ||
         n.kind == NodeKind::Feature ||
         ((n.kind == NodeKind::Seed || n.kind == NodeKind::FeatureCorner) && n.total_angle < 1.5 * M_PI);
}

/// Which end of a contracted arc stays: cones, corners (and the other prong origins, which are
/// never both ends), then boundary features, then any.
int keep_priority(const SkeletonNode& n) { return prong_origin(n) ? 2 : n.kind == NodeKind::Feature ? 1 : 0; }

/// x reduced into (−π, π].
double symmetric_angle(double x) {
  const double w = wrap_angle(x);
  return w > M_PI ? w - 2 * M_PI : w;
}

/// Whether directions a and b of a node with total angle `total` coincide.
bool same_direction(double a, double b, double total) {
  const double d = wrap_angle(a - b, total);
  return d < kSameDirection || total - d < kSameDirection;
}

class Merger {
 public:
  Merger(Skeleton& s, const Mesh& mesh, const CornerData<Eigen::Vector2d>& uv)
      : s_(s), mesh_(mesh), uv_(uv), alive_(s.arcs.size(), 1), node_alive_(s.nodes.size(), 1),
        on_feature_(s.nodes.size(), 0) {
    for (const SkeletonArc& a : s.arcs)
      if (a.kind == ArcKind::Feature)
        on_feature_[static_cast<std::size_t>(a.from)] = on_feature_[static_cast<std::size_t>(a.to)] = 1;
  }

  int contract_short_arcs(double distance) {
    std::vector<int> order(s_.arcs.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return arc(a).uv_length < arc(b).uv_length; });
    int contracted = 0;
    for (int a : order) {
      if (arc(a).uv_length >= distance) break;
      if (alive_[static_cast<std::size_t>(a)] && contractible(a)) contract(a), ++contracted;
    }
    return contracted;
  }

  /// Where two arcs leave a node in one direction but end at different nodes, they are one
  /// separatrix up to the shorter's far end (a node the longer passes a hair's breadth from):
  /// the longer then starts there instead. Repeated until no such pair is left; the pairs that
  /// end at one node are left to remove_duplicates.
  int zip_parallel_arcs() {
    int zipped = 0;
    while (zip_one()) ++zipped;
    return zipped;
  }

  int remove_duplicates() {
    int removed = 0;
    for (std::size_t a = 0; a < s_.arcs.size(); ++a)
      for (std::size_t b = a + 1; alive_[a] && b < s_.arcs.size(); ++b)
        if (alive_[b] && duplicates(s_.arcs[a], s_.arcs[b])) {
          // A feature arc is the one kept: it is where the quad edges must run.
          const bool keep_b = s_.arcs[b].kind == ArcKind::Feature;
          SkeletonArc& kept = s_.arcs[keep_b ? b : a];
          kept.uv_length = (s_.arcs[a].uv_length + s_.arcs[b].uv_length) / 2;
          if (kept.kind != ArcKind::Feature && singular(node(kept.from)) && singular(node(kept.to)))
            kept.kind = ArcKind::Critical;
          alive_[keep_b ? a : b] = 0;
          ++removed;
        }
    return removed;
  }

  /// Drops the removed arcs and nodes, renumbers, and recounts the degrees.
  void compact() {
    std::vector<int> new_index(s_.nodes.size(), -1);
    std::vector<SkeletonNode> nodes;
    for (std::size_t n = 0; n < s_.nodes.size(); ++n)
      if (node_alive_[n]) new_index[n] = static_cast<int>(nodes.size()), nodes.push_back(s_.nodes[n]);
    std::vector<SkeletonArc> arcs;
    for (std::size_t a = 0; a < s_.arcs.size(); ++a)
      if (alive_[a]) arcs.push_back(s_.arcs[a]);
    for (SkeletonNode& n : nodes) n.degree = 0;
    for (SkeletonArc& a : arcs) {
      a.from = new_index[static_cast<std::size_t>(a.from)];
      a.to = new_index[static_cast<std::size_t>(a.to)];
      ++nodes[static_cast<std::size_t>(a.from)].degree;
      ++nodes[static_cast<std::size_t>(a.to)].degree;
    }
    s_.nodes = std::move(nodes);
    s_.arcs = std::move(arcs);
  }

 private:
  SkeletonArc& arc(int a) { return s_.arcs[static_cast<std::size_t>(a)]; }
  SkeletonNode& node(int n) { return s_.nodes[static_cast<std::size_t>(n)]; }

  /// One arc end at a node: the arc, whether it is the arc's `from` end, the direction there.
  struct ArcEnd {
    int arc;
    bool from;
    double angle;
  };

  std::vector<std::vector<ArcEnd>> ends_at_nodes() {
    std::vector<std::vector<ArcEnd>> ends(s_.nodes.size());
    for (int a = 0; a < static_cast<int>(s_.arcs.size()); ++a) {
      const SkeletonArc& e = arc(a);
      if (!alive_[static_cast<std::size_t>(a)] || e.kind == ArcKind::Boundary) continue;
      ends[static_cast<std::size_t>(e.from)].push_back({a, true, e.from_angle});
      ends[static_cast<std::size_t>(e.to)].push_back({a, false, e.to_angle});
    }
    return ends;
  }

  bool zip_one() {
    const std::vector<std::vector<ArcEnd>> ends = ends_at_nodes();
    for (std::size_t n = 0; n < ends.size(); ++n)
      for (std::size_t i = 0; i < ends[n].size(); ++i)
        for (std::size_t j = i + 1; j < ends[n].size(); ++j) {
          const ArcEnd &p = ends[n][i], &q = ends[n][j];
          if (p.arc == q.arc || !same_direction(p.angle, q.angle, s_.nodes[n].total_angle)) continue;
          const bool p_shorter = arc(p.arc).uv_length <= arc(q.arc).uv_length;
          if (shorten_along(p_shorter ? q : p, p_shorter ? p : q)) return true;
        }
    return false;
  }

  /// Makes arc `longer` start at the far node of arc `shorter`, which leaves the same node in
  /// the same direction; false (nothing changed) when both end at one node, when the far node
  /// is not a point a straight line passes (a cone, a corner, the boundary), when `longer` is a
  /// feature arc (which stays whole), or when the cut polyline would not stay connected on the
  /// surface.
  bool shorten_along(const ArcEnd& longer, const ArcEnd& shorter) {
    const SkeletonArc& s = arc(shorter.arc);
    const int far = shorter.from ? s.to : s.from;
    SkeletonArc& l = arc(longer.arc);
    if (far == (longer.from ? l.to : l.from) || std::abs(node(far).total_angle - 2 * M_PI) > 1e-9 ||
        l.kind == ArcKind::Feature)
      return false;
    std::vector<SurfacePoint> points = l.points;   // oriented away from the shared node
    if (!longer.from) std::reverse(points.begin(), points.end());
    const std::vector<ArcPiece> pieces = arc_pieces(mesh_, uv_, points, longer.arc);
    std::size_t first = 1;   // the first point beyond the shorter arc's length
    for (double along = 0; first < points.size(); ++first) {
      along += pieces[first - 1].length;
      if (along > s.uv_length) break;
    }
    if (first >= points.size() || common_face(mesh_, node(far).point, points[first]) < 0) return false;
    std::vector<SurfacePoint> cut{node(far).point};
    cut.insert(cut.end(), points.begin() + static_cast<std::ptrdiff_t>(first), points.end());
    const double onward = wrap_angle((shorter.from ? s.to_angle : s.from_angle) + M_PI, 2 * M_PI);
    if (!longer.from) std::reverse(cut.begin(), cut.end());
    (longer.from ? l.from : l.to) = far;
    (longer.from ? l.from_angle : l.to_angle) = onward;
    l.points = std::move(cut);
    l.uv_length -= s.uv_length;
    if (l.kind == ArcKind::Critical) l.kind = ArcKind::Separatrix;
    return true;
  }

  bool contractible(int a) {
    const SkeletonArc& e = arc(a);
    // An arc across more than a few faces is one the map resolves, however short in uv: where
    // the metric shrinks the surface (a boundary corner the cones straighten), the median uv
    // edge spans many faces there.
    if (e.from == e.to || e.points.size() > kMostContractedPoints) return false;
    const SkeletonNode &p = node(e.from), &q = node(e.to);
    // Nodes on a feature stay on it: only a feature arc between two of them is contracted.
    const bool feature_p = on_feature_[static_cast<std::size_t>(e.from)] != 0;
    const bool feature_q = on_feature_[static_cast<std::size_t>(e.to)] != 0;
    if (feature_p != feature_q || (feature_p && e.kind != ArcKind::Feature)) return false;
    return !(prong_origin(p) && prong_origin(q)) && on_boundary(p) == on_boundary(q);
  }

  /// Merges the end nodes of arc a into one: the one of higher keep_priority, else `from`.
  void contract(int a) {
    const SkeletonArc e = arc(a);
    const bool keep_from = keep_priority(node(e.from)) >= keep_priority(node(e.to));
    const int keep = keep_from ? e.from : e.to, gone = keep_from ? e.to : e.from;
    const double at_keep = keep_from ? e.from_angle : e.to_angle, at_gone = keep_from ? e.to_angle : e.from_angle;
    const double total = node(keep).total_angle;
    // A direction φ at the removed node leaves the kept node at the contracted arc's direction
    // there plus φ's turn from the straight continuation of the arc through the removed node.
    auto carried = [&](double phi) { return wrap_angle(at_keep + symmetric_angle(phi - at_gone - M_PI), total); };
    alive_[static_cast<std::size_t>(a)] = 0;
    node_alive_[static_cast<std::size_t>(gone)] = 0;
    // The arcs that ended at the removed node now run on along the contracted arc, so their
    // polylines stay connected on the surface.
    std::vector<SurfacePoint> keep_to_gone = e.points;
    if (!keep_from) std::reverse(keep_to_gone.begin(), keep_to_gone.end());
    for (std::size_t b = 0; b < s_.arcs.size(); ++b) {
      if (!alive_[b]) continue;
      SkeletonArc& other = s_.arcs[b];
      const bool boundary = other.kind == ArcKind::Boundary;
      if (other.from == gone) {
        other.from = keep;
        other.from_angle = boundary ? 0.0 : carried(other.from_angle);
        other.points.erase(other.points.begin());
        other.points.insert(other.points.begin(), keep_to_gone.begin(), keep_to_gone.end());
        other.uv_length += e.uv_length;
      }
      if (other.to == gone) {
        other.to = keep;
        other.to_angle = boundary ? total : carried(other.to_angle);
        other.points.pop_back();
        other.points.insert(other.points.end(), keep_to_gone.rbegin(), keep_to_gone.rend());
        other.uv_length += e.uv_length;
      }
    }
  }

  /// Same two node directions, in either orientation.
  bool duplicates(const SkeletonArc& a, const SkeletonArc& b) {
    if (a.kind == ArcKind::Boundary || b.kind == ArcKind::Boundary) return false;
    auto end_matches = [&](int na, double da, int nb, double db) {
      return na == nb && same_direction(da, db, node(na).total_angle);
    };
    return (end_matches(a.from, a.from_angle, b.from, b.from_angle) && end_matches(a.to, a.to_angle, b.to, b.to_angle)) ||
           (end_matches(a.from, a.from_angle, b.to, b.to_angle) && end_matches(a.to, a.to_angle, b.from, b.from_angle));
  }

  Skeleton& s_;
  const Mesh& mesh_;
  const CornerData<Eigen::Vector2d>& uv_;
  std::vector<char> alive_, node_alive_;
  std::vector<char> on_feature_;   // per node: a feature arc ends there
};

}  // namespace

NodeMerges merge_near_nodes(Skeleton& skeleton, double distance, const Mesh& mesh,
                             const CornerData<Eigen::Vector2d>& uv) {
  Merger merger(skeleton, mesh, uv);
  NodeMerges result;
  result.contracted_arcs = merger.contract_short_arcs(distance);
  result.shortened_arcs = merger.zip_parallel_arcs();
  result.duplicate_arcs = merger.remove_duplicates();
  merger.compact();
  return result;
}

}  // namespace rq
