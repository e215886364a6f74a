// Principal curvature directions per face as a cross field (for curvature alignment).
#pragma once
#include <Eigen/Core>
#include <complex>
#include <vector>

#include "ricciquad/mesh/mesh.h"

namespace rq {

/// Per face, q_f = (κ1 − κ2)·e^{4iψ} in the face's frame (halfedge 3f at angle 0, `frame` from
/// halfedge_frame_angles), ψ the principal direction of the edge-based shape operator
/// S_f = Σ_e ½·β_e·|e|·ê êᵀ / A_f over the face's edges (Cohen-Steiner, Morvan 2003; β_e the signed
/// dihedral angle, 0 on the boundary). Scaled so its area-weighted root mean square is 1 (or all
/// zero on a flat mesh). V is #V×3.
std::vector<std::complex<double>> principal_curvature_field(const Mesh& mesh, const Eigen::MatrixXd& V,
                                                            const HalfedgeData<double>& frame);

}  // namespace rq
