// Discrete Ricci flow: Newton's method on the convex discrete-conformal energy (docs/design.md §5).
#include "ricciquad/conformal/ricci_flow.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>

#include "ricciquad/conformal/conformal_energy.h"
#include "ricciquad/conformal/conformal_lengths.h"
#include "ricciquad/conformal/cotan_laplacian.h"
#include "ricciquad/conformal/degenerate_triangles.h"
#include "ricciquad/conformal/delaunay_flips.h"
#include "ricciquad/conformal/flow_input.h"
#include "ricciquad/core/error.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {

namespace {

/// The metric at one u: lengths, corner angles and the energy gradient Θ̂ − Θ. At a gauge vertex
/// the gradient is set to 0 and its error kept apart: Σ_v (Θ̂_v − Θ_v) = Σ Θ̂ − π·#F for every u,
/// so there it converges to the floating-point Gauss–Bonnet defect of the targets, not to 0.
struct FlowState {
  Eigen::VectorXd u;
  EdgeData<double> lengths;
  CornerData<double> angles;
  Eigen::VectorXd gradient;
  double residual = 0;   // max |gradient| over the other vertices
  int worst_vertex = 0;
  double gauge_error = 0;   // max |Θ̂ − Θ| over the gauge vertices
  int version = 0;          // the triangulation the per-edge data belong to (NewtonFlow)
};

FlowState flow_state(const Mesh& mesh, const EdgeData<double>& lengths0, const VertexData<double>& targets,
                     const std::vector<char>& gauge, Eigen::VectorXd u) {
  FlowState s;
  s.u = std::move(u);
  s.lengths = conformal_lengths(mesh, lengths0, s.u);
  s.angles = corner_angles(mesh, s.lengths);
  const VertexData<double> sums = angle_sums(mesh, s.angles);
  s.gradient.resize(mesh.nVertices());
  for (int v = 0; v < mesh.nVertices(); ++v) {
    s.gradient[v] = targets[v] - sums[v];
    if (gauge[v]) {
      s.gauge_error = std::max(s.gauge_error, std::abs(s.gradient[v]));
      s.gradient[v] = 0;
    }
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
/// Largest change of any log scale u in one step (a trust region against wild first steps).
constexpr double max_scale_change = 1.0;
/// Relative round-off of an energy evaluation: ε·(|E| + #corners).
constexpr double energy_roundoff = 1e-13;
/// A step with the previous factorization is tried after a full Newton step that shrank the
/// residual at least this much, and kept when it shrinks ‖Θ̂ − Θ‖₂ at least chord_contraction.
constexpr double reuse_after_contraction = 0.1;
constexpr double chord_contraction = 0.25;

/// The Newton iteration with its solver state, on a fixed triangulation or, with `history`, on
/// the triangulation kept intrinsically Delaunay by Ptolemy flips before every evaluation.
class NewtonFlow {
 public:
  NewtonFlow(Mesh mesh, EdgeData<double> lengths0, const VertexData<double>& targets, std::vector<int> gauge,
             LinearSolver solver, FlipHistory* history, EdgeData<char> keep = {})
      : mesh_(std::move(mesh)), lengths0_(std::move(lengths0)), targets_(targets), gauge_(std::move(gauge)),
        solver_kind_(solver), history_(history), keep_(std::move(keep)) {
    rebuild_pattern();
  }

  /// The metric at u, after flipping to the Delaunay triangulation of u when flips are on.
  FlowState state(Eigen::VectorXd u) {
    if (history_ && flip_to_delaunay(mesh_, lengths0_, u, *history_, keep_) > 0) ++version_;
    FlowState s = flow_state(mesh_, lengths0_, targets_, pattern_.pinned, std::move(u));
    s.version = version_;
    return s;
  }

  /// One iteration from s: a chord step with the previous factorization when the last step
  /// converged fast and this one keeps doing so, otherwise a Newton step (Hessian = cotan
  /// Laplacian at s) with backtracking. Returns the accepted state.
  FlowState step(FlowState s, int iteration) {
    if (reuse_next_) {
      FlowState trial = state(s.u + direction(s));
      if (trial.gradient.norm() <= chord_contraction * s.gradient.norm()) {
        reuse_next_ = trial.residual <= reuse_after_contraction * s.residual;
        return trial;
      }
    }
    current(s);
    factorize_hessian(s, iteration);
    const Eigen::VectorXd d = direction(s);
    const double slope = s.gradient.dot(d);   // directional derivative of E: −gᵀH⁻¹g < 0
    const double norm0 = s.gradient.norm();
    const double energy0 = energy(s);
    const double roundoff = energy_roundoff * (std::abs(energy0) + mesh_.nCorners());
    // Backtracking with Armijo on the convex energy E; where the predicted decrease is below the
    // round-off of E (near the solution), on ‖Θ̂ − Θ‖₂ instead.
    const double t0 = std::min(1.0, max_scale_change / d.lpNorm<Eigen::Infinity>());
    for (double t = t0; t >= min_step; t *= 0.5) {
      FlowState trial = state(s.u + t * d);
      const bool accept = -armijo_c * t * slope > roundoff
                              ? energy(trial) <= energy0 + armijo_c * t * slope
                              : trial.gradient.norm() <= (1 - armijo_c * t) * norm0;
      if (accept) {
        reuse_next_ = t == 1 && trial.residual <= reuse_after_contraction * s.residual;
        return trial;
      }
    }
    throw NumericalError(describe("line search failed at iteration", iteration, s) +
                         "; the metric is close to degenerate there: refine the mesh near that vertex");
  }

  /// s re-evaluated when a later evaluation flipped the triangulation under it (its per-edge
  /// data then belong to another triangulation).
  void current(FlowState& s) {
    if (s.version != version_) s = state(s.u);
  }

  /// The energy at s, which must belong to the current triangulation; with flips it includes
  /// flip_invariant_offset.
  double energy(const FlowState& s) const {
    return conformal_energy(mesh_, s.lengths, s.angles, targets_, s.u) +
           (history_ ? flip_invariant_offset(mesh_, lengths0_) : 0);
  }

  int factorizations() const { return factorizations_; }
  const Mesh& mesh() const { return mesh_; }
  const EdgeData<double>& base_lengths() const { return lengths0_; }

 private:
  /// Factorizes the cotan Laplacian at s. Where triangles have degenerated (extended angles,
  /// cotan 0) it may be only semi-definite: then a growing multiple of the identity is added
  /// (Levenberg–Marquardt), which keeps the step a descent direction of E.
  void factorize_hessian(const FlowState& s, int iteration) {
    if (pattern_version_ != version_) rebuild_pattern();
    assemble_cotan_laplacian(mesh_, pattern_, corner_cotans(mesh_, s.lengths), hessian_);
    const int done = factorize_with_shift(*solver_, pattern_, hessian_);
    if (done < 0)
      throw NumericalError("conformal: at iteration " + std::to_string(iteration) +
                           " the Hessian is singular at vertex " + std::to_string(solver_->failed_row()) +
                           " (every triangle around it has degenerated); refine the mesh near that vertex "
                           "(refine_around_cones) or move the cone away from it");
    factorizations_ += done;
  }

  /// The sparsity pattern and symbolic factorization of the current triangulation.
  void rebuild_pattern() {
    pattern_ = laplacian_pattern(mesh_, gauge_);
    solver_ = std::make_unique<SparseCholesky>(pattern_, solver_kind_);
    pattern_version_ = version_;
  }

  /// Newton direction H⁻¹(Θ − Θ̂) with the current factorization; gauge vertices stay fixed.
  Eigen::VectorXd direction(const FlowState& s) const {
    return solver_->solve(-s.gradient);
  }

  Mesh mesh_;
  EdgeData<double> lengths0_;
  const VertexData<double>& targets_;
  std::vector<int> gauge_;
  LinearSolver solver_kind_;
  FlipHistory* history_;
  EdgeData<char> keep_;   // edges never flipped (feature curves)
  int version_ = 0;           // bumped by every evaluation that flipped an edge
  int pattern_version_ = 0;   // the version pattern_ and solver_ were built for
  LaplacianPattern pattern_;
  std::unique_ptr<SparseCholesky> solver_;
  std::vector<double> hessian_;
  bool reuse_next_ = false;
  int factorizations_ = 0;
};

/// Newton iterations from u0 to the tolerance; the flow's statistics in `out`.
FlowState run_flow(NewtonFlow& newton, const RicciFlowOptions& options, ConeMetric& out, Eigen::VectorXd u0) {
  const auto start = std::chrono::steady_clock::now();
  FlowState s = newton.state(std::move(u0));
  out.residual_history.push_back(s.residual);
  while (s.residual > options.tolerance) {
    if (out.iterations == options.max_iterations)
      throw NumericalError(describe("not converged after iteration", out.iterations, s) +
                           "; raise max_iterations, or check that the cones are reachable (refine_around_cones)");
    s = newton.step(std::move(s), out.iterations + 1);
    ++out.iterations;
    out.residual_history.push_back(s.residual);
    if (options.progress) options.progress(describe("iteration", out.iterations, s));
  }
  newton.current(s);
  out.factorizations = newton.factorizations();
  out.u = VertexData<double>(static_cast<std::size_t>(s.u.size()));
  for (int v = 0; v < s.u.size(); ++v) out.u[v] = s.u[v];
  out.max_angle_error = s.residual;
  out.gauss_bonnet_defect = s.gauge_error;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return s;
}

/// RicciFlowOptions::initial_u as a start: one value per vertex, 0 at the gauge vertices.
Eigen::VectorXd initial_scales(const Mesh& mesh, const RicciFlowOptions& options, const std::vector<int>& gauge) {
  if (static_cast<int>(options.initial_u.size()) != mesh.nVertices())
    throw InputError("conformal: the initial log scales have " + std::to_string(options.initial_u.size()) +
                     " values for " + std::to_string(mesh.nVertices()) + " vertices; give one per vertex");
  Eigen::VectorXd u0(mesh.nVertices());
  for (int v = 0; v < mesh.nVertices(); ++v) u0[v] = options.initial_u[v];
  for (int g : gauge) u0[g] = 0;
  if (!u0.allFinite()) throw InputError("conformal: the initial log scales are not all finite");
  return u0;
}

/// Where Newton starts: initial_u when its energy is below that of u = 0, else u = 0. A
/// heuristic: for self-concordant energies the damped Newton steps are bounded by the energy
/// above the minimum, and a metric made for cones elsewhere can be a worse start than none (its
/// log singularities sit at the old cones; bench/RESULTS.md, "Editor edits").
Eigen::VectorXd flow_start(NewtonFlow& newton, const RicciFlowOptions& options, const std::vector<int>& gauge) {
  Eigen::VectorXd zero = Eigen::VectorXd::Zero(newton.mesh().nVertices());
  Eigen::VectorXd warm = initial_scales(newton.mesh(), options, gauge);
  const double warm_energy = newton.energy(newton.state(warm)), zero_energy = newton.energy(newton.state(zero));
  return warm_energy < zero_energy ? warm : zero;
}

}  // namespace

ConeMetric ricci_flow(const Mesh& mesh, const EdgeData<double>& initial_lengths,
                      const VertexData<double>& target_angles, const RicciFlowOptions& options) {
  const std::vector<int> gauge = checked_gauge_vertices(mesh, initial_lengths, target_angles);
  ConeMetric out;
  auto flow_from = [&](bool warm) {
    NewtonFlow newton(mesh, initial_lengths, target_angles, gauge, options.solver, nullptr);
    Eigen::VectorXd u0 = warm ? flow_start(newton, options, gauge) : Eigen::VectorXd::Zero(mesh.nVertices());
    out = ConeMetric{};
    return run_flow(newton, options, out, std::move(u0));
  };
  std::optional<FlowState> s;
  if (options.initial_u.size() > 0) {
    try {
      s = flow_from(true);
    } catch (const NumericalError&) {   // retried from u = 0 below, as without a start
    }
  }
  if (!s) s = flow_from(false);
  if (options.check_degenerate) require_nondegenerate_triangles(mesh, s->angles, target_angles);
  out.lengths = std::move(s->lengths);
  return out;
}

DelaunayConeMetric delaunay_ricci_flow(const Mesh& mesh, const EdgeData<double>& initial_lengths,
                                       const VertexData<double>& target_angles, const RicciFlowOptions& options) {
  DelaunayConeMetric out;
  NewtonFlow newton(mesh, initial_lengths, target_angles, checked_gauge_vertices(mesh, initial_lengths, target_angles),
                    options.solver, &out.history, feature_edge_flags(mesh, options.features));
  FlowState s = run_flow(newton, options, out.metric, Eigen::VectorXd::Zero(mesh.nVertices()));
  out.mesh = newton.mesh();
  out.base_lengths = newton.base_lengths();
  out.metric.flips = static_cast<int>(out.history.flips.size());
  if (options.check_degenerate) require_nondegenerate_triangles(out.mesh, s.angles, target_angles);
  out.metric.lengths = std::move(s.lengths);
  return out;
}

}  // namespace rq
