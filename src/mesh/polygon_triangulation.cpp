// Polygon faces → triangles in the polygon's plane: a fan when convex, ear clipping otherwise.
#include "ricciquad/mesh/polygon_triangulation.h"

#include <Eigen/Geometry>
#include <cmath>

namespace rq {

namespace {

// A polygon vertex may leave its plane by this fraction of the mean edge length.
constexpr double kPlanarityTolerance = 0.2;
// Relative tolerance of the 2D orientation tests (in units of the mean edge length squared).
constexpr double kOrientationTolerance = 1e-10;
// Ear clipping is O(n²) per polygon: larger faces are refused instead of stalling.
constexpr int kMaxPolygonVertices = 1000;

using Point = Eigen::Vector2d;

double cross(const Point& a, const Point& b, const Point& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

// Closed segments pq and rs meet (touching counts), with tolerance eps on orientations.
bool segments_meet(const Point& p, const Point& q, const Point& r, const Point& s, double eps) {
  const double d1 = cross(p, q, r), d2 = cross(p, q, s), d3 = cross(r, s, p), d4 = cross(r, s, q);
  if (((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) && ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps)))
    return true;
  auto onSegment = [&](const Point& a, const Point& b, const Point& x, double d) {
    return std::abs(d) <= eps && (x - a).dot(x - b) <= eps;
  };
  return onSegment(p, q, r, d1) || onSegment(p, q, s, d2) || onSegment(r, s, p, d3) || onSegment(r, s, q, d4);
}

// True when no two edges of the closed polygon P meet except adjacent ones at their shared corner.
bool is_simple(const std::vector<Point>& P, double eps) {
  const int n = static_cast<int>(P.size());
  for (int i = 0; i < n; ++i) {
    const Point &a = P[i], &b = P[(i + 1) % n], &c = P[(i + 2) % n];
    if (std::abs(cross(a, b, c)) <= eps && (a - b).dot(c - b) > 0) return false;   // edge folds back
    for (int j = i + 2; j < n; ++j) {
      if ((j + 1) % n == i) continue;   // adjacent through the wrap-around
      if (segments_meet(a, b, P[j], P[(j + 1) % n], eps)) return false;
    }
  }
  return true;
}

// Ear clipping of the counter-clockwise simple polygon P; corners index into `polygon`.
PolygonTriangulation clip_ears(const std::vector<Point>& P, const std::vector<int>& polygon, double eps) {
  PolygonTriangulation out;
  std::vector<int> left(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) left[i] = static_cast<int>(i);
  std::size_t i = 0, sinceLastEar = 0;
  while (left.size() > 3) {
    const std::size_t m = left.size();
    const int a = left[(i + m - 1) % m], b = left[i % m], c = left[(i + 1) % m];
    bool ear = cross(P[a], P[b], P[c]) > eps;
    for (std::size_t k = 0; ear && k < m; ++k) {
      const int x = left[k];
      if (x == a || x == b || x == c) continue;
      ear = !(cross(P[a], P[b], P[x]) >= -eps && cross(P[b], P[c], P[x]) >= -eps && cross(P[c], P[a], P[x]) >= -eps);
    }
    if (ear) {
      out.triangles.emplace_back(polygon[a], polygon[b], polygon[c]);
      left.erase(left.begin() + static_cast<long>(i % m));
      i = (i + left.size() - 1) % left.size();
      sinceLastEar = 0;
    } else if (++sinceLastEar > m) {
      out.triangles.clear();
      out.problem = "has no ear to clip (nearly degenerate corners)";
      return out;
    } else {
      i = (i + 1) % m;
    }
  }
  out.triangles.emplace_back(polygon[left[0]], polygon[left[1]], polygon[left[2]]);
  return out;
}

}  // namespace

PolygonTriangulation triangulate_polygon(const Eigen::MatrixXd& V, const std::vector<int>& polygon) {
  PolygonTriangulation out;
  const int n = static_cast<int>(polygon.size());
  if (n > kMaxPolygonVertices) {
    out.problem = "has " + std::to_string(n) + " vertices, more than the " + std::to_string(kMaxPolygonVertices) +
                  " triangulated here";
    return out;
  }
  auto point = [&](int i) -> Eigen::Vector3d { return V.row(polygon[static_cast<std::size_t>((i % n + n) % n)]).transpose(); };

  // Newell's normal: robust for non-planar and non-convex polygons.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero(), centroid = Eigen::Vector3d::Zero();
  double perimeter = 0;
  for (int i = 0; i < n; ++i) {
    normal += point(i).cross(point(i + 1));
    centroid += point(i) / n;
    perimeter += (point(i + 1) - point(i)).norm();
  }
  const double meanEdge = perimeter / n, eps = kOrientationTolerance * meanEdge * meanEdge;
  if (!(normal.norm() > eps)) {
    out.problem = "has (nearly) zero area";
    return out;
  }
  normal.normalize();
  // In-plane coordinates with u × w = normal, so the polygon runs counter-clockwise.
  const Eigen::Vector3d u = normal.unitOrthogonal(), w = normal.cross(u);
  std::vector<Point> P(static_cast<std::size_t>(n));
  bool convex = true;
  double turning = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = point(i) - centroid;
    if (std::abs(p.dot(normal)) > kPlanarityTolerance * meanEdge) {
      out.problem = "is far from planar at vertex " + std::to_string(polygon[static_cast<std::size_t>(i)]);
      return out;
    }
    P[static_cast<std::size_t>(i)] = Point(p.dot(u), p.dot(w));
    const Eigen::Vector3d in = point(i) - point(i - 1), outEdge = point(i + 1) - point(i);
    const double sine = in.cross(outEdge).dot(normal);
    convex = convex && sine > eps;
    turning += std::atan2(sine, in.dot(outEdge));
  }
  if (convex && turning < 3 * M_PI) {   // strictly convex, winding once: the fan is valid
    for (int i = 1; i + 1 < n; ++i)
      out.triangles.emplace_back(polygon[0], polygon[static_cast<std::size_t>(i)], polygon[static_cast<std::size_t>(i + 1)]);
    return out;
  }
  if (!is_simple(P, eps)) {
    out.problem = "intersects itself";
    return out;
  }
  return clip_ears(P, polygon, eps);
}

}  // namespace rq
