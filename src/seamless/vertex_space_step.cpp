// Minimal-norm Newton steps in a diagonal norm through the normal equations of the constraints.
#include "ricciquad/seamless/vertex_space_step.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Dense>
#include <algorithm>
#include <string>

#include "ricciquad/core/error.h"

namespace rq {

Eigen::VectorXd diagonal_angle_change_norm(const Eigen::SparseMatrix<double>& D, const Eigen::VectorXd& w,
                                           double identity_weight) {
  Eigen::VectorXd m = Eigen::VectorXd::Constant(D.cols(), identity_weight);
  for (Eigen::Index e = 0; e < D.outerSize(); ++e)
    for (Eigen::SparseMatrix<double>::InnerIterator it(D, e); it; ++it) m[e] += w[it.row()] * it.value() * it.value();
  return m;
}

// With J = [J_s; L] (L the dense loop rows) and N = M⁻¹: A = J_s·N·J_sᵀ (sparse, factorized),
// B = J_s·N·Lᵀ, C = L·N·Lᵀ; the loop multipliers solve the Schur complement (C − Bᵀ·A⁻¹·B).
struct VertexSpaceSolver::Impl {
  Eigen::SparseMatrix<double> J, Js, L;
  Eigen::VectorXd inverse_norm;
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> cholesky;
  Eigen::MatrixXd X;                            // A⁻¹·B
  Eigen::MatrixXd B;
  Eigen::MatrixXd schur_matrix;                 // C − Bᵀ·A⁻¹·B
  Eigen::PartialPivLU<Eigen::MatrixXd> schur;
  Eigen::Index dense = 0, rows = 0;
  bool analyzed = false;

  /// μ solving (J·N·Jᵀ)·μ = r.
  Eigen::VectorXd multipliers(const Eigen::VectorXd& r) const {
    const Eigen::Index sparse_rows = rows - dense;
    Eigen::VectorXd mu(rows);
    const Eigen::VectorXd y = cholesky.solve(r.head(sparse_rows));
    if (dense == 0) return y;
    const Eigen::VectorXd mu_loops = schur.solve(r.tail(dense) - B.transpose() * y);
    mu.head(sparse_rows) = y - X * mu_loops;
    mu.tail(dense) = mu_loops;
    return mu;
  }
};

VertexSpaceSolver::VertexSpaceSolver() : impl_(std::make_unique<Impl>()) {}
VertexSpaceSolver::~VertexSpaceSolver() = default;

void VertexSpaceSolver::factorize(const Eigen::VectorXd& m, const Eigen::SparseMatrix<double>& J, int dense_rows) {
  Impl& s = *impl_;
  if (dense_rows < 0 || dense_rows > J.rows() || m.size() != J.cols() || !(m.minCoeff() > 0))
    throw InputError("seamless: the vertex-space step needs a positive norm per edge (" + std::to_string(m.size()) +
                     " for " + std::to_string(J.cols()) + " edges) and 0 ≤ dense rows ≤ " + std::to_string(J.rows()));
  const Eigen::Index sparse_rows = J.rows() - dense_rows;
  if (s.analyzed && (s.rows != J.rows() || s.dense != dense_rows)) s.analyzed = false;
  s.J = J;
  s.Js = J.topRows(sparse_rows);
  s.L = J.bottomRows(dense_rows);
  s.inverse_norm = m.cwiseInverse();
  s.rows = J.rows();
  s.dense = dense_rows;
  const Eigen::SparseMatrix<double> scaled = s.Js * s.inverse_norm.asDiagonal();
  const Eigen::SparseMatrix<double> A = scaled * Eigen::SparseMatrix<double>(s.Js.transpose());
  if (!s.analyzed) {
    s.cholesky.analyzePattern(A);
    s.analyzed = true;
  }
  s.cholesky.factorize(A);
  if (s.cholesky.info() != Eigen::Success)
    throw NumericalError("seamless: the vertex-space normal equations could not be factorized (the constraint "
                         "Jacobian lost rank)");
  if (dense_rows == 0) return;
  s.B = Eigen::MatrixXd(scaled * Eigen::SparseMatrix<double>(s.L.transpose()));
  s.X = s.cholesky.solve(s.B);
  const Eigen::MatrixXd C = Eigen::MatrixXd(s.L * s.inverse_norm.asDiagonal() * Eigen::SparseMatrix<double>(s.L.transpose()));
  s.schur_matrix = C - s.B.transpose() * s.X;
  s.schur.compute(s.schur_matrix);
}

std::vector<int> VertexSpaceSolver::dependent_dense_rows() const {
  // Cholesky of the (positive semidefinite) Schur complement with diagonal pivoting: the largest
  // remaining pivot is taken next, and once it falls below 1e-9 of the largest initial one the
  // rows left are dependent on those taken. Written out rather than with an Eigen decomposition
  // whose template instance a linked library (Gmsh's fullMatrix) would share at run time.
  const Impl& s = *impl_;
  const Eigen::Index n = s.dense;
  Eigen::MatrixXd a = s.schur_matrix;
  std::vector<char> taken(static_cast<std::size_t>(n), 0);
  const double scale = n > 0 ? a.diagonal().cwiseAbs().maxCoeff() : 0.0;
  for (Eigen::Index step = 0; step < n; ++step) {
    Eigen::Index pivot = -1;
    for (Eigen::Index i = 0; i < n; ++i)
      if (!taken[static_cast<std::size_t>(i)] && (pivot < 0 || a(i, i) > a(pivot, pivot))) pivot = i;
    if (!(a(pivot, pivot) > 1e-9 * scale)) break;
    taken[static_cast<std::size_t>(pivot)] = 1;
    const double d = a(pivot, pivot);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j)
        if (!taken[static_cast<std::size_t>(i)] && !taken[static_cast<std::size_t>(j)]) a(i, j) -= a(i, pivot) * a(pivot, j) / d;
  }
  std::vector<int> dependent;
  for (Eigen::Index i = 0; i < n; ++i)
    if (!taken[static_cast<std::size_t>(i)]) dependent.push_back(static_cast<int>(i));
  return dependent;
}

Eigen::VectorXd VertexSpaceSolver::solve(const Eigen::VectorXd& g, const Eigen::VectorXd& F) const {
  const Impl& s = *impl_;
  const Eigen::VectorXd Ng = s.inverse_norm.cwiseProduct(g);
  const Eigen::VectorXd r = F - s.J * Ng;
  Eigen::VectorXd mu = s.multipliers(r);
  // One step of iterative refinement against the unfactorized normal equations.
  const Eigen::VectorXd residual = r - s.J * s.inverse_norm.cwiseProduct(s.J.transpose() * mu);
  mu += s.multipliers(residual);
  const Eigen::VectorXd d = -s.inverse_norm.cwiseProduct(g + s.J.transpose() * mu);
  const double scale = 1 + F.norm() + g.norm();
  if (!d.allFinite() || !((s.J * d + F).norm() <= 1e-8 * scale))
    throw NumericalError("seamless: the vertex-space Newton step is inaccurate (the constraint Jacobian lost rank)");
  return d;
}

}  // namespace rq
