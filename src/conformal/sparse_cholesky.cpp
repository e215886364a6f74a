// CHOLMOD supernodal and Eigen SimplicialLDLT behind one interface (docs/design.md §5).
#include "ricciquad/conformal/sparse_cholesky.h"

#include <suitesparse/cholmod.h>

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <string>

#include "ricciquad/core/error.h"

namespace rq {

class SparseCholesky::Backend {
 public:
  virtual ~Backend() = default;
  /// Numeric factorization; returns the row of a non-positive pivot, or −1 on success.
  virtual int factorize(const std::vector<double>& values) = 0;
  virtual Eigen::VectorXd solve(const Eigen::VectorXd& b) const = 0;
};

namespace {

class CholmodBackend final : public SparseCholesky::Backend {
 public:
  explicit CholmodBackend(const LaplacianPattern& p) {
    cholmod_start(&common_);
    common_.supernodal = CHOLMOD_SUPERNODAL;
    common_.print = 0;
    common_.error_handler = nullptr;
    const auto n = static_cast<std::size_t>(p.size);
    matrix_ = cholmod_allocate_sparse(n, n, static_cast<std::size_t>(p.nonzeros()), 1, 1, -1, CHOLMOD_REAL, &common_);
    if (!matrix_) throw NumericalError("conformal: CHOLMOD could not allocate the Hessian (out of memory?)");
    std::copy(p.column_start.begin(), p.column_start.end(), static_cast<int*>(matrix_->p));
    std::copy(p.row_index.begin(), p.row_index.end(), static_cast<int*>(matrix_->i));
    std::fill_n(static_cast<double*>(matrix_->x), p.nonzeros(), 0.0);
    factor_ = cholmod_analyze(matrix_, &common_);
    if (!factor_) throw NumericalError("conformal: CHOLMOD symbolic analysis failed (status " +
                                       std::to_string(common_.status) + ")");
  }
  ~CholmodBackend() override {
    cholmod_free_factor(&factor_, &common_);
    cholmod_free_sparse(&matrix_, &common_);
    cholmod_finish(&common_);
  }
  int factorize(const std::vector<double>& values) override {
    std::copy(values.begin(), values.end(), static_cast<double*>(matrix_->x));
    const int ok = cholmod_factorize(matrix_, factor_, &common_);
    if (common_.status == CHOLMOD_NOT_POSDEF) {
      const int k = static_cast<int>(factor_->minor);
      return factor_->Perm ? static_cast<const int*>(factor_->Perm)[k] : k;
    }
    if (!ok || common_.status < CHOLMOD_OK)
      throw NumericalError("conformal: CHOLMOD factorization failed (status " + std::to_string(common_.status) + ")");
    return -1;
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const override {
    cholmod_dense rhs{};
    rhs.nrow = rhs.d = static_cast<std::size_t>(b.size());
    rhs.ncol = 1;
    rhs.nzmax = rhs.nrow;
    rhs.x = const_cast<double*>(b.data());
    rhs.xtype = CHOLMOD_REAL;
    rhs.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* x = cholmod_solve(CHOLMOD_A, factor_, &rhs, &common_);
    if (!x) throw NumericalError("conformal: CHOLMOD solve failed (status " + std::to_string(common_.status) + ")");
    Eigen::VectorXd out = Eigen::Map<const Eigen::VectorXd>(static_cast<const double*>(x->x), b.size());
    cholmod_free_dense(&x, &common_);
    return out;
  }

 private:
  mutable cholmod_common common_{};
  cholmod_sparse* matrix_ = nullptr;
  cholmod_factor* factor_ = nullptr;
};

class EigenLdltBackend final : public SparseCholesky::Backend {
 public:
  explicit EigenLdltBackend(const LaplacianPattern& p) : matrix_(p.size, p.size) {
    matrix_.reserve(p.nonzeros());
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(static_cast<std::size_t>(p.nonzeros()));
    for (int j = 0; j < p.size; ++j)
      for (int s = p.column_start[j]; s < p.column_start[j + 1]; ++s) entries.emplace_back(p.row_index[s], j, 1.0);
    matrix_.setFromTriplets(entries.begin(), entries.end());   // same order as the pattern's slots
    ldlt_.analyzePattern(matrix_);
  }
  int factorize(const std::vector<double>& values) override {
    std::copy(values.begin(), values.end(), matrix_.valuePtr());
    ldlt_.factorize(matrix_);
    const int bad = first_nonpositive_pivot();
    if (bad < 0 && ldlt_.info() != Eigen::Success) return 0;
    return bad;
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const override { return ldlt_.solve(b); }

 private:
  /// Vertex of the first pivot D_kk ≤ 0 (LDLᵀ accepts indefinite matrices silently), or −1.
  int first_nonpositive_pivot() const {
    const Eigen::VectorXd d = ldlt_.vectorD();
    for (int k = 0; k < d.size(); ++k)
      if (!(d[k] > 0)) return ldlt_.permutationPinv().indices()[k];
    return -1;
  }
  Eigen::SparseMatrix<double> matrix_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt_;
};

}  // namespace

SparseCholesky::SparseCholesky(const LaplacianPattern& pattern, LinearSolver solver)
    : backend_(solver == LinearSolver::Auto
                   ? (pattern.size < auto_solver_threshold ? LinearSolver::SimplicialLDLT : LinearSolver::Cholmod)
                   : solver) {
  if (backend_ == LinearSolver::Cholmod) impl_ = std::make_unique<CholmodBackend>(pattern);
  else impl_ = std::make_unique<EigenLdltBackend>(pattern);
}

SparseCholesky::~SparseCholesky() = default;

bool SparseCholesky::factorize(const std::vector<double>& values) {
  failed_row_ = impl_->factorize(values);
  return failed_row_ < 0;
}

Eigen::VectorXd SparseCholesky::solve(const Eigen::VectorXd& b) const { return impl_->solve(b); }

int factorize_with_shift(SparseCholesky& solver, const LaplacianPattern& pattern, std::vector<double>& values) {
  constexpr double max_shift = 1e-2;
  double mean_diagonal = 0;
  for (int slot : pattern.diagonal_slot) mean_diagonal += values[static_cast<std::size_t>(slot)] / pattern.size;
  int factorizations = 1;
  for (double shift = max_shift * 1e-12; !solver.factorize(values); shift *= 100, ++factorizations) {
    if (shift > max_shift) return -1;
    for (int v = 0; v < pattern.size; ++v)
      if (!pattern.pinned[static_cast<std::size_t>(v)]) values[static_cast<std::size_t>(pattern.diagonal_slot[static_cast<std::size_t>(v)])] += shift * mean_diagonal;
  }
  return factorizations;
}

}  // namespace rq
