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

/// Vertices whose angle sum under `lengths` rounds to a multiple k·π/2 other than the regular
/// one (k = 4 inside, 2 on the boundary): the cones and corners of a flat cone metric.
VertexData<char> singular_vertices(const Mesh& mesh, const EdgeData<double>& lengths);

/// Throws InputError unless `singular` has one flag per vertex of `mesh`.
void require_vertex_flags(const Mesh& mesh, const VertexData<char>& singular);

/// Lays out the cut mesh face by face (breadth-first across non-cut edges from a central face,
/// halfedge directions carried through the face tree by the triangles' angles) so every
/// triangle is isometric to its edge lengths; a metric that is flat only up to a residual is
/// then balanced by least squares (closure_least_squares.h), spreading the misclosure instead
/// of leaving it on one seam. Every cut-surface vertex gets one uv, shared by its corners. The
/// layout is rotated so the first boundary chain (or, when there is no boundary, the halfedge
/// `along` when given — a feature edge, so the feature curves are iso-lines — else the first cut
/// segment) points along +u from the origin. `singular` marks cones and corners (valence ≠ 4
/// inside, ≠ 2 on the boundary), where chains and segments split. Throws InputError when the
/// cut surface is not a connected disk.
Layout layout(const Mesh& mesh, const EdgeData<double>& lengths, const CutGraph& cut,
              const VertexData<char>& singular, Halfedge along = Halfedge{});

/// layout() with the singular vertices taken from the metric (singular_vertices()).
Layout layout(const Mesh& mesh, const EdgeData<double>& lengths, const CutGraph& cut);

/// A rotation by `rotation` radians about the origin followed by a translation: p ↦ R·p + t.
struct RigidMotion {
  double rotation = 0;
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();
  Eigen::Vector2d apply(const Eigen::Vector2d& p) const;
};

/// Least-squares rigid motion (2D Procrustes without reflection or scale) taking each point of
/// `from` to the matching point of `to`; both lists have the same size ≥ 2.
RigidMotion fit_rigid_motion(const std::vector<Eigen::Vector2d>& from, const std::vector<Eigen::Vector2d>& to);

/// The transition across the edge of interior halfedge h: the rigid motion taking the uv of its
/// endpoints in face(h) to their uv in face(twin(h)); the identity for a non-cut edge.
RigidMotion edge_transition(const Mesh& mesh, const Layout& layout, Halfedge h);

/// Distance of an angle to the nearest multiple of π/2.
double quarter_turn_distance(double angle);

/// Nearest multiple k·π/2 of an angle, as k in {0, 1, 2, 3}.
int nearest_quarter_turns(double angle);

/// A maximal run of cut edges between cut-graph nodes (cones, branch points, boundary points).
struct CutSegment {
  std::vector<Halfedge> halfedges;   // along one side, in order
  double rotation = 0;               // angle of the rigid motion from this side to the other
  double rotation_error = 0;         // distance of `rotation` to the nearest k·π/2
  int quarter_turns = 0;             // that nearest k, in {0, 1, 2, 3}
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();
  bool closed = false;               // a cycle of cut edges without any node
};

/// A boundary run between corners (a whole loop when it has none), split where the cut meets it.
struct BoundaryChain {
  std::vector<Halfedge> halfedges;   // boundary halfedges, in walking order
  double direction = 0;              // mean direction angle in the layout
  double alignment_error = 0;        // distance of the direction to the nearest axis (k·π/2)
  bool closed = false;               // a whole boundary loop without corner or cut point
};

/// The maximal runs of cut edges between nodes — vertices of cut degree ≠ 2, singular vertices
/// and boundary vertices — with `halfedges` in walking order along the side whose faces lie to
/// the left (a closed run without nodes starts anywhere); the motion fields are left at zero.
std::vector<CutSegment> cut_segments(const Mesh& mesh, const CutGraph& cut, const VertexData<char>& singular);

/// The runs of boundary halfedges in walking order between boundary vertices that are singular
/// or meet the cut (a loop without such a vertex is one closed run from its first halfedge);
/// direction and error are left at zero.
std::vector<BoundaryChain> boundary_chains(const Mesh& mesh, const CutGraph& cut, const VertexData<char>& singular);

/// The uv of the vertices along a path of halfedges (tail of the first, then every head), read
/// in the face of each halfedge — in its twin's face when it is a boundary halfedge or `across`.
std::vector<Eigen::Vector2d> path_uv(const Mesh& mesh, const Layout& layout, const std::vector<Halfedge>& path,
                                     bool across = false);

/// Direction angle of a polyline: its chord (last minus first point), or its first edge when
/// the polyline closes up.
double chord_direction(const std::vector<Eigen::Vector2d>& points);

/// The holonomy report (docs/design.md §6): every cut segment's rigid motion and every boundary
/// chain's axis alignment, measured on a layout.
struct Holonomy {
  std::vector<CutSegment> segments;
  std::vector<BoundaryChain> chains;
  double max_rotation_error = 0;
  double max_alignment_error = 0;
};

/// Measures the holonomy of `layout`: per cut segment the least-squares rigid motion from its
/// side to the other; per boundary chain the direction of its chord (end minus start; for a
/// closed loop the worst edge direction). `corner` marks the singular vertices — cones and
/// boundary corners — where segments and chains split (see layout()).
Holonomy holonomy(const Mesh& mesh, const CutGraph& cut, const Layout& layout, const VertexData<char>& corner);

}  // namespace rq
