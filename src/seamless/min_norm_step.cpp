// Angle-change norm on edge log-lengths and the KKT solve for constrained minimal-norm steps.
#include "ricciquad/seamless/min_norm_step.h"

#include <Eigen/SparseCholesky>
#include <vector>

#include "ricciquad/core/error.h"

namespace rq {
namespace {

// δ of the quasi-definite KKT matrix and the refinement steps that remove its effect.
constexpr double kRegularization = 1e-10;
constexpr int kRefinements = 3;

}  // namespace

Eigen::SparseMatrix<double> angle_change_norm(const Eigen::SparseMatrix<double>& D, const Eigen::VectorXd& w,
                                              double identity_weight) {
  Eigen::SparseMatrix<double> identity(D.cols(), D.cols());
  identity.setIdentity();
  return Eigen::SparseMatrix<double>(D.transpose()) * w.asDiagonal() * D + identity_weight * identity;
}

// K = [M Jᵀ; J 0] is solved through the quasi-definite K_δ = [M Jᵀ; J −δI], which has an LDLᵀ
// factorization for any ordering (Vanderbei 1995), plus iterative refinement against K.
struct MinNormSolver::Impl {
  Eigen::SparseMatrix<double> kkt, regularized;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  Eigen::Index n = 0, m = 0;
  bool analyzed = false;
};

MinNormSolver::MinNormSolver() : impl_(std::make_unique<Impl>()) {}
MinNormSolver::~MinNormSolver() = default;

void MinNormSolver::factorize(const Eigen::SparseMatrix<double>& M, const Eigen::SparseMatrix<double>& J) {
  Impl& s = *impl_;
  const Eigen::Index n = M.rows(), m = J.rows();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(M.nonZeros() + 2 * J.nonZeros() + m));
  for (int k = 0; k < M.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(M, k); it; ++it)
      entries.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), it.value());
  for (int k = 0; k < J.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(J, k); it; ++it) {
      entries.emplace_back(static_cast<int>(n + it.row()), static_cast<int>(it.col()), it.value());
      entries.emplace_back(static_cast<int>(it.col()), static_cast<int>(n + it.row()), it.value());
    }
  s.kkt.resize(n + m, n + m);
  s.kkt.setFromTriplets(entries.begin(), entries.end());
  for (Eigen::Index i = n; i < n + m; ++i) entries.emplace_back(static_cast<int>(i), static_cast<int>(i), -kRegularization);
  s.regularized.resize(n + m, n + m);
  s.regularized.setFromTriplets(entries.begin(), entries.end());
  if (!s.analyzed || s.n != n || s.m != m) {
    s.ldlt.analyzePattern(s.regularized);
    s.analyzed = true;
    s.n = n;
    s.m = m;
  }
  s.ldlt.factorize(s.regularized);
  if (s.ldlt.info() != Eigen::Success)
    throw NumericalError("seamless: the Newton step's KKT system could not be factorized (the constraint Jacobian lost rank)");
}

Eigen::VectorXd MinNormSolver::solve(const Eigen::VectorXd& g, const Eigen::VectorXd& F) const {
  const Impl& s = *impl_;
  Eigen::VectorXd rhs(s.n + s.m);
  rhs.head(s.n) = -g;
  rhs.tail(s.m) = -F;
  Eigen::VectorXd x = s.ldlt.solve(rhs);
  for (int i = 0; i < kRefinements; ++i) x += s.ldlt.solve(rhs - s.kkt * x);
  const double residual = (rhs - s.kkt * x).norm();
  if (!x.allFinite() || !(residual <= 1e-9 * (1 + rhs.norm())))
    throw NumericalError("seamless: the Newton step's KKT system is singular (the constraint Jacobian lost rank)");
  return x.head(s.n);
}

}  // namespace rq
