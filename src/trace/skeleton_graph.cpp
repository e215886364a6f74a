// Skeleton nodes and arcs: trails split at T-junctions, head-on pairs joined, boundary runs and
// feature curves split at their nodes.
#include "ricciquad/trace/skeleton_graph.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/trace/uv_fan.h"

namespace rq {
namespace {

/// Barycentric coordinates below this are round-off of a point on an edge or at a vertex.
constexpr double kRoundOffBary = 1e-12;

/// Chart angle of axis direction q.
double axis_angle(int axis) { return wrap_angle(axis * (M_PI / 2)); }

/// A node lying on a trail, where the trail is split.
struct Split {
  double param;
  int node;
  double back, forward;
};

/// Hits on one feature edge closer than this (in the edge's parameter) are one point, met from
/// both sides (the two faces' charts round it differently).
constexpr double kSameHitParameter = 1e-12;

/// A node where a prong stopped on a feature edge: its parameter along the edge's
/// halfedge(e), and the halfedge of the face whose chart is the node's frame.
struct EdgeHit {
  double s;
  int node;
  Halfedge frame;
};

/// A polyline point of a trail at uv length `param` from its start.
struct TrailPoint {
  double param;
  SurfacePoint point;
};

class GraphBuilder {
 public:
  GraphBuilder(const TraceInput& in, const MotorcycleGraph& g, Skeleton& s) : in_(in), g_(g), s_(s) {}

  void build(const std::vector<int>& features) {
    const int n = static_cast<int>(g_.paths.size());
    end_node_.assign(static_cast<std::size_t>(n), -1);
    end_angle_.assign(static_cast<std::size_t>(n), 0.0);
    splits_.assign(static_cast<std::size_t>(n), {});
    for (int v = 0; v < in_.mesh.nVertices(); ++v)
      if (in_.singular(v))
        vertex_node(v, node_kind_of_singular(v), in_.valence[v]);
    for (int v : features) {
      if (v < 0 || v >= in_.mesh.nVertices() || !in_.mesh.isBoundary(Vertex{v}))
        throw InputError("trace: boundary feature " + std::to_string(v) + " is not a boundary vertex of the mesh");
      if (!in_.singular(v)) vertex_node(v, NodeKind::Feature);
    }
    for (int v = 0; v < in_.mesh.nVertices(); ++v)
      if (in_.feature_node(v)) vertex_node(v, NodeKind::FeatureCorner);
    std::vector<int> order(static_cast<std::size_t>(n));
    for (int p = 0; p < n; ++p) order[static_cast<std::size_t>(p)] = p;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return stop(a).time < stop(b).time; });
    for (int p : order) place_end(p);
    for (int p = 0; p < n; ++p) emit_trail(p);
    for (int i = 0; i < static_cast<int>(in_.mesh.boundaryLoops().size()); ++i) emit_boundary_loop(i);
    emit_feature_curves();
    for (const SkeletonArc& a : s_.arcs) {
      if (a.from < 0 || a.to < 0)
        throw NumericalError("trace: a separatrix ended without a node (inconsistent collision order near " +
                             std::to_string(a.points.size()) + "-point arc); please report this mesh");
      ++s_.nodes[static_cast<std::size_t>(a.from)].degree;
      ++s_.nodes[static_cast<std::size_t>(a.to)].degree;
    }
  }

 private:
  const ProngStop& stop(int p) const { return g_.stops[static_cast<std::size_t>(p)]; }

  NodeKind node_kind_of_singular(int v) const {
    const bool boundary = in_.mesh.isBoundary(Vertex{v});
    if (in_.valence[v] == (boundary ? 2 : 4)) return NodeKind::Seed;
    return boundary ? NodeKind::Corner : NodeKind::Cone;
  }
  const ProngPath& path(int p) const { return g_.paths[static_cast<std::size_t>(p)]; }

  int add_node(NodeKind kind, const SurfacePoint& point, int valence, double total) {
    SkeletonNode node;
    node.kind = kind;
    node.point = point;
    node.valence = valence;
    node.total_angle = total;
    s_.nodes.push_back(node);
    return static_cast<int>(s_.nodes.size()) - 1;
  }

  int vertex_node(int v, NodeKind kind, int valence = 0) {
    auto it = vertex_nodes_.find(v);
    if (it != vertex_nodes_.end()) return it->second;
    const double total = vertex_fan(in_.mesh, in_.uv, Vertex{v}).total;
    return vertex_nodes_[v] = add_node(kind, vertex_point(v), valence, total);
  }

  /// The surface point at chart position x of face f; barycentric coordinates at round-off
  /// level are zeroed, so a point on an edge is on it for both faces and the polylines through
  /// it stay connected.
  SurfacePoint chart_point(int f, const Eigen::Vector2d& x) const {
    Eigen::Vector3d bary = barycentric(in_.uv[3 * f], in_.uv[3 * f + 1], in_.uv[3 * f + 2], x);
    for (int i = 0; i < 3; ++i)
      if (std::abs(bary[i]) < kRoundOffBary) bary[i] = 0;
    return face_point(f, face_vertex_indices(in_.mesh, f), bary / bary.sum());
  }

  void add_split(int prong, double param, int node, double back, double forward) {
    if (param == stop(prong).time && stop(prong).kind != ProngStop::Kind::HeadOn) return;   // its end
    auto& list = splits_[static_cast<std::size_t>(prong)];
    for (const Split& s : list)
      if (s.node == node) return;
    list.push_back({param, node, back, forward});
  }

  /// Creates (or finds) the node where prong p stopped and splits the trail it stopped on.
  void place_end(int p) {
    const ProngStop& st = stop(p);
    const auto i = static_cast<std::size_t>(p);
    switch (st.kind) {
      case ProngStop::Kind::Natural: {
        const PathEnd& end = path(p).end;
        end_angle_[i] = end.angle;
        if (end.vertex >= 0) {
          end_node_[i] = vertex_node(end.vertex, end.kind == PathEnd::Kind::Feature ? NodeKind::FeatureHit
                                                                                    : NodeKind::BoundaryHit);
        } else if (end.kind == PathEnd::Kind::Feature) {
          end_node_[i] = feature_hit(end, end_angle_[i]);
        } else {
          end_node_[i] = add_node(NodeKind::BoundaryHit, end.point, 0, M_PI);
          boundary_hits_[end.edge.idx].push_back({end.edge_t, end_node_[i]});
        }
        break;
      }
      case ProngStop::Kind::Crash: {
        if (st.vertex >= 0) {
          end_node_[i] = vertex_node(st.vertex, NodeKind::TJunction);
          end_angle_[i] = st.back;
          add_split(st.struck, st.struck_time, end_node_[i], st.struck_back, st.struck_forward);
          break;
        }
        const ProngStop& other = stop(st.struck);
        const std::pair<int, double> place = trail_place(st.struck, st.struck_time);
        const auto known = crash_nodes_.find(place);
        if (st.struck_time == other.time && other.kind == ProngStop::Kind::Crash)
          end_node_[i] = end_node_[static_cast<std::size_t>(st.struck)];   // meets its end: a crossing
        else if (known != crash_nodes_.end())
          end_node_[i] = known->second;   // met from the other side too: a crossing
        else
          end_node_[i] = crash_nodes_[place] = add_node(NodeKind::TJunction, chart_point(st.face, st.point), 0, 2 * M_PI);
        end_angle_[i] = axis_angle(st.axis + 2);
        add_split(st.struck, st.struck_time, end_node_[i], axis_angle(st.struck_axis + 2), axis_angle(st.struck_axis));
        break;
      }
      case ProngStop::Kind::HeadOn: break;   // joined with its partner into one trail
    }
  }

  /// The trail holding prong p's point at time t, and the point's position along it (a joined
  /// head-on pair is one trail from the lower prong's origin).
  std::pair<int, double> trail_place(int p, double t) const {
    const ProngStop& st = stop(p);
    if (st.kind != ProngStop::Kind::HeadOn || p < st.struck) return {p, t};
    return {st.struck, 2 * st.time - t};
  }

  /// The polyline of prong p's own trail, from its origin to where it stopped.
  std::vector<TrailPoint> own_points(int p) const {
    const ProngStop& st = stop(p);
    std::vector<TrailPoint> pts{{0.0, vertex_point(path(p).start.vertex)}};
    for (const PathPiece& piece : path(p).pieces)
      if (piece.time1() < st.time) pts.push_back({piece.time1(), piece.exit});
    SurfacePoint last;
    if (st.kind == ProngStop::Kind::Natural) last = path(p).end.point;
    else if (st.vertex >= 0) last = vertex_point(st.vertex);
    else last = chart_point(st.face, st.point);
    pts.push_back({st.time, last});
    return pts;
  }

  /// Emits the arcs of prong p's trail (joined with its head-on partner, if any).
  void emit_trail(int p) {
    const ProngStop& st = stop(p);
    if (st.kind == ProngStop::Kind::HeadOn && p > st.struck) return;   // emitted with its partner
    std::vector<TrailPoint> pts = own_points(p);
    std::vector<Split> splits = splits_[static_cast<std::size_t>(p)];
    int end_node = end_node_[static_cast<std::size_t>(p)];
    double end_angle = end_angle_[static_cast<std::size_t>(p)];
    double length = st.time;
    if (st.kind == ProngStop::Kind::HeadOn) {
      const int q = st.struck;
      length = 2 * st.time;
      std::vector<TrailPoint> theirs = own_points(q);
      theirs.pop_back();   // the meeting point, already the last of ours
      for (auto it = theirs.rbegin(); it != theirs.rend(); ++it) pts.push_back({length - it->param, it->point});
      for (const Split& s : splits_[static_cast<std::size_t>(q)])
        splits.push_back({length - s.param, s.node, s.forward, s.back});
      end_node = vertex_node(path(q).start.vertex, NodeKind::Cone);
      end_angle = path(q).start.angle;
    }
    std::sort(splits.begin(), splits.end(), [](const Split& a, const Split& b) { return a.param < b.param; });
    // A node met from both halves of a joined pair (a crossing) splits the trail once.
    splits.erase(std::unique(splits.begin(), splits.end(), [](const Split& a, const Split& b) { return a.node == b.node; }),
                 splits.end());
    SkeletonArc arc;
    arc.from = vertex_node(path(p).start.vertex, NodeKind::Cone);
    arc.from_angle = path(p).start.angle;
    arc.points.push_back(pts.front().point);
    double param0 = 0;
    std::size_t k = 1;
    for (const Split& s : splits) {
      while (k < pts.size() && pts[k].param < s.param) arc.points.push_back(pts[k++].point);
      arc.to = s.node;
      arc.to_angle = s.back;
      arc.points.push_back(s_.nodes[static_cast<std::size_t>(s.node)].point);
      arc.uv_length = s.param - param0;
      s_.arcs.push_back(arc);
      arc = SkeletonArc();
      arc.from = s.node;
      arc.from_angle = s.forward;
      arc.points.push_back(s_.nodes[static_cast<std::size_t>(s.node)].point);
      param0 = s.param;
    }
    while (k < pts.size()) arc.points.push_back(pts[k++].point);
    arc.to = end_node;
    arc.to_angle = end_angle;
    arc.uv_length = length - param0;
    const auto singular_node = [&](int node) {
      const NodeKind kind = s_.nodes[static_cast<std::size_t>(node)].kind;
      return kind == NodeKind::Cone || kind == NodeKind::Corner;
    };
    if (splits.empty() && singular_node(arc.from) && singular_node(arc.to)) arc.kind = ArcKind::Critical;
    s_.arcs.push_back(arc);
  }

  /// Splits boundary loop i at its nodes into boundary arcs, interior on their left.
  void emit_boundary_loop(int i) {
    const Mesh& m = in_.mesh;
    const std::vector<Halfedge> loop = m.boundaryLoop(i);
    struct Station {
      double s;
      SurfacePoint point;
      int node;
    };
    std::vector<Station> stations;
    double s = 0;
    for (auto it = loop.rbegin(); it != loop.rend(); ++it) {
      const Halfedge h = m.twin(*it);   // interior halfedge, walked from tail to head
      const int v = m.tail(h).idx;
      auto vn = vertex_nodes_.find(v);
      stations.push_back({s, vertex_point(v), vn == vertex_nodes_.end() ? -1 : vn->second});
      const double len = (in_.uv[m.next(h).idx] - in_.uv[h.idx]).norm();
      auto hits = boundary_hits_.find(h.idx);
      if (hits != boundary_hits_.end()) {
        auto list = hits->second;
        std::sort(list.begin(), list.end());
        for (const auto& [t, node] : list)
          stations.push_back({s + t * len, s_.nodes[static_cast<std::size_t>(node)].point, node});
      }
      s += len;
    }
    const double loop_length = s;
    auto first = std::find_if(stations.begin(), stations.end(), [](const Station& st) { return st.node >= 0; });
    if (first == stations.end()) {
      stations.front().node = add_node(NodeKind::LoopPoint, stations.front().point, 0,
                                       vertex_fan(m, in_.uv, m.tail(m.twin(loop.back()))).total);
      first = stations.begin();
    }
    std::rotate(stations.begin(), first, stations.end());
    SkeletonArc arc;
    arc.kind = ArcKind::Boundary;
    arc.from = stations.front().node;
    arc.points.push_back(stations.front().point);
    double s0 = stations.front().s;
    for (std::size_t k = 1; k <= stations.size(); ++k) {
      const Station& st = stations[k % stations.size()];
      arc.points.push_back(st.point);
      if (st.node < 0) continue;
      arc.to = st.node;
      arc.from_angle = 0;
      arc.to_angle = s_.nodes[static_cast<std::size_t>(st.node)].total_angle;
      arc.uv_length = wrap_angle(st.s - s0, loop_length);
      if (arc.uv_length == 0) arc.uv_length = loop_length;   // a loop with a single node
      s_.arcs.push_back(arc);
      arc.points.assign(1, st.point);
      arc.from = st.node;
      s0 = st.s;
    }
  }

  /// The node where a prong stops on a feature edge (`end`: on the interior halfedge of its
  /// face), one per point: a prong arriving at the same place from the other side joins it.
  /// The node's frame is the chart of the first arrival's face; `angle` is set to the prong's
  /// backward direction in it.
  int feature_hit(const PathEnd& end, double& angle) {
    const Mesh& m = in_.mesh;
    const Edge e = m.edge(end.edge);
    const double s = m.halfedge(e) == end.edge ? end.edge_t : 1 - end.edge_t;   // along halfedge(e)
    std::vector<EdgeHit>& list = feature_hits_[e.idx];
    for (const EdgeHit& hit : list)
      if (std::abs(hit.s - s) <= kSameHitParameter) {
        angle = wrap_angle(angle + (hit.frame == end.edge ? 0 : in_.quarter_turns[end.edge]) * (M_PI / 2));
        return hit.node;
      }
    list.push_back({s, add_node(NodeKind::FeatureHit, end.point, 0, 2 * M_PI), end.edge});
    return list.back().node;
  }

  /// Fan angle at tail(h) of the direction along interior halfedge h.
  double fan_angle_of(Halfedge h) const {
    const VertexFan fan = vertex_fan(in_.mesh, in_.uv, in_.mesh.tail(h));
    for (std::size_t i = 0; i < fan.corners.size(); ++i)
      if (fan.corners[i] == h) return fan.offset[i];
    throw std::logic_error("internal error: trace: halfedge " + std::to_string(h.idx) + " is not in its tail's fan");
  }

  /// Direction along halfedge h (its axis, snapped) in the frame of a hit node on its edge.
  double along_in_frame(Halfedge h, const EdgeHit& hit) const {
    const Eigen::Vector2d d = in_.uv[in_.mesh.next(h).idx] - in_.uv[h.idx];
    const long q = std::lround(std::atan2(d.y(), d.x()) / (M_PI / 2));
    return axis_angle(static_cast<int>(q) + (hit.frame == h ? 0 : in_.quarter_turns[h]));
  }

  /// A point of a feature chain: a mesh vertex (node or not) or a hit node on an edge, with the
  /// directions back along the chain and onward in the node's frame.
  struct FeatureStation {
    double s;
    SurfacePoint point;
    int node;
    double back, forward;
  };

  /// Emits every feature curve as Feature arcs: the chains of feature edges from each vertex node
  /// on a feature to the next, then the closed curves through no vertex node, split at the hits.
  void emit_feature_curves() {
    if (in_.feature.size() == 0) return;
    const Mesh& m = in_.mesh;
    std::vector<char> walked(static_cast<std::size_t>(m.nEdges()), 0);
    std::vector<int> starts;
    for (const auto& [v, node] : vertex_nodes_)
      if (in_.on_feature(v)) starts.push_back(v);
    for (int v : starts)
      for (Halfedge h : m.outgoingHalfedges(Vertex{v}))
        if (in_.feature_edge(h) && !walked[static_cast<std::size_t>(m.edge(h).idx)]) emit_feature_chain(h, walked);
    for (int e = 0; e < m.nEdges(); ++e)
      if (in_.feature[e] && !walked[static_cast<std::size_t>(e)]) emit_feature_chain(m.halfedge(Edge{e}), walked);
  }

  /// Walks the feature chain from halfedge h0 until a vertex node or back at its start, and emits
  /// its arcs between consecutive nodes (a closed chain without any gets a FeatureLoopPoint).
  void emit_feature_chain(Halfedge h0, std::vector<char>& walked) {
    const Mesh& m = in_.mesh;
    const int v0 = m.tail(h0).idx;
    std::vector<FeatureStation> stations;
    double s = 0, back = 0;
    bool closed = false;
    for (Halfedge h = h0;;) {
      walked[static_cast<std::size_t>(m.edge(h).idx)] = 1;
      const int v = m.tail(h).idx;
      const auto vn = vertex_nodes_.find(v);
      stations.push_back({s, vertex_point(v), vn == vertex_nodes_.end() ? -1 : vn->second, back, fan_angle_of(h)});
      const double length = (in_.uv[m.next(h).idx] - in_.uv[h.idx]).norm();
      const Edge e = m.edge(h);
      auto hits = feature_hits_.find(e.idx);
      if (hits != feature_hits_.end()) {
        std::vector<std::pair<double, EdgeHit>> along;   // parameter along h
        for (const EdgeHit& hit : hits->second) along.push_back({m.halfedge(e) == h ? hit.s : 1 - hit.s, hit});
        std::sort(along.begin(), along.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        for (const auto& [t, hit] : along)
          stations.push_back({s + t * length, s_.nodes[static_cast<std::size_t>(hit.node)].point, hit.node,
                              along_in_frame(m.twin(h), hit), along_in_frame(h, hit)});
      }
      s += length;
      const int w = m.head(h).idx;
      back = fan_angle_of(m.twin(h));
      const auto wn = vertex_nodes_.find(w);
      if (wn != vertex_nodes_.end()) {
        stations.push_back({s, vertex_point(w), wn->second, back, 0});
        break;
      }
      if (w == v0) {
        stations.front().back = back;
        closed = true;
        break;
      }
      Halfedge onward;
      for (Halfedge o : m.outgoingHalfedges(Vertex{w}))
        if (in_.feature_edge(o) && o != m.twin(h)) onward = o;
      if (onward.idx < 0)
        throw std::logic_error("internal error: trace: the feature curve through vertex " + std::to_string(w) +
                               " does not go on, though it is no feature node");
      h = onward;
    }
    if (closed) {   // start at a node, which one is added when the curve has none
      const double loop_length = s;
      auto first = std::find_if(stations.begin(), stations.end(), [](const FeatureStation& st) { return st.node >= 0; });
      if (first == stations.end()) {
        first = stations.begin();
        first->node = vertex_node(v0, NodeKind::FeatureLoopPoint);
      }
      std::rotate(stations.begin(), first, stations.end());
      FeatureStation again = stations.front();
      again.s = stations.front().s + loop_length;
      for (FeatureStation& st : stations)
        if (st.s < stations.front().s) st.s += loop_length;
      stations.push_back(again);
    }
    SkeletonArc arc;
    arc.kind = ArcKind::Feature;
    double s0 = 0;   // position of the arc's start
    for (std::size_t k = 0; k < stations.size(); ++k) {
      const FeatureStation& st = stations[k];
      arc.points.push_back(st.point);
      if (st.node < 0) continue;
      if (k > 0) {
        arc.to = st.node;
        arc.to_angle = st.back;
        arc.uv_length = st.s - s0;
        s_.arcs.push_back(arc);
        arc.points.assign(1, st.point);
      }
      arc.from = st.node;
      arc.from_angle = st.forward;
      s0 = st.s;
    }
  }

  const TraceInput& in_;
  const MotorcycleGraph& g_;
  Skeleton& s_;
  std::map<int, int> vertex_nodes_;
  std::map<std::pair<int, double>, int> crash_nodes_;   // trail_place → node of a crash inside a face
  std::map<int, std::vector<std::pair<double, int>>> boundary_hits_;   // interior halfedge → (t, node)
  std::map<int, std::vector<EdgeHit>> feature_hits_;                    // feature edge → its hit nodes
  std::vector<int> end_node_;
  std::vector<double> end_angle_;
  std::vector<std::vector<Split>> splits_;
};

}  // namespace

void skeleton_graph(const TraceInput& input, const MotorcycleGraph& graph, const std::vector<int>& boundary_features,
                    Skeleton& skeleton) {
  GraphBuilder(input, graph, skeleton).build(boundary_features);
}

}  // namespace rq
