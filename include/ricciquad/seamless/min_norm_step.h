// Newton steps of the seamless stage: the smallest change (in an angle-change norm) that solves the
// linearized constraints.
#pragma once
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>

namespace rq {

/// #E×#E norm M = Dᵀ·diag(w)·D + ε·I on per-edge log-length changes d, D the corner-angle
/// Jacobian (angle_jacobian.h): dᵀMd = Σ_c w_c·Δθ_c² + ε·|d|², the weighted change of every corner
/// angle, so minimal-norm steps stay as conformal as possible (a linearized ABF energy, Sheffer–
/// de Sturler 2001) and spread a holonomy change instead of shearing a few triangles.
Eigen::SparseMatrix<double> angle_change_norm(const Eigen::SparseMatrix<double>& D, const Eigen::VectorXd& w,
                                              double identity_weight);

/// Constrained minimal-norm steps argmin ½dᵀMd + gᵀd subject to J·d = −F, from the KKT system
/// [M Jᵀ; J 0]; with M = I and g = 0 the step is −Jᵀ(JJᵀ)⁻¹F (Capouellez–Zorin 2024). The
/// ordering and symbolic factorization are computed once, for the first pattern factorized.
/// The multipliers are eliminated by the penalty form M + JᵀJ/δ of the quasi-definite K_δ (SPD,
/// so CHOLMOD's supernodal Cholesky applies) and iterative refinement against K; the last
/// `dense_rows` rows of J (holonomy loops, touching hundreds of edges) are kept out of that
/// sparse matrix and added back by the Sherman–Morrison–Woodbury formula.
class MinNormSolver {
 public:
  MinNormSolver();
  ~MinNormSolver();
  MinNormSolver(const MinNormSolver&) = delete;
  MinNormSolver& operator=(const MinNormSolver&) = delete;
  /// Factorizes the KKT matrix of M (#E×#E, SPD) and J (#rows×#E); every call must use the
  /// same sparsity patterns and `dense_rows`. Throws NumericalError when it is singular (J lost rank).
  void factorize(const Eigen::SparseMatrix<double>& M, const Eigen::SparseMatrix<double>& J, int dense_rows = 0);
  /// The step for gradient g (#E) and residual F (#rows) with the last factorization; throws
  /// NumericalError when the solve is inaccurate (a singular system).
  Eigen::VectorXd solve(const Eigen::VectorXd& g, const Eigen::VectorXd& F) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rq
