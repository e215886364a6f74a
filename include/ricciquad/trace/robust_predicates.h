// Exact geometric predicates for the separatrix tracer (Shewchuk 1997, "Adaptive precision
// floating-point arithmetic and fast robust geometric predicates").
#pragma once
#include <Eigen/Core>

namespace rq {

/// Sign of the orientation determinant of (a, b, c): +1 counter-clockwise, −1 clockwise, 0
/// collinear — exact for all double inputs (floating-point filter, then an exact expansion sum
/// of the error-free products after Shewchuk 1997).
int orient2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c);

}  // namespace rq
