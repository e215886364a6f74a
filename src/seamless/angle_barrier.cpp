// φ(θ) = log²(θ/θ₀) below θ₀ and its first two derivatives.
#include "ricciquad/seamless/angle_barrier.h"

#include <cmath>

namespace rq {

AngleBarrier small_angle_barrier(const CornerData<double>& angles, double threshold) {
  const Eigen::Index n = static_cast<Eigen::Index>(angles.size());
  AngleBarrier b;
  b.gradient = Eigen::VectorXd::Zero(n);
  b.curvature = Eigen::VectorXd::Zero(n);
  for (Eigen::Index c = 0; c < n; ++c) {
    const double theta = angles[static_cast<int>(c)];
    if (theta >= threshold) continue;
    if (!(theta > 0)) {
      b.value = HUGE_VAL;
      continue;
    }
    const double r = std::log(theta / threshold);   // < 0
    b.value += r * r;
    b.gradient[c] = 2 * r / theta;
    b.curvature[c] = (2 - 2 * r) / (theta * theta);
  }
  return b;
}

}  // namespace rq
