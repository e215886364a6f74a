// Sparse symmetric positive-definite solver with the symbolic analysis done once (docs/design.md §5).
#pragma once
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "ricciquad/conformal/cotan_laplacian.h"

namespace rq {

/// Which factorization backs SparseCholesky.
enum class LinearSolver {
  Auto,            // SimplicialLDLT below auto_solver_threshold vertices, CHOLMOD above
  Cholmod,         // CHOLMOD supernodal LLᵀ (uses the system BLAS)
  SimplicialLDLT   // Eigen's simplicial LDLᵀ with AMD ordering
};

/// Size (rows) from which LinearSolver::Auto picks CHOLMOD (measured in bench/RESULTS.md).
constexpr int auto_solver_threshold = 10000;

/// Factorizes matrices that all share one LaplacianPattern: the fill-reducing ordering and
/// symbolic factorization are computed in the constructor, each factorize() is numeric only.
class SparseCholesky {
 public:
  SparseCholesky(const LaplacianPattern& pattern, LinearSolver solver);
  ~SparseCholesky();
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  /// Numeric factorization of the matrix with the pattern's lower-triangle `values`; false when
  /// the matrix is not (numerically) positive definite, see failed_row(). Throws NumericalError
  /// when the solver itself fails (out of memory).
  bool factorize(const std::vector<double>& values);
  /// The row (vertex) where the last failed factorization found a non-positive pivot.
  int failed_row() const { return failed_row_; }
  /// Solves A·x = b with the last factorization.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  /// The backend actually used (Auto resolved).
  LinearSolver backend() const { return backend_; }

  class Backend;

 private:
  LinearSolver backend_;
  int failed_row_ = -1;
  std::unique_ptr<Backend> impl_;
};

/// Factorizes the pattern's matrix `values`, and while it is not positive definite adds a
/// growing multiple of its mean diagonal (1e-14, 1e-12, … up to 1e-2 of it) to the diagonal of
/// the unpinned rows (Levenberg–Marquardt: a cotan Laplacian with negative weights may be only
/// semi-definite). Returns the number of factorizations, or −1 when even the largest shift
/// fails (solver.failed_row() says where).
int factorize_with_shift(SparseCholesky& solver, const LaplacianPattern& pattern, std::vector<double>& values);

}  // namespace rq
