// Planar polygon predicates used to validate domain specs (#P×2 closed polygons, edge i joins
// point i and point i+1 mod P).
#pragma once
#include <Eigen/Core>
#include <optional>
#include <utility>

namespace rq {

/// Signed area of a closed polygon by the shoelace formula; positive when counter-clockwise.
double polygon_signed_area(const Eigen::MatrixXd& P);

/// Total length of a closed polygon's edges.
double polygon_perimeter(const Eigen::MatrixXd& P);

/// Whether the closed segments [a, b] and [c, d] share a point (touching and collinear overlap
/// count), by orientation signs.
bool segments_intersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                        const Eigen::Vector2d& d);

/// Euclidean distance from q to the segment [a, b].
double point_segment_distance(const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

/// Distance from q to the polygon's boundary (its nearest edge).
double distance_to_polygon(const Eigen::MatrixXd& P, const Eigen::Vector2d& q);

/// Whether q lies inside the polygon (crossing-number rule; undefined exactly on the boundary).
bool point_in_polygon(const Eigen::MatrixXd& P, const Eigen::Vector2d& q);

/// The first pair of edges (i < j) of P that cross, touch or overlap other than by sharing the
/// common point of consecutive edges; nullopt for a simple polygon.
std::optional<std::pair<int, int>> polygon_self_intersection(const Eigen::MatrixXd& P);

}  // namespace rq
