// Newton steps of the seamless stage in a diagonal norm, solved in the space of the constraint
// multipliers (one per vertex plus one per holonomy loop) instead of the edges.
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

namespace rq {

/// Diagonal of the angle-change norm DᵀWD + ε·I (Σ_c w_c·Δθ_c² + ε|Δλ|², a linearized ABF
/// energy, Sheffer–de Sturler 2001; D the corner-angle Jacobian): per edge e,
/// Σ_c w_c·(∂θ_c/∂λ_e)² + ε — its Jacobi approximation, which keeps the as-conformal-as-possible
/// weighting of each edge (and the small-angle barrier in w) but decouples the edges.
Eigen::VectorXd diagonal_angle_change_norm(const Eigen::SparseMatrix<double>& D, const Eigen::VectorXd& w,
                                           double identity_weight);

/// Constrained minimal-norm steps argmin ½dᵀMd + gᵀd subject to J·d = −F for a diagonal M
/// (Capouellez–Zorin 2024 take M = I): d = −M⁻¹(g + Jᵀμ) with (J·M⁻¹·Jᵀ)·μ = F − J·M⁻¹·g.
/// J·M⁻¹·Jᵀ is #rows² but, for vertex-angle rows, sparse like a two-ring Laplacian: it is
/// factorized by CHOLMOD (ordering once), the last `dense_rows` rows (holonomy loops) enter by
/// their Schur complement. Far cheaper than the #E-sized KKT system of the full norm.
class VertexSpaceSolver {
 public:
  VertexSpaceSolver();
  ~VertexSpaceSolver();
  VertexSpaceSolver(const VertexSpaceSolver&) = delete;
  VertexSpaceSolver& operator=(const VertexSpaceSolver&) = delete;
  /// Factorizes J·diag(m)⁻¹·Jᵀ for the positive per-edge norm m (#E) and J (#rows×#E); every
  /// call must use the same pattern of J and `dense_rows`. Throws NumericalError when J lost rank.
  void factorize(const Eigen::VectorXd& m, const Eigen::SparseMatrix<double>& J, int dense_rows = 0);
  /// Indices (0-based within the last `dense_rows`) of dense rows whose removal leaves J with full
  /// rank: those a diagonally pivoted Cholesky of their Schur complement (relative threshold
  /// 1e-9) finds dependent on the others and on the sparse rows, in increasing order. Empty when
  /// J has full rank.
  std::vector<int> dependent_dense_rows() const;
  /// The step for gradient g (#E) and residual F (#rows); throws NumericalError when inaccurate.
  Eigen::VectorXd solve(const Eigen::VectorXd& g, const Eigen::VectorXd& F) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rq
