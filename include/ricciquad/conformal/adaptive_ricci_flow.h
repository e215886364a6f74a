// Ricci flow on a triangulation refined until the flat metric has no degenerate triangle.
#pragma once
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "ricciquad/conformal/ricci_flow.h"
#include "ricciquad/mesh/generators.h"

namespace rq {

/// The refined mesh (input vertices first, in their order) and its flat cone metric.
struct AdaptiveConeMetric {
  TriangleArrays mesh;
  ConeMetric metric;
  int refinement_rounds = 0;   // flows re-run after splitting degenerate triangles
};

/// ricci_flow on the input triangulation; when the converged metric has degenerate triangles,
/// refine_around_cones and flow again; while it still has degenerate triangles, splits the edge opposite each flattened corner (flattened_corners) at its midpoint and
/// re-runs, at most max_rounds times (a fixed-triangulation stand-in for Ptolemy flips, which
/// a later issue adds). Targets: cone_targets (cones and boundary corners), 2π at the other
/// interior and π at the other boundary vertices. Throws what ricci_flow throws, and its
/// degenerate-triangle NumericalError when max_rounds do not suffice.
AdaptiveConeMetric adaptive_ricci_flow(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                       const std::vector<std::pair<int, double>>& cone_targets,
                                       const RicciFlowOptions& options = {}, int max_rounds = 10);

}  // namespace rq
