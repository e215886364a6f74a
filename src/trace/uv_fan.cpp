// Axis directions, chart rotations and vertex fans of a seamless map.
#include "ricciquad/trace/uv_fan.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/trace/robust_predicates.h"

namespace rq {
namespace {

constexpr double kQuarter = M_PI / 2;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
int sign(double x) { return (x > 0) - (x < 0); }
int wrap4(long q) { return static_cast<int>(((q % 4) + 4) % 4); }

}  // namespace

double wrap_angle(double a, double total) {
  a = std::fmod(a, total);
  return a < 0 ? a + total : a;
}

Eigen::Vector2d axis_vector(int q) {
  switch (wrap4(q)) {
    case 0: return {1, 0};
    case 1: return {0, 1};
    case 2: return {-1, 0};
    default: return {0, -1};
  }
}

double axis_level(const Eigen::Vector2d& p, int q) { return wrap4(q) % 2 == 0 ? p.y() : p.x(); }

double axis_along(const Eigen::Vector2d& p, int q) {
  switch (wrap4(q)) {
    case 0: return p.x();
    case 1: return p.y();
    case 2: return -p.x();
    default: return -p.y();
  }
}

int axis_side(const Eigen::Vector2d& e, int q) {
  switch (wrap4(q)) {   // cross(e, a) for the four unit axes
    case 0: return sign(-e.y());
    case 1: return sign(e.x());
    case 2: return sign(e.y());
    default: return sign(-e.x());
  }
}

bool axis_in_wedge(const Eigen::Vector2d& e1, const Eigen::Vector2d& e2, int q) {
  // Left of (or along) e1 and strictly right of e2; for a convex wedge this also excludes −e1.
  return axis_side(e1, q) >= 0 && axis_side(e2, q) < 0;
}

VertexFan vertex_fan(const Mesh& mesh, const CornerData<Eigen::Vector2d>& uv, Vertex v) {
  VertexFan fan;
  fan.vertex = v.idx;
  fan.boundary = mesh.isBoundary(v);
  fan.corners = mesh.outgoingHalfedges(v);
  for (Halfedge c : fan.corners) {
    const Eigen::Vector2d& p = uv[c.idx];
    const Eigen::Vector2d& a = uv[mesh.next(c).idx];
    const Eigen::Vector2d& b = uv[mesh.prev(c).idx];
    if (orient2d(p, a, b) <= 0)
      throw NumericalError("trace: the seamless map has an inverted or degenerate triangle " +
                           std::to_string(mesh.face(c).idx) + " at vertex " + std::to_string(v.idx) +
                           "; separatrices can only be traced on a locally injective map");
    const double angle = std::atan2(cross(a - p, b - p), (a - p).dot(b - p));
    fan.offset.push_back(fan.total);
    fan.angle.push_back(angle);
    fan.total += angle;
  }
  return fan;
}

double fan_angle(const CornerData<Eigen::Vector2d>& uv, const Mesh& mesh, const VertexFan& fan, int i,
                 const Eigen::Vector2d& dir) {
  const Halfedge c = fan.corners[static_cast<std::size_t>(i)];
  const Eigen::Vector2d e1 = uv[mesh.next(c).idx] - uv[c.idx];
  return fan.offset[static_cast<std::size_t>(i)] + std::atan2(cross(e1, dir), e1.dot(dir));
}

/// How far (radians) a direction may miss every wedge and still be taken as along an edge.
constexpr double kEdgeDirectionSlack = 1e-9;

FanDirection locate_fan_direction(const Mesh& mesh, const CornerData<Eigen::Vector2d>& uv, const VertexFan& fan,
                                  double theta) {
  const double slack = kQuarter / 4;   // only preselects corners; membership is exact below
  const int shifts = fan.boundary ? 1 : 3;
  const double shift_by[3] = {0.0, -fan.total, fan.total};
  for (int s = 0; s < shifts; ++s) {
    const double t = theta + shift_by[s];
    for (std::size_t i = 0; i < fan.corners.size(); ++i) {
      if (t < fan.offset[i] - slack || t > fan.offset[i] + fan.angle[i] + slack) continue;
      const Halfedge c = fan.corners[i];
      const Eigen::Vector2d e1 = uv[mesh.next(c).idx] - uv[c.idx];
      const Eigen::Vector2d e2 = uv[mesh.prev(c).idx] - uv[c.idx];
      const double chart_angle = std::atan2(e1.y(), e1.x()) + (t - fan.offset[i]);
      const int q = wrap4(std::lround(chart_angle / kQuarter));
      if (axis_in_wedge(e1, e2, q)) return {static_cast<int>(i), c, q};
    }
  }
  // A direction along an edge between two charts (a cut edge) can fall just outside both wedges
  // by the rounding of the transition; it belongs to the corner whose wedge it misses least.
  int nearest = -1, nearest_axis = 0;
  double nearest_miss = kEdgeDirectionSlack;
  for (int s = 0; s < shifts; ++s) {
    const double t = theta + shift_by[s];
    for (std::size_t i = 0; i < fan.corners.size(); ++i) {
      const double miss = std::max({fan.offset[i] - t, t - fan.offset[i] - fan.angle[i], 0.0});
      if (miss >= nearest_miss) continue;
      const Eigen::Vector2d e1 = uv[mesh.next(fan.corners[i]).idx] - uv[fan.corners[i].idx];
      nearest = static_cast<int>(i);
      nearest_miss = miss;
      nearest_axis = wrap4(std::lround((std::atan2(e1.y(), e1.x()) + (t - fan.offset[i])) / kQuarter));
    }
  }
  if (nearest >= 0) return {nearest, fan.corners[static_cast<std::size_t>(nearest)], nearest_axis};
  throw NumericalError("trace: no face around vertex " + std::to_string(fan.vertex) +
                       " holds the separatrix direction at angle " + std::to_string(theta) +
                       " (fan angle " + std::to_string(fan.total) + "); the map is not seamless there");
}

}  // namespace rq
