// Discrete Ricci flow (DESIGN.md §3.1): a flat cone metric with prescribed angle sums.
#pragma once
#include <vector>

#include "ricciquad/core/diagnostics.h"
#include "ricciquad/mesh/mesh.h"

namespace rq {

struct RicciFlowOptions {
  double tolerance = 1e-10;   // max |target − angle sum| at convergence
  int max_iterations = 200;
  ProgressSink progress;
};

/// A discrete conformal metric: per-vertex log scale u and the resulting edge lengths
/// l_ij = exp((u_i+u_j)/2)·l⁰_ij on the mesh's own triangulation.
struct ConeMetric {
  VertexData<double> u;
  EdgeData<double> lengths;
  int iterations = 0;
  int flips = 0;
  std::vector<double> residual_history;   // max |angle error| after each iteration, first = initial
  double max_angle_error = 0;
  double seconds = 0;
};

/// Newton's method on the convex discrete-conformal energy (Luo 2004; Springborn–Schröder–
/// Pinkall 2008; Gu–Luo–Sun–Wu 2018): Hessian = cotan Laplacian, CHOLMOD with re-used
/// symbolic factorization, backtracking line search, gauge fixed. Throws NumericalError when
/// it does not converge or the converged metric has degenerate triangles (naming where).
ConeMetric ricci_flow(const Mesh& mesh, const EdgeData<double>& initial_lengths,
                      const VertexData<double>& target_angles, const RicciFlowOptions& options = {});

}  // namespace rq
