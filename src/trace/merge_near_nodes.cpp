// Contraction of tiny skeleton arcs and removal of duplicated separatrices.
#include "ricciquad/trace/merge_near_nodes.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "ricciquad/trace/uv_fan.h"

namespace rq {
namespace {

constexpr double kSameDirection = 1e-6;   // radians: node directions are exact quarter turns apart

bool singular(const SkeletonNode& n) { return n.kind == NodeKind::Cone || n.kind == NodeKind::Corner; }

/// Nodes that are prong origins at a vertex: cones, corners and seeds.
bool prong_origin(const SkeletonNode& n) { return singular(n) || n.kind == NodeKind::Seed; }

bool on_boundary(const SkeletonNode& n) {
  return n.kind == NodeKind::Corner || n.kind == NodeKind::BoundaryHit || n.kind == NodeKind::LoopPoint ||
         n.kind == NodeKind::Feature || (n.kind == NodeKind::Seed && n.total_angle < 1.5 * M_PI);
}

/// Which end of a contracted arc stays: cones and corners, then boundary features, then any.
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
  explicit Merger(Skeleton& s) : s_(s), alive_(s.arcs.size(), 1), node_alive_(s.nodes.size(), 1) {}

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

  int remove_duplicates() {
    int removed = 0;
    for (std::size_t a = 0; a < s_.arcs.size(); ++a)
      for (std::size_t b = a + 1; alive_[a] && b < s_.arcs.size(); ++b)
        if (alive_[b] && duplicates(s_.arcs[a], s_.arcs[b])) {
          SkeletonArc& kept = s_.arcs[a];
          kept.uv_length = (kept.uv_length + s_.arcs[b].uv_length) / 2;
          if (singular(node(kept.from)) && singular(node(kept.to))) kept.kind = ArcKind::Critical;
          alive_[b] = 0;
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

  bool contractible(int a) {
    const SkeletonArc& e = arc(a);
    if (e.from == e.to) return false;
    const SkeletonNode &p = node(e.from), &q = node(e.to);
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
  std::vector<char> alive_, node_alive_;
};

}  // namespace

NodeMerges merge_near_nodes(Skeleton& skeleton, double distance) {
  Merger merger(skeleton);
  NodeMerges result;
  result.contracted_arcs = merger.contract_short_arcs(distance);
  result.duplicate_arcs = merger.remove_duplicates();
  merger.compact();
  return result;
}

}  // namespace rq
