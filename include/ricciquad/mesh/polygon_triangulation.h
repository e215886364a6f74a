// Triangulation of the polygon faces of a mesh file (quads, n-gons).
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

namespace rq {

/// Triangles of a polygon face, or why it was refused.
struct PolygonTriangulation {
  std::vector<Eigen::Vector3i> triangles;   // same orientation as the polygon; empty when refused
  std::string problem;                      // e.g. "intersects itself"; empty when accepted
};

/// Triangulates the polygon `polygon` (≥ 3 distinct, valid indices into the #V×3 positions V,
/// finite) in the plane of its Newell normal: a fan from the first corner when strictly convex,
/// otherwise ear clipping (Meisters 1975), which handles any simple polygon. Refused when the
/// polygon is far from planar (a vertex farther than 20% of the mean edge length from the plane
/// through the centroid), has (nearly) zero area, intersects itself, or has more than 1000
/// vertices (ear clipping is quadratic).
PolygonTriangulation triangulate_polygon(const Eigen::MatrixXd& V, const std::vector<int>& polygon);

}  // namespace rq
