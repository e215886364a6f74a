// Skeleton of separatrices (docs/design.md §8): the motorcycle graph of the prongs of
// every cone and boundary corner in a seamless map, as a T-mesh of rectangular patches.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "ricciquad/core/diagnostics.h"
#include "ricciquad/cut/cut_graph.h"
#include "ricciquad/layout/layout.h"
#include "ricciquad/layout/seamless_map.h"
#include "ricciquad/mesh/mesh.h"
#include "ricciquad/trace/surface_point.h"

namespace rq {

/// Limits of the tracer.
struct TraceOptions {
  /// Cap on the face crossings of all prongs together; 0 picks 8·#F + 4096 per prong.
  long max_face_crossings = 0;
  /// Arcs shorter than this fraction of the median uv edge length are contracted and the
  /// separatrices they duplicate merged (merge_near_nodes): the map cannot place a node more
  /// precisely than its triangles. Kept only when the merged graph is all rectangles; otherwise
  /// smaller distances are tried (just above each shorter arc's length, largest first), then the exact graph if it is all rectangles (a
  /// merge can pinch a patch thinner than the distance). 0 keeps the exactly traced graph.
  double merge_fraction = 0.1;
  /// Boundary vertices that get a node (so a quad vertex) although they are not corners: where
  /// the input's boundary bends but the metric's is straight (boundary_features()).
  std::vector<int> boundary_features;
};

/// What a skeleton node is.
enum class NodeKind {
  Cone,          // interior vertex of valence ≠ 4
  Corner,        // boundary vertex of valence ≠ 2
  TJunction,     // a prong stopped on an earlier trail (3 arcs meet)
  Crossing,      // prongs stopped on a trail from both sides (4 arcs meet)
  BoundaryHit,   // a prong stopped at the boundary
  LoopPoint,     // a boundary loop without any other node gets one, so its arc has ends
  Feature,       // a straight boundary vertex kept as a node (TraceOptions::boundary_features)
  Seed,          // a regular vertex whose 4 (inside) or 1 (boundary) prongs cut a cylinder or torus open
  FeatureCorner,    // a regular vertex where a feature curve turns, ends, branches or meets the boundary
  FeatureHit,       // a prong stopped on a feature curve (on a feature edge, or at a vertex of one)
  FeatureLoopPoint, // a closed feature curve without any other node gets one, so its arc has ends
};

/// A node of the skeleton graph.
struct SkeletonNode {
  NodeKind kind = NodeKind::Cone;
  SurfacePoint point;
  int valence = 0;   // the prescribed valence for cones and corners
  int degree = 0;    // arc ends at this node
  double total_angle = 0;   // angle of the node's frame: uv cone angle, 2π, or π on a boundary edge
                            // (a frame of fan angles at a vertex, else chart angles of one face)
};

/// What a skeleton arc is.
enum class ArcKind {
  Separatrix,   // part of a prong's trail
  Critical,     // a whole cone-to-cone separatrix (the paper's critical trajectory)
  Boundary,     // a boundary run between two nodes
  Feature,      // a run of feature edges between two nodes, with a patch on either side
};

/// An arc of the skeleton graph between two nodes, as a polyline on the surface.
struct SkeletonArc {
  ArcKind kind = ArcKind::Separatrix;
  int from = -1, to = -1;                 // node indices
  std::vector<SurfacePoint> points;       // from the `from` node to the `to` node
  double uv_length = 0;                   // length in the seamless map
  double from_angle = 0, to_angle = 0;    // direction into the arc at each end, in the node's frame
};

/// A face of the skeleton graph: darts (arc index, forward?) around it, interior on the left.
struct SkeletonPatch {
  std::vector<int> arcs;
  std::vector<char> forward;
  std::vector<int> corner_quarters;   // interior angle at each dart's end node, in units of π/2
  int corners = 0;                    // nodes where the interior angle is π/2
  bool rectangle = false;             // every angle π/2 or π, and exactly 4 corners
  /// For a rectangle: its 4 sides in order, each the positions (into `arcs`) of its darts;
  /// sides 0/2 and 1/3 are opposite (the equations quantization must satisfy). Empty otherwise.
  std::vector<std::vector<int>> sides;
};

/// The traced skeleton (report key `skeleton{patches,arcs,t_junctions}`).
struct Skeleton {
  std::vector<SkeletonNode> nodes;
  std::vector<SkeletonArc> arcs;
  std::vector<SkeletonPatch> patches;
  int prongs = 0;
  int t_junctions = 0;
  int critical_arcs = 0;
  int merged_nodes = 0;      // nodes merged into a nearby node (TraceOptions::merge_fraction)
  int duplicate_arcs = 0;    // traced arcs dropped or shortened because they ran along another one
  int seeds = 0;             // regular vertices traced like cones to cut a cylinder or torus open
  bool all_rectangles = false;   // every patch a rectangle and nodes − arcs + patches == χ
  Warnings warnings;
};

/// Traces every separatrix of the seamless map (per-corner uv on the cut mesh, transitions
/// rotations by k·π/2 plus translations as the map states them, boundary axis-aligned): k prongs
/// from each interior vertex of valence k ≠ 4, k−1 from each boundary vertex of valence k ≠ 2,
/// each a straight line in uv stopped at the boundary, at a cone, or on the first trail laid
/// before it (motorcycle graph, Eppstein–Goodrich–Kim–Tamstorf 2008), with exact predicates.
/// When those separatrices leave a patch that is not a disk (a boundary loop none of them
/// reaches, as in an annulus without cones, or a torus without cones), it traces again with a
/// seed: a regular vertex on each such loop (one prong) or vertex 0 (four prongs).
/// Feature curves (SeamlessMap::feature) are laid before time 0: every prong stops on reaching
/// one, every feature node (feature_fan.h) sends a prong in each quarter-turn direction of its
/// fan that is not along a feature or boundary edge, and each curve becomes a chain of Feature
/// arcs split at the nodes on it. Throws std::logic_error when the features break the upstream
/// contract (not interior, not iso-lines, a sector angle that is not a multiple of π/2).
/// Throws InputError when `valence` or the layout do not fit the mesh, NumericalError when
/// the map is not seamless at a vertex or a prong does not stop within the face-crossing cap.
Skeleton trace_skeleton(const SeamlessMap& map, const VertexData<int>& valence, const TraceOptions& options = {});

/// Median uv length of the mesh's halfedges in the per-corner map `uv`: the resolution of the
/// map, which scales TraceOptions::merge_fraction.
double median_uv_edge_length(const Mesh& mesh, const CornerData<Eigen::Vector2d>& uv);

/// One #points×3 polyline per skeleton arc on the surface with #V×3 positions V (`--skeleton`).
std::vector<Eigen::MatrixXd> skeleton_polylines(const Skeleton& skeleton, const Eigen::MatrixXd& V);

/// Human-readable name of a node kind ("cone", "corner", "t_junction", ...).
std::string node_kind_name(NodeKind kind);

}  // namespace rq
