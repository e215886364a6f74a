// Holonomy report (docs/design.md §6): rigid motion of every cut segment, alignment of every boundary chain.
#include <algorithm>
#include <cmath>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/layout/layout.h"

namespace rq {

std::vector<Eigen::Vector2d> path_uv(const Mesh& mesh, const Layout& layout, const std::vector<Halfedge>& path,
                                     bool across) {
  std::vector<Eigen::Vector2d> points;
  for (Halfedge h : path) {
    // g is the interior halfedge whose face we read; its corners sit at tail(g) and head(g).
    const bool twin_side = across || mesh.isBoundary(h);
    const Halfedge g = twin_side ? mesh.twin(h) : h;
    const Eigen::Vector2d& at_tail_g = layout.uv[mesh.corner(g)];
    const Eigen::Vector2d& at_head_g = layout.uv[mesh.corner(mesh.next(g))];
    if (points.empty()) points.push_back(twin_side ? at_head_g : at_tail_g);
    points.push_back(twin_side ? at_tail_g : at_head_g);
  }
  return points;
}

double chord_direction(const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 2) throw InputError("layout: a direction needs a polyline of at least 2 points");
  Eigen::Vector2d chord = points.back() - points.front();
  if (chord == Eigen::Vector2d::Zero()) chord = points[1] - points[0];
  return std::atan2(chord.y(), chord.x());
}

RigidMotion edge_transition(const Mesh& mesh, const Layout& layout, Halfedge h) {
  if (mesh.isBoundary(h) || mesh.isBoundary(mesh.twin(h)))
    throw InputError("layout: edge " + std::to_string(mesh.edge(h).idx) +
                     " is a boundary edge; transitions exist only across interior edges");
  return fit_rigid_motion(path_uv(mesh, layout, {h}), path_uv(mesh, layout, {h}, true));
}

namespace {

void measure_segment(const Mesh& mesh, const Layout& layout, CutSegment& segment) {
  const RigidMotion motion =
      fit_rigid_motion(path_uv(mesh, layout, segment.halfedges), path_uv(mesh, layout, segment.halfedges, true));
  segment.rotation = motion.rotation;
  segment.translation = motion.translation;
  segment.rotation_error = quarter_turn_distance(motion.rotation);
  segment.quarter_turns = nearest_quarter_turns(motion.rotation);
}

void measure_chain(const Mesh& mesh, const Layout& layout, BoundaryChain& chain) {
  const std::vector<Eigen::Vector2d> points = path_uv(mesh, layout, chain.halfedges);
  chain.direction = chord_direction(points);
  chain.alignment_error = quarter_turn_distance(chain.direction);
  if (!chain.closed) return;
  // A closed loop has no chord: report its worst edge.
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Eigen::Vector2d d = points[i] - points[i - 1];
    chain.alignment_error = std::max(chain.alignment_error, quarter_turn_distance(std::atan2(d.y(), d.x())));
  }
}

}  // namespace

Holonomy holonomy(const Mesh& mesh, const CutGraph& cut, const Layout& layout, const VertexData<char>& corner) {
  if (static_cast<int>(layout.uv.size()) != mesh.nCorners())
    throw InputError("layout: the layout has " + std::to_string(layout.uv.size()) + " corners but the mesh has " +
                     std::to_string(mesh.nCorners()) + "; lay out this mesh");
  Holonomy report;
  report.segments = cut_segments(mesh, cut, corner);
  report.chains = boundary_chains(mesh, cut, corner);
  for (CutSegment& segment : report.segments) {
    measure_segment(mesh, layout, segment);
    report.max_rotation_error = std::max(report.max_rotation_error, segment.rotation_error);
  }
  for (BoundaryChain& chain : report.chains) {
    measure_chain(mesh, layout, chain);
    report.max_alignment_error = std::max(report.max_alignment_error, chain.alignment_error);
  }
  return report;
}

}  // namespace rq
