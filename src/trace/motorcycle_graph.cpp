// Motorcycle graph of the prongs: collision candidates per face, resolved in time order.
#include "ricciquad/trace/motorcycle_graph.h"

#include <algorithm>
#include <limits>
#include <map>
#include <optional>
#include <queue>

#include "ricciquad/trace/robust_predicates.h"
#include "ricciquad/trace/uv_fan.h"

namespace rq {
namespace {

constexpr double kAlive = std::numeric_limits<double>::infinity();

/// A piece of a path expressed in the chart of one face (along-edge pieces appear in both).
struct PieceRef {
  int prong = -1, piece = -1, axis = 0;
  double level = 0, along0 = 0, along1 = 0, origin = 0;
  double time_at(double along) const { return along - origin; }
};

/// A candidate stop; HeadOn sorts before Natural before Crash at equal times.
struct Event {
  double time = 0;
  int priority = 0;
  int prong = -1;
  ProngStop stop;
  bool operator>(const Event& o) const {
    if (time != o.time) return time > o.time;
    if (priority != o.priority) return priority > o.priority;
    return prong > o.prong;
  }
};

/// The pending candidates in time order, plus every crash candidate of each prong (to find
/// the trail a head-on pair meets on when their meeting is an exact tie).
class Candidates {
 public:
  explicit Candidates(std::size_t prongs) : by_prong_(prongs) {}
  void push(const Event& e) {
    queue_.push(e);
    if (e.stop.kind == ProngStop::Kind::Crash) by_prong_[static_cast<std::size_t>(e.prong)].push_back(e);
  }
  bool empty() const { return queue_.empty(); }
  Event pop() {
    Event e = queue_.top();
    queue_.pop();
    return e;
  }
  const std::vector<Event>& crashes_of(int p) const { return by_prong_[static_cast<std::size_t>(p)]; }

 private:
  std::priority_queue<Event, std::vector<Event>, std::greater<Event>> queue_;
  std::vector<std::vector<Event>> by_prong_;
};

/// The point of the line (axis, level) at coordinate `along`.
Eigen::Vector2d line_point(int axis, double level, double along) {
  const Eigen::Vector2d a = axis_vector(axis);
  Eigen::Vector2d p = along * a;
  if (axis % 2 == 0) p.y() = level; else p.x() = level;
  return p;
}

/// Every path piece, listed per face in that face's chart.
std::vector<std::vector<PieceRef>> pieces_by_face(const TraceInput& in, const std::vector<ProngPath>& paths) {
  const Mesh& m = in.mesh;
  std::vector<std::vector<PieceRef>> lists(static_cast<std::size_t>(m.nFaces()));
  for (std::size_t p = 0; p < paths.size(); ++p)
    for (std::size_t k = 0; k < paths[p].pieces.size(); ++k) {
      const PathPiece& piece = paths[p].pieces[k];
      const PieceRef ref{static_cast<int>(p), static_cast<int>(k), piece.axis, piece.level, piece.along0,
                         piece.along1, piece.origin};
      lists[static_cast<std::size_t>(piece.face)].push_back(ref);
      if (piece.edge.idx < 0 || m.isBoundary(m.edge(piece.edge))) continue;
      const Halfedge tw = m.twin(piece.edge);   // the same edge seen from the other face
      PieceRef other = ref;
      other.axis = (piece.axis + in.quarter_turns[piece.edge]) % 4;
      other.level = axis_level(in.uv[m.next(tw).idx], other.axis);
      other.along0 = axis_along(in.uv[m.next(tw).idx], other.axis);
      other.along1 = axis_along(in.uv[tw.idx], other.axis);
      if (other.axis != ref.axis || other.along0 != ref.along0) other.origin = other.along0 - piece.time0();
      lists[static_cast<std::size_t>(m.face(tw).idx)].push_back(other);
    }
  return lists;
}

/// Queues "crasher stops at X (chart of face f) on the trail of struck".
void push_crash(Candidates& queue, const PieceRef& crasher, const PieceRef& struck, double t, double t_struck, int f,
                const Eigen::Vector2d& X) {
  Event e;
  e.time = t;
  e.priority = 2;
  e.prong = crasher.prong;
  e.stop.kind = ProngStop::Kind::Crash;
  e.stop.struck = struck.prong;
  e.stop.struck_time = t_struck;
  e.stop.face = f;
  e.stop.point = X;
  e.stop.axis = crasher.axis;
  e.stop.struck_axis = struck.axis;
  queue.push(e);
}

/// Collision candidates of two pieces in face f: a perpendicular crossing inside the closed
/// triangle (vertices excluded: they are handled by vertex visits; edge points counted once,
/// in the lower-index face), or the meeting point of two head-on collinear pieces.
void pair_candidates(const TraceInput& in, int f, const PieceRef& A, const PieceRef& B, Candidates& queue) {
  if (A.prong == B.prong && A.piece == B.piece) return;
  Event e;
  e.stop.face = f;
  if (A.axis % 2 == B.axis % 2) {
    if (A.axis == B.axis || A.level != B.level || A.prong == B.prong) return;
    const double x = (A.origin - B.origin) / 2;   // where A.along − A.origin == −A.along − B.origin
    if (x < A.along0 || x > A.along1 || -x < B.along0 || -x > B.along1) return;
    e.time = A.time_at(x);
    e.priority = 0;
    e.prong = std::min(A.prong, B.prong);
    e.stop.kind = ProngStop::Kind::HeadOn;
    e.stop.struck = std::max(A.prong, B.prong);
    e.stop.point = line_point(A.axis, A.level, x);
    e.stop.axis = A.prong < B.prong ? A.axis : B.axis;
    e.stop.struck_axis = A.prong < B.prong ? B.axis : A.axis;
    queue.push(e);
    return;
  }
  const Eigen::Vector2d X = A.axis % 2 == 0 ? Eigen::Vector2d(B.level, A.level) : Eigen::Vector2d(A.level, B.level);
  int zeros = 0, zero_edge = -1;
  for (int k = 0; k < 3; ++k) {
    const int o = orient2d(in.uv[3 * f + k], in.uv[3 * f + (k + 1) % 3], X);
    if (o < 0) return;
    if (o == 0) ++zeros, zero_edge = k;
  }
  if (zeros >= 2) return;
  if (zeros == 1) {
    const Halfedge tw = in.mesh.twin(Halfedge{3 * f + zero_edge});
    if (!in.mesh.isBoundary(tw) && in.mesh.face(tw).idx < f) return;
  }
  const double ta = A.time_at(axis_along(X, A.axis)), tb = B.time_at(axis_along(X, B.axis));
  // The later one stops; on an exact tie both candidates go in, and whichever is applied first
  // invalidates the other (see Resolver::reached), consistently with head-on joins.
  if (ta >= tb) push_crash(queue, A, B, ta, tb, f, X);
  if (tb >= ta) push_crash(queue, B, A, tb, ta, f, X);
}

/// A prong passing a regular vertex.
struct Visit {
  int prong;
  double time, back, forward;
};

using VisitMap = std::map<int, std::vector<Visit>>;

/// Every passage of a prong through a vertex it does not stop at (regular, interior, on no
/// feature): where prongs stop, the graph has a node anyway.
VisitMap vertex_visits(const TraceInput& in, const std::vector<ProngPath>& paths) {
  VisitMap visits;
  for (std::size_t p = 0; p < paths.size(); ++p)
    for (const PathPiece& piece : paths[p].pieces)
      if (piece.exit_vertex >= 0 && !in.stops_at(piece.exit_vertex))
        visits[piece.exit_vertex].push_back({static_cast<int>(p), piece.time1(), piece.exit_back, piece.exit_forward});
  return visits;
}

/// Queues "crasher stops at vertex on the trail of struck".
void push_vertex_crash(Candidates& queue, int vertex, const Visit& crasher, const Visit& struck) {
  Event e;
  e.time = crasher.time;
  e.priority = 2;
  e.prong = crasher.prong;
  e.stop.kind = ProngStop::Kind::Crash;
  e.stop.struck = struck.prong;
  e.stop.struck_time = struck.time;
  e.stop.vertex = vertex;
  e.stop.back = crasher.back;
  e.stop.struck_back = struck.back;
  e.stop.struck_forward = struck.forward;
  queue.push(e);
}

/// Crash candidates at vertices passed by two trails: the later one stops there.
void vertex_candidates(const VisitMap& visits, Candidates& queue) {
  for (const auto& [vertex, list] : visits)
    for (std::size_t i = 0; i < list.size(); ++i)
      for (std::size_t j = i + 1; j < list.size(); ++j) {
        if (list[i].time >= list[j].time) push_vertex_crash(queue, vertex, list[i], list[j]);
        if (list[j].time >= list[i].time) push_vertex_crash(queue, vertex, list[j], list[i]);
      }
}

/// Prongs running head-on along the line of a prong that stopped at X must stop at X too.
void endpoint_candidates(const std::vector<PieceRef>& face_list, const Event& applied, Candidates& queue) {
  const ProngStop& s = applied.stop;
  const double level = axis_level(s.point, s.axis);
  for (const PieceRef& R : face_list) {
    if (R.prong == applied.prong || R.axis % 2 != s.axis % 2 || R.axis == s.axis || R.level != level) continue;
    const double along = axis_along(s.point, R.axis);
    if (along < R.along0 || along > R.along1) continue;
    const double t = R.time_at(along);
    if (t <= applied.time) continue;
    Event e;
    e.time = t;
    e.priority = 2;
    e.prong = R.prong;
    e.stop.kind = ProngStop::Kind::Crash;
    e.stop.struck = applied.prong;
    e.stop.struck_time = applied.time;
    e.stop.face = s.face;
    e.stop.point = s.point;
    e.stop.axis = R.axis;
    e.stop.struck_axis = s.axis;
    queue.push(e);
  }
}

/// Applies the candidates in time order (Eppstein et al.'s event simulation).
class Resolver {
 public:
  Resolver(const TraceInput& in, MotorcycleGraph& graph)
      : in_(in), graph_(graph), lists_(pieces_by_face(in, graph.paths)), visits_(vertex_visits(in, graph.paths)),
        stop_time_(graph.paths.size(), kAlive) {}

  /// Resolves all candidates up to `horizon`; returns whether every prong stopped.
  bool run(double horizon) {
    Candidates queue(graph_.paths.size());
    for (std::size_t f = 0; f < lists_.size(); ++f)
      for (std::size_t i = 0; i < lists_[f].size(); ++i)
        for (std::size_t j = i + 1; j < lists_[f].size(); ++j)
          pair_candidates(in_, static_cast<int>(f), lists_[f][i], lists_[f][j], queue);
    vertex_candidates(visits_, queue);
    for (std::size_t p = 0; p < graph_.paths.size(); ++p)
      if (graph_.paths[p].end.kind != PathEnd::Kind::Horizon) {
        Event e;
        e.time = graph_.paths[p].end.time;
        e.priority = 1;
        e.prong = static_cast<int>(p);
        queue.push(e);
      }
    graph_.stops.assign(graph_.paths.size(), ProngStop());
    while (!queue.empty()) {
      const Event e = queue.pop();
      if (e.time > horizon) break;
      if (stop_time_[static_cast<std::size_t>(e.prong)] != kAlive) continue;
      if (e.stop.kind == ProngStop::Kind::HeadOn) {
        head_on(e, queue);
        continue;
      }
      if (e.stop.kind == ProngStop::Kind::Crash && !reached(e.stop.struck, e.stop.struck_time, e.prong)) continue;
      if (e.stop.kind == ProngStop::Kind::Crash) apply_crash(e, queue);
      else apply(e.prong, e.stop, e.time);
    }
    return std::none_of(stop_time_.begin(), stop_time_.end(), [](double t) { return t == kAlive; });
  }

 private:
  /// Whether prong q's trail covers its own time t for the crasher: it had not stopped before
  /// t (and did not end there on the crasher's own trail), or it joined a head-on partner at
  /// τ, whose trail covers q's line up to 2τ.
  bool reached(int q, double t, int crasher) const {
    const double stop = stop_time_[static_cast<std::size_t>(q)];
    const ProngStop& s = graph_.stops[static_cast<std::size_t>(q)];
    if (stop > t) return true;
    if (stop == t) return !(s.kind == ProngStop::Kind::Crash && s.struck == crasher);
    return s.kind == ProngStop::Kind::HeadOn && t <= 2 * stop;
  }

  void apply(int p, ProngStop stop, double time) {
    stop.time = time;
    stop_time_[static_cast<std::size_t>(p)] = time;
    graph_.stops[static_cast<std::size_t>(p)] = stop;
  }

  /// Joins a head-on pair where it meets — unless, on an exact tie, a third trail passes the
  /// meeting point at that very time: then both stop on that trail (a crossing), which keeps
  /// the graph consistent however the tie is ordered.
  void head_on(const Event& e, Candidates& queue) {
    const int p = e.prong, q = e.stop.struck;
    if (stop_time_[static_cast<std::size_t>(q)] != kAlive) return;
    const std::optional<Event> mine = tie_blocker(p, q, e.time, -1, queue);
    const std::optional<Event> theirs = tie_blocker(q, p, e.time, mine ? mine->stop.struck : -1, queue);
    if (mine || theirs) {   // copies: applying one crash may queue more candidates
      for (const std::optional<Event>& b : {mine, theirs})
        if (b) apply_crash(*b, queue);
      return;
    }
    ProngStop other = e.stop;
    other.struck = p;
    std::swap(other.axis, other.struck_axis);
    apply(p, e.stop, e.time);
    apply(q, other, e.time);
  }

  /// A crash candidate of p, no later than `time`, on a trail (other than the partner's, and
  /// equal to `only` when given) that is there and did not itself end on the pair's line.
  std::optional<Event> tie_blocker(int p, int partner, double time, int only, const Candidates& queue) const {
    for (const Event& c : queue.crashes_of(p))
      if (c.time <= time && c.stop.struck != partner && c.stop.struck != p && (only < 0 || c.stop.struck == only) &&
          reached(c.stop.struck, c.stop.struck_time, p) && reached(c.stop.struck, c.stop.struck_time, partner))
        return c;
    return std::nullopt;
  }

  void apply_crash(const Event& e, Candidates& queue) {
    apply(e.prong, e.stop, e.time);
    if (e.stop.face >= 0) endpoint_candidates(lists_[static_cast<std::size_t>(e.stop.face)], e, queue);
  }

  const TraceInput& in_;
  MotorcycleGraph& graph_;
  std::vector<std::vector<PieceRef>> lists_;
  VisitMap visits_;
  std::vector<double> stop_time_;
};

}  // namespace

MotorcycleGraph motorcycle_graph(const TraceInput& input, const std::vector<ProngStart>& starts, long budget,
                                 double initial_horizon) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(kAlive), hi = -lo;
  for (const Eigen::Vector2d& p : input.uv.raw()) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  double horizon = initial_horizon > 0 ? initial_horizon : (hi - lo).norm() > 0 ? (hi - lo).norm() : 1.0;
  MotorcycleGraph graph;
  for (;;) {
    long round_budget = budget;
    graph.paths.clear();
    for (const ProngStart& s : starts) graph.paths.push_back(trace_prong(input, s, horizon, round_budget));
    if (Resolver(input, graph).run(horizon)) return graph;
    horizon *= 2;
  }
}

}  // namespace rq
