// The linearized conformal factor: one factorization of the input's cotan Laplacian.
#include "ricciquad/conformal/linear_scale_factor.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {

LinearScaleFactor::LinearScaleFactor(const Mesh& mesh, const EdgeData<double>& lengths)
    : mesh_(mesh),
      angle_sums_(angle_sums(mesh, corner_angles(mesh, lengths))),
      pattern_(laplacian_pattern(mesh, {0})),
      solver_(std::make_unique<SparseCholesky>(pattern_, LinearSolver::Auto)) {
  std::vector<double> values(static_cast<std::size_t>(pattern_.nonzeros()));
  assemble_cotan_laplacian(mesh, pattern_, corner_cotans(mesh, lengths), values);
  if (factorize_with_shift(*solver_, pattern_, values) < 0)
    throw NumericalError("cones: the cotan Laplacian of the input is singular at vertex " +
                         std::to_string(solver_->failed_row()) + " (degenerate triangles around it)");
}

VertexData<double> LinearScaleFactor::solve(const std::vector<std::pair<int, double>>& targets) const {
  Eigen::VectorXd rhs(mesh_.nVertices());
  for (int v = 0; v < mesh_.nVertices(); ++v) rhs[v] = angle_sums_[v] - (mesh_.isBoundary(Vertex{v}) ? M_PI : 2 * M_PI);
  for (const auto& [v, angle] : targets) rhs[v] += (mesh_.isBoundary(Vertex{v}) ? M_PI : 2 * M_PI) - angle;
  rhs[0] = 0;   // the pinned gauge vertex
  const Eigen::VectorXd u = solver_->solve(rhs);
  VertexData<double> out(static_cast<std::size_t>(mesh_.nVertices()));
  for (int v = 0; v < mesh_.nVertices(); ++v) out[v] = u[v];
  return out;
}

VertexData<double> LinearScaleFactor::unit_response(int v) const {
  if (v < 0 || v >= mesh_.nVertices())
    throw std::logic_error("internal error: cones: no vertex " + std::to_string(v) + " for a unit response");
  VertexData<double> out(static_cast<std::size_t>(mesh_.nVertices()), 0.0);
  if (v == 0) return out;   // the pinned gauge vertex: its target never enters the solve
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(mesh_.nVertices());
  rhs[v] = 1;
  const Eigen::VectorXd g = solver_->solve(rhs);
  for (int w = 0; w < mesh_.nVertices(); ++w) out[w] = g[w];
  return out;
}

}  // namespace rq
