// Angle-change norm on edge log-lengths and the KKT solve for constrained minimal-norm steps.
#include "ricciquad/seamless/min_norm_step.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Dense>
#include <limits>
#include <string>

#include "ricciquad/core/error.h"

namespace rq {
namespace {

// δ of the quasi-definite KKT matrix K_δ = [M Jᵀ; J −δI] and the cap on the refinement steps that
// remove its effect (each shrinks the error by about δ/(δ + σ_min(J·M⁻¹·Jᵀ)) until rounding, which
// grows as 1/δ, stops it: 1e-8 balances the two).
constexpr double kRegularization = 1e-8;
constexpr int kMaxRefinements = 12;
// Refinement stops at this relative KKT residual or once a step no longer reduces the residual.
constexpr double kRefinedResidual = 1e-12;

}  // namespace

Eigen::SparseMatrix<double> angle_change_norm(const Eigen::SparseMatrix<double>& D, const Eigen::VectorXd& w,
                                              double identity_weight) {
  Eigen::SparseMatrix<double> identity(D.cols(), D.cols());
  identity.setIdentity();
  return Eigen::SparseMatrix<double>(D.transpose()) * w.asDiagonal() * D + identity_weight * identity;
}

// K_δ·(d, μ) = (r₁, r₂) gives μ = (J·d − r₂)/δ and (M + JᵀJ/δ)·d = r₁ + Jᵀr₂/δ. With J = [J_s; L]
// (L the dense rows), P = M + J_sᵀJ_s/δ is factorized sparsely and (P + LᵀL/δ)⁻¹ =
// P⁻¹ − W·(δI + L·W)⁻¹·L·P⁻¹ with W = P⁻¹Lᵀ. Refinement iterates against K = [M Jᵀ; J 0].
struct MinNormSolver::Impl {
  Eigen::SparseMatrix<double> M, J, L;
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> cholesky;
  Eigen::MatrixXd W;                          // P⁻¹·Lᵀ
  Eigen::PartialPivLU<Eigen::MatrixXd> small;  // δI + L·W
  Eigen::Index n = 0, m = 0, dense = 0;
  bool analyzed = false;

  Eigen::VectorXd solve_regularized(const Eigen::VectorXd& r1, const Eigen::VectorXd& r2, Eigen::VectorXd& mu) const {
    const Eigen::VectorXd b = r1 + J.transpose() * (r2 / kRegularization);
    Eigen::VectorXd d = cholesky.solve(b);
    if (dense > 0) d -= W * small.solve(L * d);
    mu = (J * d - r2) / kRegularization;
    return d;
  }
};

MinNormSolver::MinNormSolver() : impl_(std::make_unique<Impl>()) {}
MinNormSolver::~MinNormSolver() = default;

void MinNormSolver::factorize(const Eigen::SparseMatrix<double>& M, const Eigen::SparseMatrix<double>& J,
                              int dense_rows) {
  Impl& s = *impl_;
  const Eigen::Index n = M.rows(), m = J.rows();
  if (dense_rows < 0 || dense_rows > m)
    throw InputError("seamless: " + std::to_string(dense_rows) + " dense rows requested of a constraint Jacobian with " +
                     std::to_string(m) + " rows; pass a count between 0 and the row count");
  s.M = M;
  s.J = J;
  const Eigen::Index sparse_rows = m - dense_rows;
  const Eigen::SparseMatrix<double> Js = J.topRows(sparse_rows);
  s.L = J.bottomRows(dense_rows);
  const Eigen::SparseMatrix<double> P = M + Eigen::SparseMatrix<double>(Js.transpose()) * Js / kRegularization;
  if (!s.analyzed || s.n != n || s.m != m || s.dense != dense_rows) {
    // Nested dissection (METIS) fills P (2-ring pattern) about a third less than AMD; trying
    // both, CHOLMOD's default, costs more time than the fill saves.
    s.cholesky.cholmod().nmethods = 1;
    s.cholesky.cholmod().method[0].ordering = CHOLMOD_METIS;
    s.cholesky.analyzePattern(P);
    s.analyzed = true;
    s.n = n;
    s.m = m;
    s.dense = dense_rows;
  }
  s.cholesky.factorize(P);
  if (s.cholesky.info() != Eigen::Success)
    throw NumericalError("seamless: the Newton step's KKT system could not be factorized (the constraint Jacobian lost rank)");
  if (dense_rows == 0) return;
  s.W = s.cholesky.solve(Eigen::MatrixXd(s.L.transpose()));
  Eigen::MatrixXd small = s.L * s.W;
  small.diagonal().array() += kRegularization;
  s.small.compute(small);
}

Eigen::VectorXd MinNormSolver::solve(const Eigen::VectorXd& g, const Eigen::VectorXd& F) const {
  const Impl& s = *impl_;
  const Eigen::VectorXd r1 = -g, r2 = -F;
  const double scale = 1 + std::sqrt(r1.squaredNorm() + r2.squaredNorm());
  Eigen::VectorXd mu;
  Eigen::VectorXd d = s.solve_regularized(r1, r2, mu);
  double residual = std::numeric_limits<double>::infinity();
  for (int i = 0;; ++i) {
    const Eigen::VectorXd e1 = r1 - s.M * d - s.J.transpose() * mu, e2 = r2 - s.J * d;
    const double previous = residual;
    residual = std::sqrt(e1.squaredNorm() + e2.squaredNorm());
    if (!(residual > kRefinedResidual * scale) || !(residual < previous) || i == kMaxRefinements) break;
    Eigen::VectorXd dmu;
    d += s.solve_regularized(e1, e2, dmu);
    mu += dmu;
  }
  if (!d.allFinite() || !(residual <= 1e-9 * scale))
    throw NumericalError("seamless: the Newton step's KKT system is singular (the constraint Jacobian lost rank)");
  return d;
}

}  // namespace rq
