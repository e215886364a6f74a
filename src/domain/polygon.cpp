// Planar polygon predicates (orientation tests, crossing number, shoelace area).
#include "ricciquad/domain/polygon.h"

#include <algorithm>
#include <cmath>

namespace rq {
namespace {

Eigen::Vector2d point(const Eigen::MatrixXd& P, int i) {
  const int n = static_cast<int>(P.rows());
  return P.row(((i % n) + n) % n).transpose();
}

/// Sign of the turn a → b → c: +1 left, −1 right, 0 collinear.
int orientation(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double d = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  return (d > 0) - (d < 0);
}

/// Whether q, collinear with [a, b], lies within the segment's bounding box.
bool within_box(const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return q.x() >= std::min(a.x(), b.x()) && q.x() <= std::max(a.x(), b.x()) && q.y() >= std::min(a.y(), b.y()) &&
         q.y() <= std::max(a.y(), b.y());
}

bool on_segment(const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return orientation(a, b, q) == 0 && within_box(q, a, b);
}

}  // namespace

double polygon_signed_area(const Eigen::MatrixXd& P) {
  double twice = 0;
  for (int i = 0; i < P.rows(); ++i) {
    const Eigen::Vector2d a = point(P, i), b = point(P, i + 1);
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return twice / 2;
}

double polygon_perimeter(const Eigen::MatrixXd& P) {
  double length = 0;
  for (int i = 0; i < P.rows(); ++i) length += (point(P, i + 1) - point(P, i)).norm();
  return length;
}

bool segments_intersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                        const Eigen::Vector2d& d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d), o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  return (o1 * o2 < 0 && o3 * o4 < 0) || on_segment(c, a, b) || on_segment(d, a, b) || on_segment(a, c, d) ||
         on_segment(b, c, d);
}

double point_segment_distance(const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - q).norm();
}

double distance_to_polygon(const Eigen::MatrixXd& P, const Eigen::Vector2d& q) {
  double best = INFINITY;
  for (int i = 0; i < P.rows(); ++i) best = std::min(best, point_segment_distance(q, point(P, i), point(P, i + 1)));
  return best;
}

bool point_in_polygon(const Eigen::MatrixXd& P, const Eigen::Vector2d& q) {
  bool inside = false;
  for (int i = 0; i < P.rows(); ++i) {
    const Eigen::Vector2d a = point(P, i), b = point(P, i + 1);
    if ((a.y() > q.y()) != (b.y() > q.y())) {
      const double x = a.x() + (q.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (q.x() < x) inside = !inside;
    }
  }
  return inside;
}

std::optional<std::pair<int, int>> polygon_self_intersection(const Eigen::MatrixXd& P) {
  const int n = static_cast<int>(P.rows());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const Eigen::Vector2d a = point(P, i), b = point(P, i + 1), c = point(P, j), d = point(P, j + 1);
      if (j == i + 1) {
        // Consecutive edges share b; they intersect elsewhere only by folding back onto each other.
        if (on_segment(a, c, d) || on_segment(d, a, b)) return std::make_pair(i, j);
      } else if (i == 0 && j == n - 1) {
        // Edges n−1 and 0 share point 0 = a.
        if (on_segment(b, c, d) || on_segment(c, a, b)) return std::make_pair(i, j);
      } else if (segments_intersect(a, b, c, d)) {
        return std::make_pair(i, j);
      }
    }
  return std::nullopt;
}

}  // namespace rq
