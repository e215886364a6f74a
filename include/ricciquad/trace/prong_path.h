// One separatrix prong traced as a straight axis-parallel line through the uv charts of a
// seamless map, up to a length horizon (docs/design.md §8); collisions are handled elsewhere.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "ricciquad/cut/cut_graph.h"
#include "ricciquad/mesh/mesh.h"
#include "ricciquad/trace/surface_point.h"

namespace rq {

/// The part of a prong inside one face: the chord of an axis-parallel line in the face's chart.
struct PathPiece {
  int face = -1;
  int axis = 0;               // direction in the face's chart (see axis_vector)
  double level = 0;           // fixed coordinate of the line (exact chart value)
  double along0 = 0, along1 = 0;   // coordinate along the axis at entry and exit
  double origin = 0;          // along-coordinate of the prong's origin continued straight into
                              // this chart: the uv length travelled at `along` is along − origin,
                              // one subtraction, so every chart without a cut in between gives
                              // bit-identical times at the same point (exact ties stay ties)
  Halfedge edge;              // the halfedge it runs along, or idx −1 when it crosses the face
  SurfacePoint exit;          // where it leaves the face
  int exit_vertex = -1;       // the vertex it leaves through, if any
  double exit_back = 0, exit_forward = 0;   // fan angles backwards/forwards at exit_vertex
  double time0() const { return along0 - origin; }
  double time1() const { return along1 - origin; }
};

/// Where and why a traced path ends.
struct PathEnd {
  enum class Kind { Boundary, Node, Feature, Horizon } kind = Kind::Horizon;
  double time = 0;
  SurfacePoint point;
  int vertex = -1;            // the vertex it ends at (node or boundary vertex), if any
  Halfedge edge;              // halfedge of the boundary or feature edge it ends on (in the face
                              // it arrives from), if not a vertex
  double edge_t = 0;          // position along `edge` from its tail
  double angle = 0;           // backwards direction at the end: fan angle at a vertex, else angle
                              // from the boundary edge's direction, or on a feature edge the chart
                              // angle in the chart of face(edge)
};

/// A prong's start: a singular vertex and the corner and axis it leaves through.
struct ProngStart {
  int vertex = -1;
  double angle = 0;           // fan angle of the direction
  Halfedge corner;
  int axis = 0;
};

/// The untruncated path of one prong up to its natural end or the horizon.
struct ProngPath {
  ProngStart start;
  std::vector<PathPiece> pieces;
  PathEnd end;
};

/// Where a vertex lies relative to the feature curves (feature_fan.h).
enum class FeatureVertex : char {
  None,      // no feature edge meets it
  OnCurve,   // a straight, regular vertex of a feature curve
  Node,      // a skeleton node on a feature: singular, an end, a branch, a turn, or on the boundary
};

/// The seamless map the tracer runs on.
struct TraceInput {
  const Mesh& mesh;
  const CornerData<Eigen::Vector2d>& uv;
  const CutGraph& cut;
  const HalfedgeData<int>& quarter_turns;   // SeamlessMap::quarter_turns
  const VertexData<int>& valence;
  /// Regular vertices that send out prongs like singular ones (seeds of the skeleton where no
  /// separatrix would cut the surface into disks); empty or one flag per vertex.
  std::vector<char> seed = {};
  /// Per edge, 1 on a feature curve (SeamlessMap::feature); empty when there is none.
  EdgeData<char> feature = {};
  /// Per vertex, where it lies on the feature curves (set_features); empty when there is none.
  std::vector<FeatureVertex> feature_vertex = {};
  /// Singular vertices (valence ≠ 4 inside, ≠ 2 on the boundary) and seeds stop every prong.
  bool singular(int v) const;
  /// Whether a feature edge meets vertex v.
  bool on_feature(int v) const;
  /// Whether v is a skeleton node on a feature (FeatureVertex::Node).
  bool feature_node(int v) const;
  /// Whether the edge of h is on a feature curve.
  bool feature_edge(Halfedge h) const;
  /// Whether a prong stops on reaching v: singular, on the boundary, or on a feature.
  bool stops_at(int v) const;
};

/// Traces the prong `start` as a straight line in uv (exact sign tests against the fixed
/// level of the line decide every exit edge and every passage through a vertex; cut edges
/// re-express it in the next chart by the transition rotation) until it reaches the boundary,
/// a singular vertex, a feature curve (crossing a feature edge or at a vertex on one), or the
/// uv length `horizon`. Each face crossing consumes one unit of
/// `budget`; throws NumericalError naming the prong's vertex when the budget runs out.
ProngPath trace_prong(const TraceInput& input, const ProngStart& start, double horizon, long& budget);

}  // namespace rq
