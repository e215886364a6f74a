// Prongs of the singular vertices and feature nodes of a seamless map, and the flatness check of
// every vertex.
#include "ricciquad/trace/prong_starts.h"

#include <cmath>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/trace/feature_fan.h"
#include "ricciquad/trace/uv_fan.h"

namespace rq {
namespace {

/// Throws NumericalError when v's uv angle sum does not match its valence (singular) or is not
/// 2π / π (regular).
void require_angle(const TraceInput& in, int v, const VertexFan& fan) {
  if (in.singular(v)) {
    const int k = in.valence[v];
    if (std::fabs(fan.total - k * M_PI / 2) > 1e-6 * k)
      throw NumericalError("trace: vertex " + std::to_string(v) + " has valence " + std::to_string(k) +
                           " but its angle in the seamless map is " + std::to_string(fan.total / (M_PI / 2)) +
                           "·π/2; the map does not realise the cone set");
    return;
  }
  const double expected = fan.boundary ? M_PI : 2 * M_PI;
  if (std::fabs(fan.total - expected) > 1e-6)
    throw NumericalError("trace: regular vertex " + std::to_string(v) + " has angle " + std::to_string(fan.total) +
                         " in the seamless map instead of " + std::to_string(expected) +
                         "; the map is not flat there (or the vertex needs a cone)");
}

/// The angle from edge vector e1 to the axis nearest to it (within ±π/4): on a boundary or
/// feature that edge is an axis itself, which a numerically aligned map may tilt either way.
double turn_to_nearest_axis(const Eigen::Vector2d& e1) {
  const int q0 = static_cast<int>(std::lround(std::atan2(e1.y(), e1.x()) / (M_PI / 2)));
  const Eigen::Vector2d a = axis_vector(q0);
  return std::atan2(e1.x() * a.y() - e1.y() * a.x(), e1.dot(a));
}

/// The first edge of fan corner i, in its chart.
Eigen::Vector2d first_edge(const TraceInput& in, const VertexFan& fan, int i) {
  const Halfedge c = fan.corners[static_cast<std::size_t>(i)];
  return in.uv[in.mesh.next(c).idx] - in.uv[c.idx];
}

/// The prongs of singular vertex v: directions at fan angles θ0 + j·π/2 where θ0 is the
/// angle of the axis nearest to its first edge (j = 0..k−1 inside, 1..k−1 on the boundary).
void add_prongs(const TraceInput& in, int v, const VertexFan& fan, std::vector<ProngStart>& starts) {
  const double theta0 = turn_to_nearest_axis(first_edge(in, fan, 0));
  for (int j = fan.boundary ? 1 : 0; j < in.valence[v]; ++j) {
    const double theta = theta0 + j * (M_PI / 2);
    const FanDirection d = locate_fan_direction(in.mesh, in.uv, fan, theta);
    starts.push_back({v, theta, d.corner, d.axis});
  }
}

/// The prongs of feature node v: in each sector between its feature and boundary edges, at the
/// fan angles j·π/2 (j = 1..quarters−1) from the axis of the sector's first edge, so none runs
/// along a feature or the boundary.
void add_feature_prongs(const TraceInput& in, int v, const VertexFan& fan, std::vector<ProngStart>& starts) {
  for (const FanSector& s : fan_sectors(in.mesh, in.feature, fan)) {
    const double theta0 = s.start + turn_to_nearest_axis(first_edge(in, fan, s.first));
    for (int j = 1; j < s.quarters; ++j) {
      const double theta = fan.boundary ? theta0 + j * (M_PI / 2) : wrap_angle(theta0 + j * (M_PI / 2), fan.total);
      const FanDirection d = locate_fan_direction(in.mesh, in.uv, fan, theta);
      starts.push_back({v, theta, d.corner, d.axis});
    }
  }
}

}  // namespace

std::vector<ProngStart> prong_starts(const TraceInput& in) {
  std::vector<ProngStart> starts;
  for (int v = 0; v < in.mesh.nVertices(); ++v) {
    const VertexFan fan = vertex_fan(in.mesh, in.uv, Vertex{v});
    require_angle(in, v, fan);
    if (in.feature_node(v)) add_feature_prongs(in, v, fan, starts);
    else if (in.singular(v)) add_prongs(in, v, fan, starts);
  }
  return starts;
}

}  // namespace rq
