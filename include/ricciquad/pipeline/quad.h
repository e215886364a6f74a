// The quad pipeline (docs/design.md §1; the paper's steps 2–6): flatten → skeleton → quantization →
// extraction → metrics, refusing a quad mesh that is not conforming or has inverted quads.
#pragma once
#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ricciquad/extract/extract_quads.h"
#include "ricciquad/extract/grid_transitions.h"
#include "ricciquad/extract/untangle.h"
#include "ricciquad/io/boundary_groups.h"
#include "ricciquad/metrics/hausdorff.h"
#include "ricciquad/metrics/quad_quality.h"
#include "ricciquad/metrics/quad_topology.h"
#include "ricciquad/pipeline/flatten.h"
#include "ricciquad/quantize/quantize.h"
#include "ricciquad/trace/skeleton.h"

namespace rq {

/// Largest quad count the pipeline makes (a --size that would give more is refused up front).
constexpr double kMaxQuads = 20e6;

/// The factors the quad edge is divided by, in turn, while quads fold in 3D (docs/design.md §10):
/// a quad larger than the surface's curvature where the metric shrinks it folds, and a finer grid
/// of the same skeleton unfolds it. At most 2× in length (4× the quads), within kMaxQuads.
constexpr double kDensityRaises[] = {1.0, 1.4142135623730951, 2.0};

/// Choices of the quad pipeline; at most one of `size` and `faces` is set (> 0).
struct QuadOptions {
  double size = 0;   // --size: quad edge length in input units (0 = not given)
  int faces = 0;     // --faces: approximate quad count (0 = not given)
  FlattenOptions flatten;   // layout must be "seamless"; its progress sink reports every stage
  /// Measure the Hausdorff distance to the input (hausdorff_distance, part of the metrics
  /// stage). It is a figure of the report, not of the mesh: the editor skips it per edit and
  /// measures it (measure_hausdorff) when a report is exported.
  bool hausdorff = true;
};

/// Everything the quad pipeline computed.
struct QuadResult {
  FlattenResult flat;
  Skeleton skeleton;
  Quantization quantization;
  double uv_per_input_unit = 1;   // sqrt(uv area / surface area): converts --size into uv units
  QuadMesh quads;
  /// The chart changes of the quads' integer-grid map (grid_transitions): every one a quarter
  /// turn plus an integer translation, checked when the grid is extracted.
  std::vector<GridTransition> transitions;
  QuadQuality quality;            // signed against the input surface normal at each quad
  QuadTopology topology;
  std::optional<Hausdorff> hausdorff;   // A = quad mesh, B = input surface; empty: not measured
  /// The quad edge was divided by this to unfold the quads (1, √2 or 2: kDensityRaises).
  double density_raise = 1;
  int inverted_at_requested_size = 0;   // folded quads as extracted at the requested size
  Untangling untangling;                // of the final grid's folded quads (untangle_quads)
  Warnings warnings;                    // of the quad stages (a density raise)
  /// For a CAD input, the CAD surface tag of each quad (quad_cad_surfaces); empty otherwise.
  std::vector<int> quad_cad_surface;
  /// For a CAD input, the quad edges on each CAD curve between two CAD surfaces (quad_cad_curves).
  std::vector<CadCurveEdges> quad_cad_curves;
  std::vector<std::pair<std::string, double>> seconds;   // flatten's stages, then the quad stages
  double total_seconds = 0;
};

/// sqrt(uv area / surface area) of the per-corner uv (#F·3×2, row 3f+j for corner j of face f)
/// of a surface of area `surface`: the scale of the flat metric, so a length h on the surface
/// is about h·scale in uv.
double uv_scale(const Eigen::MatrixXd& uv, double surface);

/// Runs flatten (seamless), trace_skeleton, quantize_skeleton with the target size from
/// `options` (size·uv_scale, target_size_for_faces, or default_target_size), extract_quads,
/// quad_topology, quad_quality and (unless options.hausdorff is false) measure_hausdorff, then
/// require_valid_quad_mesh. Folded quads are first unfolded by untangle_quads; while some stay
/// inverted it quantizes, extracts and untangles again with the
/// quad edge divided by the next of kDensityRaises (a warning gives the new count); when the
/// last still folds, the error names the inverted quad the metric stretches most and the cone
/// nearest to it. Throws InputError for bad options (both or a non-positive size or
/// face count, or a size giving more than kMaxQuads quads), NumericalError when the skeleton
/// is not all rectangles or a stage fails.
QuadResult quad_pipeline(const LoadedInput& input, const ConeSpec& cones, const QuadOptions& options = {});

/// Measures result.hausdorff (hausdorff_distance from the quad mesh to the input surface) unless
/// it is already measured, adding its time to the "metrics" seconds and the total.
void measure_hausdorff(QuadResult& result, const LoadedInput& input);

/// The CAD surface tag of each quad of a CAD input (empty when `input` is not CAD): that of the
/// input triangle nearest to the quad's centre (the mean of its four vertices); the CAD curves are
/// feature curves, so no quad lies across one.
std::vector<int> quad_cad_surfaces(const QuadMesh& quads, const LoadedInput& input);

/// The quad edges on each CAD curve between two CAD surfaces of a CAD input (empty otherwise):
/// both ends on the curve's polyline (within 1e-9 of the bounding-box diagonal) and the edge's
/// midpoint within half its length of it — a chord of the curve, as the feature arcs make them.
/// Curves without such an edge are left out.
std::vector<CadCurveEdges> quad_cad_curves(const QuadMesh& quads, const LoadedInput& input);

/// Throws NumericalError saying what is wrong unless the quad mesh is conforming and manifold,
/// has the input's Euler characteristic and boundary-loop count and no inverted quad (naming
/// where they fold and what to change); std::logic_error (a bug) when its singular vertices
/// are not exactly the cones and corners.
void require_valid_quad_mesh(const QuadResult& result);

/// Writes the quad mesh (by extension, write_mesh: .obj .off .ply .msh .vtk .vtu .inp; a .msh of a
/// CAD input with a physical surface per CAD surface, quad_cad_surface, and a physical curve per CAD
/// curve, quad_cad_curves) and, when
/// the paths are not empty, the skeleton polylines (OBJ) and the JSON report; the report is
/// checked for non-finite values first, every file is written atomically and a failure removes
/// the files already written.
void write_quad_outputs(const QuadResult& result, const std::string& quad_path, const std::string& report_path,
                        const std::string& skeleton_path);

}  // namespace rq
