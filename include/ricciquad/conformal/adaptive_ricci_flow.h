// Ricci flow on the input triangulation, else with intrinsic Delaunay flips, else refined.
#pragma once
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "ricciquad/conformal/ricci_flow.h"
#include "ricciquad/mesh/generators.h"

namespace rq {

/// The triangulation the metric lives on and its flat cone metric. Its vertices are the input's
/// (in their order) and, after refinement, new ones on the input surface; after flips `mesh.F`
/// is the intrinsic Delaunay triangulation of the metric over the input's vertices (its
/// triangles are not the input's, so their points map back through `flips`).
struct AdaptiveConeMetric {
  TriangleArrays mesh;
  ConeMetric metric;              // on Mesh(#V, mesh.F)
  FlipHistory flips;              // empty unless the flow flipped edges
  int refinement_rounds = 0;      // flows re-run after splitting degenerate triangles
};

/// ricci_flow on the input triangulation. When it fails or its metric has degenerate
/// triangles, delaunay_ricci_flow (Ptolemy flips; design §5); its triangulation is kept when
/// it is simplicial (no two edges join the same two vertices), as every later stage needs.
/// Otherwise, as before flips: refine_around_cones and flow again; while the metric still has
/// degenerate triangles, split the edge opposite each flattened corner (flattened_corners) at
/// its midpoint and re-run, at most max_rounds times. Targets: cone_targets (cones and
/// boundary corners), 2π at the other interior and π at the other boundary vertices. Throws
/// what ricci_flow throws, and its degenerate-triangle NumericalError when max_rounds do not
/// suffice.
AdaptiveConeMetric adaptive_ricci_flow(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                       const std::vector<std::pair<int, double>>& cone_targets,
                                       const RicciFlowOptions& options = {}, int max_rounds = 10);

}  // namespace rq
