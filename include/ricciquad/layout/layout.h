// Isometric immersion of the cut surface and its holonomy (the paper's steps 3–4).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "ricciquad/cut/cut_graph.h"
#include "ricciquad/mesh/mesh.h"

namespace rq {

/// Per-corner plane coordinates of the cut surface.
struct Layout {
  CornerData<Eigen::Vector2d> uv;
};

/// Lays out the cut mesh face by face (breadth-first across non-cut edges) so every triangle is
/// isometric to its edge lengths; the layout is rotated so the first boundary chain (or the
/// first cut segment when there is no boundary) points along +u.
Layout layout(const Mesh& mesh, const EdgeData<double>& lengths, const CutGraph& cut);

/// A maximal run of cut edges between cut-graph nodes (cones, branch points, boundary points).
struct CutSegment {
  std::vector<Halfedge> halfedges;   // along one side, in order
  double rotation = 0;               // angle of the rigid motion from this side to the other
  double rotation_error = 0;         // distance of `rotation` to the nearest k·π/2
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();
};

/// A boundary run between corners (a whole loop when it has none), split where the cut meets it.
struct BoundaryChain {
  std::vector<Halfedge> halfedges;   // boundary halfedges, in walking order
  double direction = 0;              // mean direction angle in the layout
  double alignment_error = 0;        // distance of the direction to the nearest axis (k·π/2)
};

/// The holonomy report (issue 3 §3): every cut segment's rigid motion and every boundary
/// chain's axis alignment, measured on a layout.
struct Holonomy {
  std::vector<CutSegment> segments;
  std::vector<BoundaryChain> chains;
  double max_rotation_error = 0;
  double max_alignment_error = 0;
};

/// Measures the holonomy of `layout`; `corner` marks boundary corners (valence ≠ 2).
Holonomy holonomy(const Mesh& mesh, const CutGraph& cut, const Layout& layout, const VertexData<char>& corner);

}  // namespace rq
