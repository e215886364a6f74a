// The paper's "conformal structure deformation" (DESIGN.md §3.2) done at the metric level: edge
// lengths whose layout is seamless (quarter-turn transitions) and boundary-aligned.
#pragma once
#include <vector>

#include "ricciquad/core/diagnostics.h"
#include "ricciquad/mesh/mesh.h"

namespace rq {

struct SeamlessOptions {
  double tolerance = 1e-12;   // max |constraint| (radians) at convergence
  int max_iterations = 100;
  ProgressSink progress;
};

/// Edge lengths of a flat cone metric with the target angle sums whose handle holonomies and
/// boundary-loop alignments are multiples of π/2, on the input triangulation.
struct SeamlessMetric {
  EdgeData<double> lengths;
  int iterations = 0;
  int handle_loops = 0;                   // 2g
  int boundary_paths = 0;                 // b − 1
  double initial_angle_error = 0;         // max |angle sum − target| of the input metric
  double initial_rotation_error = 0;      // max distance of a handle rotation to k·π/2, before
  double initial_alignment_error = 0;     // same for the boundary paths (loop j vs loop 0)
  double max_constraint_error = 0;        // max |constraint| at convergence (≤ tolerance)
  std::vector<double> residual_history;   // max |constraint| after each iteration, first = initial
  double seconds = 0;
};

/// Newton's method on per-edge log-lengths λ with minimal-norm steps d = −Jᵀ(JJᵀ)⁻¹F for the
/// constraints F = (angle sum − target at every vertex but one; rotation of every handle loop and
/// boundary path − its value rounded to k·π/2), Jacobian from the cotangent formulas, line search
/// on ‖F‖ rejecting degenerate triangles (Capouellez–Zorin 2024, "Seamless parametrization in
/// Penner coordinates", on a fixed triangulation). Start from the Ricci-flow lengths so the
/// rounding is meaningful. Throws InputError on mismatched sizes, non-positive lengths or targets
/// that violate Gauss–Bonnet, NumericalError when the rounded holonomy cannot be reached.
SeamlessMetric seamless_metric(const Mesh& mesh, const EdgeData<double>& ricci_lengths,
                               const VertexData<double>& target_angles, const SeamlessOptions& options = {});

/// The multiple of π/2 nearest to `angle`.
double nearest_quarter_turn(double angle);

}  // namespace rq
