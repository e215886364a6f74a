// Sutherland–Hodgman clipping of a convex polygon against the four sides of a box.
#include "ricciquad/render/planar_polygon_clip.h"

namespace rq {
namespace {

/// Keeps the part of `polygon` where sign·(p[axis] − bound) ≥ 0.
std::vector<Eigen::Vector2d> clip_half_plane(const std::vector<Eigen::Vector2d>& polygon, int axis, double bound,
                                             double sign) {
  std::vector<Eigen::Vector2d> kept;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % n];
    const double da = sign * (a[axis] - bound), db = sign * (b[axis] - bound);
    if (da >= 0) kept.push_back(a);
    if ((da >= 0) != (db >= 0)) {
      Eigen::Vector2d crossing = a + (da / (da - db)) * (b - a);
      crossing[axis] = bound;   // exactly on the side, so neighbouring squares share it
      kept.push_back(crossing);
    }
  }
  return kept;
}

}  // namespace

std::vector<Eigen::Vector2d> clip_to_box(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& lo,
                                         const Eigen::Vector2d& hi) {
  std::vector<Eigen::Vector2d> clipped = polygon;
  for (int axis = 0; axis < 2 && clipped.size() >= 3; ++axis) {
    clipped = clip_half_plane(clipped, axis, lo[axis], 1);
    if (clipped.size() >= 3) clipped = clip_half_plane(clipped, axis, hi[axis], -1);
  }
  return clipped;
}

}  // namespace rq
