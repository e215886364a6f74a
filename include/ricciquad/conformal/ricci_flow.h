// Discrete Ricci flow (docs/design.md §5): a flat cone metric with prescribed angle sums.
#pragma once
#include <vector>

#include "ricciquad/conformal/delaunay_flips.h"
#include "ricciquad/mesh/feature_edges.h"
#include "ricciquad/conformal/sparse_cholesky.h"
#include "ricciquad/core/diagnostics.h"
#include "ricciquad/mesh/mesh.h"

namespace rq {

struct RicciFlowOptions {
  double tolerance = 1e-10;   // max |target − angle sum| at convergence (gauge vertices aside)
  int max_iterations = 200;
  ProgressSink progress;
  LinearSolver solver = LinearSolver::Auto;   // Newton system backend (sparse_cholesky.h)
  bool check_degenerate = true;   // false: return a converged metric even with degenerate triangles
  /// ricci_flow only: log scales to start Newton from instead of u = 0, one per vertex (e.g. the
  /// previous metric of an edit on the same triangulation; gauge vertices start at 0), taken when
  /// its energy is below u = 0's. The energy is convex with a unique minimiser in the gauge
  /// (design §5), so the metric is the same up to `tolerance`; a start that does not converge is
  /// retried from u = 0. Empty: from u = 0. Throws InputError unless one finite value per vertex.
  VertexData<double> initial_u;
  /// delaunay_ricci_flow only: feature curves (vertex pairs, feature_edges.h) whose edges are
  /// never flipped, so they stay edges of the triangulation the later stages align to.
  FeatureCurves features;
};

/// Tolerance on Gauss–Bonnet: |Σ curvature of the targets − 2π·χ| per connected component.
constexpr double gauss_bonnet_tolerance = 1e-9;

/// A discrete conformal metric: per-vertex log scale u and the resulting edge lengths
/// l_ij = exp((u_i+u_j)/2)·l⁰_ij on the mesh's own triangulation.
struct ConeMetric {
  VertexData<double> u;
  EdgeData<double> lengths;
  int iterations = 0;
  int flips = 0;                          // Ptolemy flips made (delaunay_ricci_flow)
  int factorizations = 0;                 // numeric Hessian factorizations (≤ iterations)
  std::vector<double> residual_history;   // max |angle error| after each iteration, first = initial
  double max_angle_error = 0;             // max |Θ̂ − Θ| over every vertex but the gauge vertices
  /// |Θ̂ − Θ| at the gauge vertices: Σ_v (Θ̂_v − Θ_v) = Σ Θ̂ − π·#F for every metric, so there the
  /// error is the targets' floating-point Gauss–Bonnet defect (≈ #V·1e-16 from rounding π),
  /// which no metric can remove; at most gauss_bonnet_tolerance plus the other residuals.
  double gauss_bonnet_defect = 0;
  double seconds = 0;
};

/// Newton's method on the convex discrete-conformal energy (Luo 2004; Springborn–Schröder–
/// Pinkall 2008; Gu–Luo–Sun–Wu 2018): Hessian = cotan Laplacian, CHOLMOD with re-used
/// symbolic factorization, backtracking line search, gauge fixed. Throws NumericalError when
/// it does not converge or the converged metric has degenerate triangles (naming where).
/// Energy convention: E(u) with ∇E = Θ̂ − Θ(u) and ∇²E = cotan Laplacian (convex). Gauge: u = 0
/// at the first vertex of every connected component (its row and column are replaced by the
/// identity; the step of the others is the exact Newton step, since E is invariant under
/// u ↦ u + const). Boundary vertices are ordinary unknowns whose targets are angle sums.
/// Steps: a Newton step with backtracking (Armijo on E, or, where the predicted decrease is
/// below E's round-off, sufficient decrease of ‖Θ̂ − Θ‖₂); after a full step that cut the residual tenfold, the next step first
/// re-uses the last factorization (a chord step) and keeps it if ‖Θ̂ − Θ‖₂ shrinks fourfold.
/// Throws InputError when sizes mismatch, lengths are not positive, or the targets violate
/// Gauss–Bonnet (Σ Θ̂ over a component ≠ π·#faces) by more than gauss_bonnet_tolerance.
ConeMetric ricci_flow(const Mesh& mesh, const EdgeData<double>& initial_lengths,
                      const VertexData<double>& target_angles, const RicciFlowOptions& options = {});

/// A flat cone metric on an intrinsic triangulation: `mesh` is the input's triangulation after
/// the flips of `history`, `base_lengths` its Ptolemy-updated lengths (the input metric carried
/// through the flips), and metric.lengths = e^((u_i+u_j)/2)·base_lengths on it.
struct DelaunayConeMetric {
  Mesh mesh;
  EdgeData<double> base_lengths;
  FlipHistory history;
  ConeMetric metric;
};

/// ricci_flow with the triangulation kept intrinsically Delaunay: before every evaluation the
/// edges that are not Delaunay in the metric at u are flipped with the Ptolemy length update
/// (flip_to_delaunay). The energy is then C¹ and convex on all of R^V and Newton converges
/// for any targets satisfying Gauss–Bonnet (Gu, Luo, Sun, Wu 2018; Springborn 2020;
/// Gillespie, Springborn, Crane 2021), without the degenerate triangles a fixed triangulation
/// may need. Boundary edges are never flipped. Throws as ricci_flow does.
DelaunayConeMetric delaunay_ricci_flow(const Mesh& mesh, const EdgeData<double>& initial_lengths,
                                       const VertexData<double>& target_angles, const RicciFlowOptions& options = {});

}  // namespace rq
