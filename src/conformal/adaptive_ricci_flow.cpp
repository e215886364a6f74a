// Ricci flow with refinement of the triangles its metric degenerates.
#include "ricciquad/conformal/adaptive_ricci_flow.h"

#include <cmath>

#include "ricciquad/conformal/cone_refinement.h"
#include "ricciquad/conformal/degenerate_triangles.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {

AdaptiveConeMetric adaptive_ricci_flow(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                       const std::vector<std::pair<int, double>>& cone_targets,
                                       const RicciFlowOptions& options, int max_rounds) {
  AdaptiveConeMetric out;
  // The input triangulation first: refinement is only worth its distorted triangles (which
  // slow or block the seamless deformation) when the flow on the input degenerates.
  out.mesh = TriangleArrays{V, F};
  bool refined_around_cones = false;
  RicciFlowOptions unchecked = options;
  unchecked.check_degenerate = false;
  for (;; ++out.refinement_rounds) {
    const Mesh mesh(static_cast<int>(out.mesh.V.rows()), out.mesh.F);
    VertexData<double> targets(static_cast<std::size_t>(mesh.nVertices()));
    for (int v = 0; v < mesh.nVertices(); ++v) targets[v] = mesh.isBoundary(Vertex{v}) ? M_PI : 2 * M_PI;
    for (const auto& [v, angle] : cone_targets) targets[v] = angle;
    out.metric = ricci_flow(mesh, edge_lengths(mesh, out.mesh.V), targets, unchecked);
    const CornerData<double> angles = corner_angles(mesh, out.metric.lengths);
    const std::vector<Corner> flattened = flattened_corners(mesh, angles);
    if (flattened.empty()) return out;
    if (out.refinement_rounds == max_rounds) require_nondegenerate_triangles(mesh, angles, targets);
    if (!refined_around_cones) {
      refined_around_cones = true;
      const TriangleArrays refined = refine_around_cones(out.mesh.V, out.mesh.F, cone_targets);
      if (refined.F.rows() != out.mesh.F.rows()) {
        out.mesh = refined;
        continue;
      }
    }
    std::vector<std::pair<int, int>> splits;
    for (Corner c : flattened) splits.push_back({mesh.face(c).idx, mesh.vertex(c).idx});
    out.mesh = split_opposite_edges(out.mesh.V, out.mesh.F, splits);
  }
}

}  // namespace rq
