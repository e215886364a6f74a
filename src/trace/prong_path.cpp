// Straight-line tracing of one prong through the uv charts of a seamless map, up to the
// boundary, a singular vertex or a feature curve.
#include "ricciquad/trace/prong_path.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/trace/uv_fan.h"

namespace rq {
namespace {

int sign(double x) { return (x > 0) - (x < 0); }

/// The corner of face f at vertex v.
Halfedge corner_at(const Mesh& mesh, int f, int v) {
  for (int k = 0; k < 3; ++k)
    if (mesh.vertex(Face{f}, k).idx == v) return mesh.halfedge(mesh.corner(Face{f}, k));
  throw NumericalError("trace: face " + std::to_string(f) + " does not contain vertex " + std::to_string(v));
}

/// The fan index of corner c in the fan of its vertex.
int fan_index(const VertexFan& fan, Halfedge c) {
  for (std::size_t i = 0; i < fan.corners.size(); ++i)
    if (fan.corners[i] == c) return static_cast<int>(i);
  return -1;
}

/// The point on the line of level `level` (axis q) on the segment a→b, with its parameter.
Eigen::Vector2d line_crossing(const Eigen::Vector2d& a, const Eigen::Vector2d& b, int q, double level, double& t) {
  const double la = axis_level(a, q), lb = axis_level(b, q);
  t = std::clamp((level - la) / (lb - la), 0.0, 1.0);
  Eigen::Vector2d x = a + t * (b - a);
  if (q % 2 == 0) x.y() = level; else x.x() = level;   // the line's fixed coordinate is exact
  return x;
}

/// Point of the edge of halfedge h (interior, face f) at parameter t from its tail.
SurfacePoint edge_point(const Mesh& mesh, Halfedge h, double t) {
  const int f = mesh.face(h).idx;
  Eigen::Vector3d bary = Eigen::Vector3d::Zero();
  bary[h.idx % 3] = 1 - t;
  bary[mesh.next(h).idx % 3] = t;
  return face_point(f, face_vertex_indices(mesh, f), bary);
}

/// State machine of one trace: at a vertex leaving through a corner, or crossing an edge.
class ProngTracer {
 public:
  ProngTracer(const TraceInput& input, const ProngStart& start, double horizon, long& budget)
      : in_(input), horizon_(horizon), budget_(budget) {
    path_.start = start;
  }

  ProngPath run() {
    corner_ = path_.start.corner;
    axis_ = path_.start.axis;
    origin_ = axis_along(in_.uv[corner_.idx], axis_);
    const Mesh& m = in_.mesh;
    for (;;) {   // at a vertex, leaving through corner_ along axis_
      if (time_ > horizon_) return finish_horizon();
      consume();
      const Eigen::Vector2d& p0 = in_.uv[corner_.idx];
      const Eigen::Vector2d& p1 = in_.uv[m.next(corner_).idx];
      const Eigen::Vector2d& p2 = in_.uv[m.prev(corner_).idx];
      PathPiece piece = open_piece(m.face(corner_).idx, axis_, axis_level(p0, axis_), p0);
      if (axis_side(p1 - p0, axis_) == 0) {   // runs exactly along the edge to the next vertex
        piece.edge = corner_;
        if (!arrive(&piece, p1, m.head(corner_).idx, m.face(corner_).idx, axis_)) return path_;
        continue;
      }
      const Halfedge h = m.next(corner_);   // the opposite edge: its ends lie strictly on both sides
      double t = 0;
      const Eigen::Vector2d x = line_crossing(p1, p2, axis_, piece.level, t);
      close_piece(piece, x, edge_point(m, h, t), -1);
      if (!cross_edges(h, t, x)) return path_;
    }
  }

 private:
  /// Crosses edges from the exit point x (parameter t on interior halfedge h) until the line
  /// reaches a vertex (returns true with corner_/axis_ set to go on) or the path ends (false).
  bool cross_edges(Halfedge h, double t, Eigen::Vector2d x) {
    const Mesh& m = in_.mesh;
    int axis = axis_;
    for (;;) {
      const Halfedge tw = m.twin(h);
      if (m.isBoundary(tw) || in_.feature_edge(h)) {
        finish_on_edge(h, t, axis);
        return false;
      }
      const int next_axis = (axis + in_.quarter_turns[h]) % 4;
      const Eigen::Vector2d& a = in_.uv[m.next(tw).idx];   // tail(h) in the next chart
      const Eigen::Vector2d& b = in_.uv[tw.idx];           // head(h) in the next chart
      double level = axis_level(x, axis);
      Eigen::Vector2d xg = x;
      if (in_.cut.is_cut[m.edge(h)]) {   // re-express the crossing point by the transition
        xg = a + t * (b - a);
        const double la = axis_level(a, next_axis), lb = axis_level(b, next_axis);
        level = std::clamp(axis_level(xg, next_axis), std::min(la, lb), std::max(la, lb));
        if (next_axis % 2 == 0) xg.y() = level; else xg.x() = level;
        origin_ = axis_along(xg, next_axis) - time_;
      }
      axis = next_axis;
      const int side_a = sign(axis_level(a, axis) - level);
      const int side_b = sign(axis_level(b, axis) - level);
      const int g = m.face(tw).idx;
      if (side_a == 0 || side_b == 0) {   // the crossing is exactly an end of the edge
        const Halfedge at = side_a == 0 ? m.next(tw) : tw;
        return arrive(nullptr, in_.uv[at.idx], m.tail(at).idx, g, axis);
      }
      if (time_ > horizon_) {
        finish_horizon();
        return false;
      }
      consume();
      const Halfedge hz = m.prev(tw);   // corner at the third vertex z
      const Eigen::Vector2d& z = in_.uv[hz.idx];
      const int side_z = sign(axis_level(z, axis) - level);
      PathPiece piece = open_piece(g, axis, level, xg);
      if (side_z == 0) return arrive(&piece, z, m.tail(hz).idx, g, axis);
      h = side_z == side_b ? m.next(tw) : hz;   // exit through edge x–z or z–y
      x = line_crossing(in_.uv[h.idx], in_.uv[m.next(h).idx], axis, level, t);
      close_piece(piece, x, edge_point(m, h, t), -1);
    }
  }

  void consume() {
    if (--budget_ < 0)
      throw NumericalError("trace: the separatrix from vertex " + std::to_string(path_.start.vertex) +
                           " did not stop within the face-crossing cap; the seamless map is probably not "
                           "valid (a motorcycle graph on a seamless map always stops)");
  }

  PathPiece open_piece(int face, int axis, double level, const Eigen::Vector2d& entry) {
    PathPiece piece;
    piece.face = face;
    piece.axis = axis;
    piece.level = level;
    piece.along0 = axis_along(entry, axis);
    piece.origin = origin_;
    return piece;
  }

  void close_piece(PathPiece& piece, const Eigen::Vector2d& exit, const SurfacePoint& point, int vertex) {
    piece.along1 = axis_along(exit, piece.axis);
    if (piece.along1 < piece.along0)
      throw NumericalError("trace: the separatrix from vertex " + std::to_string(path_.start.vertex) +
                           " runs backwards in face " + std::to_string(piece.face) +
                           "; the seamless map is not locally injective there");
    piece.exit = point;
    piece.exit_vertex = vertex;
    time_ = piece.time1();
    path_.pieces.push_back(piece);
  }

  /// Ends `piece` (or, when null, the previous piece, whose crossing hit the vertex exactly) at
  /// vertex v of face g, moving along `axis` in g's chart. Returns false when the path ends
  /// there, else sets corner_/axis_ to go straight on through v.
  bool arrive(PathPiece* piece, const Eigen::Vector2d& v_uv, int v, int g, int axis) {
    const VertexFan fan = vertex_fan(in_.mesh, in_.uv, Vertex{v});
    const double back = fan_angle(in_.uv, in_.mesh, fan, fan_index(fan, corner_at(in_.mesh, g, v)),
                                  axis_vector(axis + 2));
    const bool stops = in_.stops_at(v);
    double forward = 0;
    FanDirection next;
    if (!stops) {
      forward = wrap_angle(back + M_PI, fan.total);
      next = locate_fan_direction(in_.mesh, in_.uv, fan, forward);
    }
    if (piece) {
      piece->exit_back = back;
      piece->exit_forward = forward;
      close_piece(*piece, v_uv, vertex_point(v), v);
    } else {
      PathPiece& last = path_.pieces.back();
      last.exit = vertex_point(v);
      last.exit_vertex = v;
      last.exit_back = back;
      last.exit_forward = forward;
    }
    if (stops) {
      path_.end.kind = in_.singular(v) ? PathEnd::Kind::Node
                       : fan.boundary  ? PathEnd::Kind::Boundary
                                       : PathEnd::Kind::Feature;
      path_.end.time = time_;
      path_.end.point = vertex_point(v);
      path_.end.vertex = v;
      path_.end.angle = back;
      return false;
    }
    if (next.axis != axis || in_.uv[next.corner.idx] != in_.uv[corner_at(in_.mesh, g, v).idx])
      origin_ = axis_along(in_.uv[next.corner.idx], next.axis) - time_;   // another chart beyond v
    corner_ = next.corner;
    axis_ = next.axis;
    return true;
  }

  /// Ends the path where it meets the boundary or feature edge of h (its face's halfedge) at
  /// parameter t, moving along `axis`: the backward direction from the boundary edge's
  /// direction, or on a feature edge in the chart of face(h).
  void finish_on_edge(Halfedge h, double t, int axis) {
    const bool boundary = in_.mesh.isBoundary(in_.mesh.twin(h));
    const Eigen::Vector2d dir = in_.uv[in_.mesh.next(h).idx] - in_.uv[h.idx];
    path_.end.kind = boundary ? PathEnd::Kind::Boundary : PathEnd::Kind::Feature;
    path_.end.time = time_;
    path_.end.point = edge_point(in_.mesh, h, t);
    path_.end.edge = h;
    path_.end.edge_t = t;
    path_.end.angle = wrap_angle((axis + 2) * (M_PI / 2) - (boundary ? std::atan2(dir.y(), dir.x()) : 0.0));
  }

  ProngPath finish_horizon() {
    path_.end.kind = PathEnd::Kind::Horizon;
    path_.end.time = time_;
    return path_;
  }

  const TraceInput& in_;
  double horizon_;
  long& budget_;
  ProngPath path_;
  double time_ = 0;     // uv length travelled so far
  double origin_ = 0;   // the prong's origin in the current chart (see PathPiece::origin)
  Halfedge corner_;
  int axis_ = 0;
};

}  // namespace

bool TraceInput::singular(int v) const {
  return valence[v] != (mesh.isBoundary(Vertex{v}) ? 2 : 4) || (!seed.empty() && seed[static_cast<std::size_t>(v)]);
}

bool TraceInput::on_feature(int v) const {
  return !feature_vertex.empty() && feature_vertex[static_cast<std::size_t>(v)] != FeatureVertex::None;
}

bool TraceInput::feature_node(int v) const {
  return !feature_vertex.empty() && feature_vertex[static_cast<std::size_t>(v)] == FeatureVertex::Node;
}

bool TraceInput::feature_edge(Halfedge h) const { return feature.size() > 0 && feature[mesh.edge(h)] != 0; }

bool TraceInput::stops_at(int v) const { return singular(v) || mesh.isBoundary(Vertex{v}) || on_feature(v); }

ProngPath trace_prong(const TraceInput& input, const ProngStart& start, double horizon, long& budget) {
  return ProngTracer(input, start, horizon, budget).run();
}

}  // namespace rq
