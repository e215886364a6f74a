// Clipping a convex polygon to an axis-aligned box (the checkerboard's squares).
#pragma once
#include <Eigen/Core>
#include <vector>

namespace rq {

/// The part of the convex polygon `polygon` (vertices in order) inside the box [lo, hi],
/// by Sutherland–Hodgman clipping against the box's four sides; fewer than 3 vertices when
/// the two do not overlap in an area.
std::vector<Eigen::Vector2d> clip_to_box(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& lo,
                                         const Eigen::Vector2d& hi);

}  // namespace rq
