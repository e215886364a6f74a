// Discrete conformal scaling of edge lengths (Luo 2004).
#pragma once
#include <Eigen/Core>

#include "ricciquad/mesh/mesh.h"

namespace rq {

/// l_ij = exp((u_i+u_j)/2)·l⁰_ij for every edge: the metric conformally equivalent to `lengths0`
/// with per-vertex log scales u (Luo 2004; Springborn–Schröder–Pinkall 2008).
EdgeData<double> conformal_lengths(const Mesh& mesh, const EdgeData<double>& lengths0, const Eigen::VectorXd& u);

}  // namespace rq
