// A barrier against small corner angles, steering Newton steps away from degenerate triangles.
#pragma once
#include <Eigen/Core>

#include "ricciquad/mesh/mesh.h"

namespace rq {

/// Per-corner derivatives of φ(θ) = log²(θ/θ₀) for θ < θ₀ (0 above; C¹ at θ₀), a barrier that
/// grows without bound as an angle closes (every degenerate triangle has an angle → 0).
struct AngleBarrier {
  double value = 0;
  Eigen::VectorXd gradient;    // φ'(θ_c), #corners
  Eigen::VectorXd curvature;   // φ''(θ_c) ≥ 0, #corners
};

/// The barrier of every corner angle below `threshold` (radians).
AngleBarrier small_angle_barrier(const CornerData<double>& angles, double threshold);

}  // namespace rq
