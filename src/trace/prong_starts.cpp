// Prongs of the singular vertices of a seamless map, and the flatness check of every vertex.
#include "ricciquad/trace/prong_starts.h"

#include <cmath>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/trace/uv_fan.h"

namespace rq {
namespace {

/// The prongs of singular vertex v: directions at fan angles θ0 + j·π/2 where θ0 is the
/// angle of the axis nearest to its first edge (j = 0..k−1 inside, 1..k−1 on the boundary);
/// throws NumericalError when the uv angle sum does not match the valence.
void add_prongs(const TraceInput& in, int v, std::vector<ProngStart>& starts) {
  const VertexFan fan = vertex_fan(in.mesh, in.uv, Vertex{v});
  const int k = in.valence[v];
  if (std::fabs(fan.total - k * M_PI / 2) > 1e-6 * k)
    throw NumericalError("trace: vertex " + std::to_string(v) + " has valence " + std::to_string(k) +
                         " but its angle in the seamless map is " + std::to_string(fan.total / (M_PI / 2)) +
                         "·π/2; the map does not realise the cone set");
  const Halfedge c0 = fan.corners.front();
  const Eigen::Vector2d e1 = in.uv[in.mesh.next(c0).idx] - in.uv[c0.idx];
  // The axis nearest to the first edge: on a boundary that edge is the boundary itself, which a
  // numerically aligned map may tilt either way by rounding.
  const int q0 = static_cast<int>(std::lround(std::atan2(e1.y(), e1.x()) / (M_PI / 2)));
  const Eigen::Vector2d a = axis_vector(q0);
  const double theta0 = std::atan2(e1.x() * a.y() - e1.y() * a.x(), e1.dot(a));
  for (int j = fan.boundary ? 1 : 0; j < k; ++j) {
    const double theta = theta0 + j * (M_PI / 2);
    const FanDirection d = locate_fan_direction(in.mesh, in.uv, fan, theta);
    starts.push_back({v, theta, d.corner, d.axis});
  }
}

}  // namespace

std::vector<ProngStart> prong_starts(const TraceInput& in) {
  std::vector<ProngStart> starts;
  for (int v = 0; v < in.mesh.nVertices(); ++v) {
    if (in.singular(v)) {
      add_prongs(in, v, starts);
      continue;
    }
    const VertexFan fan = vertex_fan(in.mesh, in.uv, Vertex{v});
    const double expected = fan.boundary ? M_PI : 2 * M_PI;
    if (std::fabs(fan.total - expected) > 1e-6)
      throw NumericalError("trace: regular vertex " + std::to_string(v) + " has angle " + std::to_string(fan.total) +
                           " in the seamless map instead of " + std::to_string(expected) +
                           "; the map is not flat there (or the vertex needs a cone)");
  }
  return starts;
}

}  // namespace rq
