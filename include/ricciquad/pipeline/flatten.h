// The flatten pipeline (docs/design.md §1; the paper's steps 2–4): cones → Ricci flow → cut → layout → holonomy.
#pragma once
#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ricciquad/cones/auto_cones.h"
#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/conformal/ricci_flow.h"
#include "ricciquad/core/diagnostics.h"
#include "ricciquad/cut/cut_graph.h"
#include "ricciquad/layout/layout.h"
#include "ricciquad/layout/seamless_map.h"
#include "ricciquad/mesh/topology.h"
#include "ricciquad/pipeline/input_features.h"
#include "ricciquad/pipeline/load_input.h"
#include "ricciquad/pipeline/remesh_input.h"
#include "ricciquad/seamless/distortion.h"
#include "ricciquad/seamless/seamless.h"
#include "ricciquad/trace/surface_point.h"

namespace rq {

/// Choices of the flatten pipeline.
struct FlattenOptions {
  std::string layout = "seamless";   // "seamless" (conformal structure deformation) or "ricci"
  double flow_tolerance = RicciFlowOptions().tolerance;   // Ricci flow stop: max |target − angle sum|
  ProgressSink progress;
  /// For automatic cones (ConeSpec::automatic); a target_edge ≤ 0 means default_quad_edge for
  /// about half as many quads as the input has triangles.
  AutoConeOptions auto_cones;
  /// --remesh: flatten remeshes the input first (remesh_input) to `remesh.length`, by default
  /// the input's mean edge length (the quad pipeline sets half its quad edge).
  RemeshRequest remesh;
  /// Log scales per input vertex to start the Ricci flow on the input triangulation from
  /// (RicciFlowOptions::initial_u; the editor passes its previous edit's metric.u when that one
  /// needed no refinement or flips). The metric is the same up to flow_tolerance. Not used with
  /// remesh, refinement or flips. Empty: from u = 0.
  VertexData<double> initial_u;
  /// Which sharp edges become feature curves (input_features); the spec's and CAD curves always do.
  FeatureRequest features;
};

/// Quad edge length in input units for about `quads` quads on the triangles V, F:
/// sqrt(surface area / quads). Throws InputError when quads < 1.
double default_quad_edge(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, double quads);

/// The target quad edge (input units) automatic cones are spaced by: `size` when > 0, else the
/// edge of `faces` quads when > 0, else of half as many quads as there are triangles (the quad
/// pipeline's default count). Throws InputError when both are given or one is negative.
double target_quad_edge(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, double size, int faces);

/// The flips between the input's triangulation and the one flatten's uv is on (design §5, §7).
struct Retriangulation {
  Eigen::MatrixXi input_F;   // the surface's faces when there were flips: the input's (or its refinement's)
  FlipHistory ricci;         // Ptolemy flips of the Ricci flow, from input_F to ricci_F
  Eigen::MatrixXi ricci_F;   // the Ricci flow's triangulation
  FlipHistory seamless;      // metric-preserving flips of the seamless stage, from ricci_F to F
  bool flipped() const { return !ricci.flips.empty() || !seamless.flips.empty(); }
};

/// Everything flatten computed: the (possibly refined) mesh with per-corner uv and the facts
/// the report states.
struct FlattenResult {
  Eigen::MatrixXd V;              // #V×3: the input's vertices first, refinement vertices after
  Eigen::MatrixXi F;              // #F×3; after flips, the intrinsic triangulation (see `flips`)
  Eigen::MatrixXd uv;             // #F·3 × 2, row 3f+j for corner j of face f
  std::string layout;             // the layout that made uv (FlattenOptions::layout)
  Topology input;                 // of the input mesh, before refinement
  int refinement_vertices = 0;    // vertices added around cones and where the metric degenerated
  int refinement_rounds = 0;      // flows re-run after splitting degenerate triangles
  /// When the Ricci flow or the seamless stage flipped edges: F is then an intrinsic
  /// triangulation over the input's vertices (its straight chords only approximate the
  /// surface), whose points lie on the input's own faces through input_surface_points.
  Retriangulation retriangulation;
  ConeSet cones;                  // on the final mesh
  FeatureCurves features;         // feature curves on the final mesh (vertex pairs), empty without
  std::string cones_source;       // ConeSpec::source: "auto", "none", "domain" or the cone file
  std::optional<AutoCones> auto_cones;   // how automatic cones were chosen
  std::string holonomy_source;    // "field": the cones' cross field set the loop targets; "rounded"
  GaussBonnet gauss_bonnet;
  ConeMetric metric;              // the Ricci flow's, on retriangulation.ricci_F after flips (else on F)
  double flow_tolerance = 0;      // the stop criterion the metric was computed with
  Holonomy holonomy;               // of the Ricci-flow layout ("before")
  bool seamless = false;           // uv is the seamless layout (then the four fields below are set)
  SeamlessMetric seamless_metric;
  /// What the quad stages take: the triangulation of F, its cut, the seamless layout uv was made
  /// from and its chart transitions (fixed once, from holonomy_after).
  std::optional<SeamlessMap> map;
  Holonomy holonomy_after;         // of the seamless layout
  Distortion distortion;           // of the written uv against the input geometry
  std::vector<std::pair<std::string, double>> seconds;   // per stage, in pipeline order
  double total_seconds = 0;
  Warnings warnings;
  /// When the input was remeshed first (FlattenOptions::remesh): V and F are the remeshed surface.
  std::optional<RemeshSummary> remesh;
};

/// Runs the pipeline on a loaded input: auto_cones when the spec asks for them, resolve_cones, require_gauss_bonnet,
/// adaptive_ricci_flow (refine_around_cones, ricci_flow, splits where the metric degenerates),
/// cut_graph, layout, holonomy, and for the seamless layout seamless_metric, layout, holonomy
/// again and conformal_distortion; with automatic cones the seamless loop targets are the
/// holonomy of the smoothest cross field with exactly those cones (cross_field_with_valences),
/// which always admits a seamless map, instead of the rounded holonomy. Throws InputError for a bad
/// cone spec or layout name, NumericalError when a stage fails or a result is not finite.
FlattenResult flatten(const LoadedInput& input, const ConeSpec& cones, const FlattenOptions& options = {});

/// Points of the flattened triangulation (result.F) as points of the input surface: the same
/// points without flips, else face points mapped back through the seamless stage's flips
/// (map_through_metric_flips) and the Ricci flow's (map_through_flips, with its scale factors)
/// onto faces of the input. Vertex points are kept.
std::vector<SurfacePoint> input_surface_points(const FlattenResult& result, const std::vector<SurfacePoint>& points);

/// The faces of the input surface that input_surface_points' face points name: result.F
/// without flips, the input's with them.
const Eigen::MatrixXi& input_surface_faces(const FlattenResult& result);

/// Writes the uv mesh (OBJ, full precision) and, when `report_path` is not empty, the JSON
/// report; both are checked for non-finite values first and written atomically.
void write_flatten_outputs(const FlattenResult& result, const std::string& obj_path,
                           const std::string& report_path);

}  // namespace rq
