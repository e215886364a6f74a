// Plane rigid motions: application, least-squares fit (2D Procrustes), quarter-turn rounding.
#include <cmath>
#include <complex>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/layout/layout.h"

namespace rq {

Eigen::Vector2d RigidMotion::apply(const Eigen::Vector2d& p) const {
  const double c = std::cos(rotation), s = std::sin(rotation);
  return Eigen::Vector2d(c * p.x() - s * p.y(), s * p.x() + c * p.y()) + translation;
}

RigidMotion fit_rigid_motion(const std::vector<Eigen::Vector2d>& from, const std::vector<Eigen::Vector2d>& to) {
  if (from.size() != to.size() || from.size() < 2)
    throw InputError("layout: a rigid motion needs two matching point lists of at least 2 points (got " +
                     std::to_string(from.size()) + " and " + std::to_string(to.size()) + ")");
  Eigen::Vector2d from_mean = Eigen::Vector2d::Zero(), to_mean = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < from.size(); ++i) {
    from_mean += from[i];
    to_mean += to[i];
  }
  from_mean /= static_cast<double>(from.size());
  to_mean /= static_cast<double>(to.size());
  // The optimal rotation is the argument of Σ (b_i − b̄)·conj(a_i − ā) in complex notation.
  std::complex<double> correlation = 0;
  for (std::size_t i = 0; i < from.size(); ++i) {
    const Eigen::Vector2d a = from[i] - from_mean, b = to[i] - to_mean;
    correlation += std::complex<double>(b.x(), b.y()) * std::complex<double>(a.x(), -a.y());
  }
  if (!(std::abs(correlation) > 0))
    throw NumericalError("layout: cannot fit a rigid motion to points that all coincide");
  RigidMotion motion;
  motion.rotation = std::arg(correlation);
  motion.translation = to_mean - RigidMotion{motion.rotation, Eigen::Vector2d::Zero()}.apply(from_mean);
  return motion;
}

double quarter_turn_distance(double angle) {
  const double quarter = M_PI / 2;
  return std::abs(angle - quarter * std::round(angle / quarter));
}

int nearest_quarter_turns(double angle) {
  const long k = std::lround(angle / (M_PI / 2)) % 4;
  return static_cast<int>(k < 0 ? k + 4 : k);
}

}  // namespace rq
