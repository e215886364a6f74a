// Derivatives of corner angles with respect to edge log-lengths (the cotangent formulas).
#pragma once
#include <Eigen/SparseCore>

#include "ricciquad/mesh/mesh.h"

namespace rq {

/// #corners × #edges sparse matrix ∂θ_c/∂λ_e with λ = log l: in a triangle with angles
/// θ_i, θ_j, θ_k opposite l_i, l_j, l_k, ∂θ_i/∂λ_i = cot θ_j + cot θ_k, ∂θ_i/∂λ_j = −cot θ_k,
/// ∂θ_i/∂λ_k = −cot θ_j (Luo 2004; Capouellez–Zorin 2024). Degenerate triangles get 0 rows.
Eigen::SparseMatrix<double> corner_angle_jacobian(const Mesh& mesh, const EdgeData<double>& lengths);

}  // namespace rq
