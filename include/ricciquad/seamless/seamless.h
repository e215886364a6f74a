// The paper's "conformal structure deformation" (docs/design.md §7) done at the metric level: edge
// lengths whose layout is seamless (quarter-turn transitions) and boundary-aligned.
#pragma once
#include <optional>
#include <vector>

#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/conformal/delaunay_flips.h"
#include "ricciquad/core/diagnostics.h"
#include "ricciquad/field/cross_field.h"
#include "ricciquad/mesh/mesh.h"

namespace rq {

struct SeamlessOptions {
  double tolerance = 1e-12;   // max |constraint| (radians) at convergence
  int max_iterations = 100;
  ProgressSink progress;
  /// When set, the loops' quarter-turn targets are this field's own holonomy
  /// (field_loop_rotations, field_holonomy.h) instead of the input metric's rounded to k·π/2.
  /// The field must live on the same mesh.
  std::optional<CrossField> holonomy_field;
  /// Feature curves (per edge of the mesh; empty for none): every sector between them at a vertex
  /// gets its angle sum from `sectors` instead of the vertex its total, and each group of feature
  /// curves is aligned (holonomy_loops), so every feature curve becomes an axis-aligned iso-line.
  /// No flip touches a feature edge.
  EdgeData<char> feature;
  std::vector<SectorValence> sectors;
};

/// Edge lengths of a flat cone metric with the target angle sums whose handle holonomies and
/// boundary-loop alignments are multiples of π/2, on the input triangulation or, when the
/// deformation flipped edges, on the triangulation `faces`.
struct SeamlessMetric {
  EdgeData<double> lengths;               // per edge of the input mesh, or of Mesh(#V, faces) after flips
  Eigen::MatrixXi faces;                  // after flips (empty without): the metric's triangulation
  FlipHistory flips;                      // the metric-preserving flips from the input triangulation
  int iterations = 0;                     // Newton steps (fresh or chord)
  int handle_loops = 0;                   // 2g
  int boundary_paths = 0;                 // b − 1 (boundary loops aligned through features need none)
  int feature_paths = 0;                  // feature curve groups on no boundary loop, but the first
  int dependent_loops = 0;                // loops implied by the others and the sector rows (dropped, checked)
  double initial_angle_error = 0;         // max |angle sum − target| of the input metric
  double initial_rotation_error = 0;      // max distance of a handle rotation to k·π/2, before
  double initial_alignment_error = 0;     // same for the boundary paths (loop j vs loop 0)
  double max_constraint_error = 0;        // max |constraint| at convergence, including the vertex
                                          // implied by Gauss–Bonnet (≈ tolerance, may exceed it a bit)
  std::vector<double> residual_history;   // max |constraint| after each iteration, first = initial
  double seconds = 0;
};

/// Newton's method on per-edge log-lengths λ (Capouellez–Zorin 2024, "Seamless parametrization
/// in Penner coordinates", here on the fixed input triangulation) for the constraints F = (angle
/// sum − target at every vertex but one — the last follows by Gauss–Bonnet and is verified; the
/// rotation of every handle loop and boundary path − its initial value rounded to k·π/2), with
/// the Jacobian from the cotangent formulas. Each step is the constrained minimal-norm step in
/// the norm Σ_c w_c·Δθ_c² + ε|Δλ|² (as-conformal-as-possible), w_c raised by a barrier on corners
/// below 10° whose gradient also opens them while far from convergence — in its diagonal
/// (Jacobi) approximation, solved in the space of the constraint multipliers
/// (vertex_space_step.h; 4–7× faster than the full norm in the edge space was, bench/RESULTS.md);
/// chord steps re-use the factorization while they converge fast; backtracking on ‖F‖ rejects
/// degenerate triangles. When degenerating triangles cut a fresh step to 1/64 or less, the
/// triangulation is made intrinsically Delaunay in the current metric by metric-preserving
/// flips (flip_to_delaunay) and the loops are carried through them (transport_loops), keeping
/// their targets; the result then names its triangulation (`faces`, `flips`; seamless_mesh).
/// Start from the Ricci-flow lengths so the rounding is meaningful.
/// Throws InputError on mismatched sizes, non-positive lengths, a disconnected mesh or targets
/// that violate Gauss–Bonnet; NumericalError, naming the worst constraint, when the rounded
/// holonomy cannot be reached on this triangulation (never returns a metric that misses it).
SeamlessMetric seamless_metric(const Mesh& mesh, const EdgeData<double>& ricci_lengths,
                               const VertexData<double>& target_angles, const SeamlessOptions& options = {});

/// The triangulation `metric.lengths` is on: `input` itself, or Mesh(#V, metric.faces) when the
/// deformation flipped edges.
Mesh seamless_mesh(const Mesh& input, const SeamlessMetric& metric);

/// The multiple of π/2 nearest to `angle`.
double nearest_quarter_turn(double angle);

}  // namespace rq
