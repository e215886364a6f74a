// Discrete Ricci flow: Newton's method on the convex discrete-conformal energy (DESIGN.md §3.1).
#include "ricciquad/conformal/ricci_flow.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include "ricciquad/conformal/conformal_lengths.h"
#include "ricciquad/conformal/cotan_laplacian.h"
#include "ricciquad/conformal/degenerate_triangles.h"
#include "ricciquad/conformal/flow_input.h"
#include "ricciquad/core/error.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {

namespace {

/// The metric at one u: lengths, corner angles and the energy gradient Θ̂ − Θ.
struct FlowState {
  Eigen::VectorXd u;
  EdgeData<double> lengths;
  CornerData<double> angles;
  Eigen::VectorXd gradient;
  double residual = 0;   // max |gradient|
  int worst_vertex = 0;
};

FlowState flow_state(const Mesh& mesh, const EdgeData<double>& lengths0, const VertexData<double>& targets,
                     Eigen::VectorXd u) {
  FlowState s;
  s.u = std::move(u);
  s.lengths = conformal_lengths(mesh, lengths0, s.u);
  s.angles = corner_angles(mesh, s.lengths);
  const VertexData<double> sums = angle_sums(mesh, s.angles);
  s.gradient.resize(mesh.nVertices());
  for (int v = 0; v < mesh.nVertices(); ++v) {
    s.gradient[v] = targets[v] - sums[v];
    if (!(std::abs(s.gradient[v]) <= s.residual)) {   // also catches NaN
      s.residual = std::abs(s.gradient[v]);
      s.worst_vertex = v;
    }
  }
  if (!std::isfinite(s.residual))
    throw NumericalError("conformal: the angle sum at vertex " + std::to_string(s.worst_vertex) +
                         " is not finite (log scales overflowed); the cone targets are unreachable on this mesh");
  return s;
}

std::string describe(const char* what, int iteration, const FlowState& s) {
  std::ostringstream msg;
  msg << "ricci flow: " << what << ' ' << iteration << ", max angle error " << s.residual << " at vertex "
      << s.worst_vertex;
  return msg.str();
}

/// Sufficient-decrease factor of the line search and its smallest step.
constexpr double armijo_c = 1e-4;
constexpr double min_step = 1e-12;

}  // namespace

ConeMetric ricci_flow(const Mesh& mesh, const EdgeData<double>& initial_lengths,
                      const VertexData<double>& target_angles, const RicciFlowOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<int> gauge = checked_gauge_vertices(mesh, initial_lengths, target_angles);
  const LaplacianPattern pattern = laplacian_pattern(mesh, gauge);
  SparseCholesky solver(pattern, options.solver);
  std::vector<double> hessian;

  ConeMetric out;
  FlowState s = flow_state(mesh, initial_lengths, target_angles, Eigen::VectorXd::Zero(mesh.nVertices()));
  out.residual_history.push_back(s.residual);
  while (s.residual > options.tolerance) {
    if (out.iterations == options.max_iterations)
      throw NumericalError(describe("not converged after iteration", out.iterations, s) +
                           "; raise max_iterations, or check that the cones are reachable (refine_around_cones)");
    assemble_cotan_laplacian(mesh, pattern, corner_cotans(mesh, s.lengths), hessian);
    solver.factorize(hessian);
    Eigen::VectorXd rhs = -s.gradient;
    for (int v : gauge) rhs[v] = 0;
    const Eigen::VectorXd step = solver.solve(rhs);

    // Backtracking: accept once ‖Θ̂ − Θ‖₂ has decreased sufficiently (E is convex, and the Newton
    // direction is a descent direction for both E and, near the solution, the gradient norm).
    const double norm0 = s.gradient.norm();
    double t = 1;
    for (;; t *= 0.5) {
      if (t < min_step)
        throw NumericalError(describe("line search failed at iteration", out.iterations + 1, s) +
                             "; the metric is close to degenerate there: refine the mesh near that vertex");
      FlowState trial = flow_state(mesh, initial_lengths, target_angles, s.u + t * step);
      if (trial.gradient.norm() <= (1 - armijo_c * t) * norm0) {
        s = std::move(trial);
        break;
      }
    }
    ++out.iterations;
    out.residual_history.push_back(s.residual);
    if (options.progress) options.progress(describe("iteration", out.iterations, s));
  }

  require_nondegenerate_triangles(mesh, s.angles, target_angles);
  out.u = VertexData<double>(static_cast<std::size_t>(mesh.nVertices()));
  for (int v = 0; v < mesh.nVertices(); ++v) out.u[v] = s.u[v];
  out.lengths = std::move(s.lengths);
  out.max_angle_error = s.residual;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace rq
