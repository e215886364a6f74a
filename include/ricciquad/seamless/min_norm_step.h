// Newton steps of the seamless stage: the smallest change (in a smoothness norm) that solves the
// linearized constraints.
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "ricciquad/mesh/mesh.h"

namespace rq {

/// #E×#E norm M = L + w·I on per-edge log-length changes, L the graph Laplacian joining the
/// three edges of every triangle: dᵀMd = Σ_faces Σ_pairs (d_e − d_e')² + w·|d|², so minimal-norm
/// steps spread a holonomy change over the surface instead of shearing one strip of triangles.
Eigen::SparseMatrix<double> step_norm(const Mesh& mesh, double identity_weight);

/// argmin ½dᵀMd + gᵀd subject to J·d = −F, from the KKT system [M Jᵀ; J 0] (sparse LU); with
/// M = I and g = 0 it is the minimal-norm step −Jᵀ(JJᵀ)⁻¹F of Capouellez–Zorin 2024. Throws
/// NumericalError when the system is singular (J lost rank).
Eigen::VectorXd min_norm_step(const Eigen::SparseMatrix<double>& M, const Eigen::VectorXd& g,
                              const Eigen::SparseMatrix<double>& J, const Eigen::VectorXd& F);

}  // namespace rq
