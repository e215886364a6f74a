// Exact closest point on a triangle to a point in space.
#pragma once
#include <Eigen/Core>

namespace rq {

/// Closest point to p on the triangle a b c, by Voronoi regions of the vertices, edges and face
/// (Ericson, "Real-Time Collision Detection", 2005, §5.1.5). A degenerate (zero-area) triangle
/// gives the closest point of its three edges.
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// Closest point to p on the segment a b (a point when a == b).
Eigen::Vector3d closest_point_on_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace rq
