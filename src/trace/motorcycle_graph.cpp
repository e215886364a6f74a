// Motorcycle graph of the prongs: collision candidates per face, resolved in time order.
#include "ricciquad/trace/motorcycle_graph.h"

#include <algorithm>
#include <limits>
#include <map>
#include <queue>

#include "ricciquad/trace/robust_predicates.h"
#include "ricciquad/trace/uv_fan.h"

namespace rq {
namespace {

constexpr double kAlive = std::numeric_limits<double>::infinity();

/// A piece of a path expressed in the chart of one face (along-edge pieces appear in both).
struct PieceRef {
  int prong = -1, piece = -1, axis = 0;
  double level = 0, along0 = 0, along1 = 0, time0 = 0;
  double time_at(double along) const { return time0 + (along - along0); }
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
using EventQueue = std::priority_queue<Event, std::vector<Event>, std::greater<Event>>;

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
                         piece.along1, piece.time0};
      lists[static_cast<std::size_t>(piece.face)].push_back(ref);
      if (piece.edge.idx < 0 || m.isBoundary(m.edge(piece.edge))) continue;
      const Halfedge tw = m.twin(piece.edge);   // the same edge seen from the other face
      PieceRef other = ref;
      other.axis = (piece.axis + chart_rotation(m, in.uv, in.cut, piece.edge)) % 4;
      other.level = axis_level(in.uv[m.next(tw).idx], other.axis);
      other.along0 = axis_along(in.uv[m.next(tw).idx], other.axis);
      other.along1 = axis_along(in.uv[tw.idx], other.axis);
      lists[static_cast<std::size_t>(m.face(tw).idx)].push_back(other);
    }
  return lists;
}

/// Collision candidates of two pieces in face f: a perpendicular crossing inside the closed
/// triangle (vertices excluded: they are handled by vertex visits; edge points counted once,
/// in the lower-index face), or the meeting point of two head-on collinear pieces.
void pair_candidates(const TraceInput& in, int f, const PieceRef& A, const PieceRef& B, EventQueue& queue) {
  if (A.prong == B.prong && A.piece == B.piece) return;
  Event e;
  e.stop.face = f;
  if (A.axis % 2 == B.axis % 2) {
    if (A.axis == B.axis || A.level != B.level || A.prong == B.prong) return;
    const double x = (B.time0 - B.along0 - A.time0 + A.along0) / 2;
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
  const bool a_crashes = ta > tb || (ta == tb && A.prong > B.prong);
  const PieceRef& crasher = a_crashes ? A : B;
  const PieceRef& struck = a_crashes ? B : A;
  e.time = a_crashes ? ta : tb;
  e.priority = 2;
  e.prong = crasher.prong;
  e.stop.kind = ProngStop::Kind::Crash;
  e.stop.struck = struck.prong;
  e.stop.struck_time = a_crashes ? tb : ta;
  e.stop.point = X;
  e.stop.axis = crasher.axis;
  e.stop.struck_axis = struck.axis;
  queue.push(e);
}

/// A prong passing a regular vertex.
struct Visit {
  int prong;
  double time, back, forward;
};

/// Crash candidates at vertices passed by two trails: the later one stops there.
void vertex_candidates(const TraceInput& in, const std::vector<ProngPath>& paths, EventQueue& queue) {
  std::map<int, std::vector<Visit>> visits;
  for (std::size_t p = 0; p < paths.size(); ++p)
    for (const PathPiece& piece : paths[p].pieces)
      if (piece.exit_vertex >= 0 && !in.singular(piece.exit_vertex) && !in.mesh.isBoundary(Vertex{piece.exit_vertex}))
        visits[piece.exit_vertex].push_back({static_cast<int>(p), piece.time1(), piece.exit_back, piece.exit_forward});
  for (const auto& [vertex, list] : visits)
    for (std::size_t i = 0; i < list.size(); ++i)
      for (std::size_t j = i + 1; j < list.size(); ++j) {
        const bool i_crashes = list[i].time > list[j].time ||
                               (list[i].time == list[j].time && list[i].prong > list[j].prong);
        const Visit& crasher = i_crashes ? list[i] : list[j];
        const Visit& struck = i_crashes ? list[j] : list[i];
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
}

/// Prongs running head-on along the line of a prong that stopped at X must stop at X too.
void endpoint_candidates(const std::vector<PieceRef>& face_list, const Event& applied, EventQueue& queue) {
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

/// Resolves all candidates up to `horizon`; returns whether every prong stopped.
bool resolve(const TraceInput& in, MotorcycleGraph& graph, double horizon) {
  const std::size_t n = graph.paths.size();
  const auto lists = pieces_by_face(in, graph.paths);
  EventQueue queue;
  for (std::size_t f = 0; f < lists.size(); ++f)
    for (std::size_t i = 0; i < lists[f].size(); ++i)
      for (std::size_t j = i + 1; j < lists[f].size(); ++j)
        pair_candidates(in, static_cast<int>(f), lists[f][i], lists[f][j], queue);
  vertex_candidates(in, graph.paths, queue);
  for (std::size_t p = 0; p < n; ++p)
    if (graph.paths[p].end.kind != PathEnd::Kind::Horizon) {
      Event e;
      e.time = graph.paths[p].end.time;
      e.priority = 1;
      e.prong = static_cast<int>(p);
      queue.push(e);
    }
  std::vector<double> stop_time(n, kAlive);
  graph.stops.assign(n, ProngStop());
  while (!queue.empty()) {
    const Event e = queue.top();
    queue.pop();
    if (e.time > horizon) break;
    const auto p = static_cast<std::size_t>(e.prong);
    if (stop_time[p] != kAlive) continue;
    if (e.stop.kind == ProngStop::Kind::HeadOn) {
      const auto q = static_cast<std::size_t>(e.stop.struck);
      if (stop_time[q] != kAlive) continue;
      stop_time[p] = stop_time[q] = e.time;
      graph.stops[p] = e.stop;
      graph.stops[q] = e.stop;
      graph.stops[q].struck = e.prong;
      std::swap(graph.stops[q].axis, graph.stops[q].struck_axis);
      graph.stops[p].time = graph.stops[q].time = e.time;
      continue;
    }
    if (e.stop.kind == ProngStop::Kind::Crash && stop_time[static_cast<std::size_t>(e.stop.struck)] < e.stop.struck_time)
      continue;   // the struck prong never got there
    stop_time[p] = e.time;
    graph.stops[p] = e.stop;
    graph.stops[p].time = e.time;
    if (e.stop.kind == ProngStop::Kind::Crash && e.stop.face >= 0)
      endpoint_candidates(lists[static_cast<std::size_t>(e.stop.face)], e, queue);
  }
  return std::none_of(stop_time.begin(), stop_time.end(), [](double t) { return t == kAlive; });
}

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
    if (resolve(input, graph, horizon)) return graph;
    horizon *= 2;
  }
}

}  // namespace rq
