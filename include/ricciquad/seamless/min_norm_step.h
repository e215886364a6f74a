// Newton steps of the seamless stage: the smallest change (in an angle-change norm) that solves the
// linearized constraints.
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace rq {

/// #E×#E norm M = Dᵀ·diag(w)·D + ε·I on per-edge log-length changes d, D the corner-angle
/// Jacobian (angle_jacobian.h): dᵀMd = Σ_c w_c·Δθ_c² + ε·|d|², the weighted change of every corner
/// angle, so minimal-norm steps stay as conformal as possible (a linearized ABF energy, Sheffer–
/// de Sturler 2001) and spread a holonomy change instead of shearing a few triangles.
Eigen::SparseMatrix<double> angle_change_norm(const Eigen::SparseMatrix<double>& D, const Eigen::VectorXd& w,
                                              double identity_weight);

/// argmin ½dᵀMd + gᵀd subject to J·d = −F, from the KKT system [M Jᵀ; J 0] (sparse LU); with
/// M = I and g = 0 it is the minimal-norm step −Jᵀ(JJᵀ)⁻¹F of Capouellez–Zorin 2024. Throws
/// NumericalError when the system is singular (J lost rank).
Eigen::VectorXd min_norm_step(const Eigen::SparseMatrix<double>& M, const Eigen::VectorXd& g,
                              const Eigen::SparseMatrix<double>& J, const Eigen::VectorXd& F);

}  // namespace rq
