// Ricci flow with intrinsic Delaunay flips or refinement where the input triangulation fails.
#include "ricciquad/conformal/adaptive_ricci_flow.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "ricciquad/conformal/cone_refinement.h"
#include "ricciquad/conformal/degenerate_triangles.h"
#include "ricciquad/core/error.h"
#include "ricciquad/mesh/intrinsic_geometry.h"
#include "ricciquad/mesh/topology.h"

namespace rq {

namespace {

VertexData<double> flow_targets(const Mesh& mesh, const std::vector<std::pair<int, double>>& cone_targets) {
  VertexData<double> targets(static_cast<std::size_t>(mesh.nVertices()));
  for (int v = 0; v < mesh.nVertices(); ++v) targets[v] = mesh.isBoundary(Vertex{v}) ? M_PI : 2 * M_PI;
  for (const auto& [v, angle] : cone_targets) targets[v] = angle;
  return targets;
}

/// The flow with Ptolemy flips on the input, when its triangulation is one the later stages
/// take: the faces and the metric renumbered for Mesh(#V, faces) (same faces and corners, so
/// interior halfedge h is edge edge(h) in both).
std::optional<AdaptiveConeMetric> delaunay_flow(const TriangleArrays& input, const Mesh& mesh,
                                                const VertexData<double>& targets, const RicciFlowOptions& options) {
  DelaunayConeMetric d;
  try {
    if (options.progress) options.progress("conformal: the triangulation cannot carry the metric; flowing with intrinsic Delaunay flips");
    d = delaunay_ricci_flow(mesh, edge_lengths(mesh, input.V), targets, options);
  } catch (const NumericalError&) {
    return std::nullopt;
  }
  if (!is_simplicial(d.mesh)) return std::nullopt;
  AdaptiveConeMetric out;
  out.mesh = TriangleArrays{input.V, d.mesh.faces()};
  const Mesh renumbered(static_cast<int>(input.V.rows()), out.mesh.F);
  const EdgeData<double> flipped_lengths = std::move(d.metric.lengths);
  out.metric = std::move(d.metric);
  out.metric.lengths = EdgeData<double>(static_cast<std::size_t>(renumbered.nEdges()));
  for (int h = 0; h < renumbered.nInteriorHalfedges(); ++h)
    out.metric.lengths[renumbered.edge(Halfedge{h})] = flipped_lengths[d.mesh.edge(Halfedge{h})];
  out.flips = std::move(d.history);
  return out;
}

}  // namespace

AdaptiveConeMetric adaptive_ricci_flow(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                       const std::vector<std::pair<int, double>>& cone_targets,
                                       const RicciFlowOptions& options, int max_rounds) {
  AdaptiveConeMetric out;
  // The input triangulation first: flips or refinement are only worth their changed triangles
  // when the flow on the input fails or degenerates.
  out.mesh = TriangleArrays{V, F};
  bool refined_around_cones = false;
  RicciFlowOptions unchecked = options;
  unchecked.check_degenerate = false;
  for (;; ++out.refinement_rounds) {
    if (out.refinement_rounds > 0) unchecked.initial_u = {};   // a start is for the input triangulation only
    const Mesh mesh(static_cast<int>(out.mesh.V.rows()), out.mesh.F);
    const VertexData<double> targets = flow_targets(mesh, cone_targets);
    std::vector<Corner> flattened;
    try {
      out.metric = ricci_flow(mesh, edge_lengths(mesh, out.mesh.V), targets, unchecked);
      flattened = flattened_corners(mesh, corner_angles(mesh, out.metric.lengths));
      if (flattened.empty()) return out;
    } catch (const NumericalError&) {
      if (out.refinement_rounds > 0) throw;
      if (std::optional<AdaptiveConeMetric> flipped = delaunay_flow(out.mesh, mesh, targets, options)) return *flipped;
      throw;
    }
    if (out.refinement_rounds == 0)
      if (std::optional<AdaptiveConeMetric> flipped = delaunay_flow(out.mesh, mesh, targets, options)) return *flipped;
    if (out.refinement_rounds == max_rounds)
      require_nondegenerate_triangles(mesh, corner_angles(mesh, out.metric.lengths), targets);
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
