// Least-squares distribution of the closure error of a layout (face rotations, then positions).
#include "ricciquad/layout/closure_least_squares.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>

#include "ricciquad/core/error.h"

namespace rq {

namespace {

// Conjugate gradients minimise the least-squares objective over growing Krylov spaces, so even
// a truncated solve improves on the start; the residual measures the local imbalance that the
// solve spreads out, hence a relative residual target and a cap on the work.
constexpr double relative_tolerance = 1e-6;
constexpr int max_iterations = 100;

/// Graph Laplacian over n nodes, node `pinned` removed (its value is 0 in the solution);
/// `links` lists (a, b) pairs, one unit weight each.
class PinnedLaplacian {
 public:
  PinnedLaplacian(int n, int pinned, const std::vector<std::pair<int, int>>& links) : n_(n), pinned_(pinned) {
    std::vector<Eigen::Triplet<double>> entries;
    for (const auto& [a, b] : links) {
      if (a == b) continue;
      for (const auto& [i, j] : {std::pair{a, b}, std::pair{b, a}}) {
        if (i == pinned_) continue;
        entries.emplace_back(reduced(i), reduced(i), 1.0);
        if (j != pinned_) entries.emplace_back(reduced(i), reduced(j), -1.0);
      }
    }
    matrix_.resize(n_ - 1, n_ - 1);
    matrix_.setFromTriplets(entries.begin(), entries.end());
    solver_.setTolerance(relative_tolerance);
    solver_.setMaxIterations(max_iterations);
    solver_.compute(matrix_);   // the solver keeps a reference to matrix_
  }

  /// Solves L·x = rhs (one column per right-hand side, n rows; the pinned row is ignored).
  Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs) const {
    Eigen::MatrixXd reduced_rhs(n_ - 1, rhs.cols());
    for (int i = 0; i < n_; ++i)
      if (i != pinned_) reduced_rhs.row(reduced(i)) = rhs.row(i);
    Eigen::MatrixXd reduced_x(n_ - 1, rhs.cols());
    for (int c = 0; c < rhs.cols(); ++c) reduced_x.col(c) = solver_.solve(reduced_rhs.col(c));
    if (!reduced_x.allFinite()) throw NumericalError("layout: the least-squares layout solve produced non-finite values");
    Eigen::MatrixXd x = Eigen::MatrixXd::Zero(n_, rhs.cols());
    for (int i = 0; i < n_; ++i)
      if (i != pinned_) x.row(i) = reduced_x.row(reduced(i));
    return x;
  }

 private:
  int reduced(int i) const { return i < pinned_ ? i : i - 1; }
  int n_, pinned_;
  Eigen::SparseMatrix<double> matrix_;
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> solver_;
};

/// direction(twin h) − direction(h) − π wrapped to (−π, π], for an interior halfedge h.
double mismatch(const Mesh& mesh, const std::vector<double>& direction, Halfedge h) {
  return std::remainder(direction[mesh.twin(h).idx] - direction[h.idx] - M_PI, 2 * M_PI);
}

bool crosses_between_faces(const Mesh& mesh, const CutGraph& cut, int e) {
  return !mesh.isBoundary(Edge{e}) && !cut.is_cut[e];
}

}  // namespace

double max_direction_mismatch(const Mesh& mesh, const CutGraph& cut, const std::vector<double>& direction) {
  double worst = 0;
  for (int e = 0; e < mesh.nEdges(); ++e)
    if (crosses_between_faces(mesh, cut, e))
      worst = std::max(worst, std::abs(mismatch(mesh, direction, mesh.halfedge(Edge{e}))));
  return worst;
}

void balance_face_rotations(const Mesh& mesh, const CutGraph& cut, int root, std::vector<double>& direction) {
  if (mesh.nFaces() < 2) return;
  std::vector<std::pair<int, int>> links;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(mesh.nFaces(), 1);
  for (int e = 0; e < mesh.nEdges(); ++e) {
    if (!crosses_between_faces(mesh, cut, e)) continue;
    const Halfedge h = mesh.halfedge(Edge{e});
    const int f = mesh.face(h).idx, g = mesh.face(mesh.twin(h)).idx;
    // Minimise Σ (m + ψ_g − ψ_f)²: normal equations L·ψ = b with b_f += m, b_g −= m.
    const double m = mismatch(mesh, direction, h);
    links.emplace_back(f, g);
    rhs(f) += m;
    rhs(g) -= m;
  }
  const Eigen::MatrixXd offset = PinnedLaplacian(mesh.nFaces(), root, links).solve(rhs);
  for (int h = 0; h < mesh.nInteriorHalfedges(); ++h)
    direction[h] = std::remainder(direction[h] + offset(h / 3), 2 * M_PI);
}

void least_squares_positions(const Mesh& mesh, const CutVertices& cut_vertex, const EdgeData<double>& lengths,
                             const std::vector<double>& direction, int pinned, std::vector<Eigen::Vector2d>& positions) {
  if (cut_vertex.count < 2) return;
  std::vector<std::pair<int, int>> links;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(cut_vertex.count, 2);
  for (int h = 0; h < mesh.nInteriorHalfedges(); ++h) {
    const int tail = cut_vertex.id[h], head = cut_vertex.id[mesh.next(Halfedge{h}).idx];
    const double angle = direction[h], length = lengths[mesh.edge(Halfedge{h})];
    const Eigen::Vector2d residual =
        positions[head] - positions[tail] - length * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    links.emplace_back(tail, head);
    rhs.row(head) -= residual.transpose();
    rhs.row(tail) += residual.transpose();
  }
  const Eigen::MatrixXd correction = PinnedLaplacian(cut_vertex.count, pinned, links).solve(rhs);
  for (int i = 0; i < cut_vertex.count; ++i) positions[i] += correction.row(i).transpose();
}

}  // namespace rq
