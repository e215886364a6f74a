// Automatic cone placement (docs/design.md §4a): a cone set read off the smoothest cross field,
// cleaned up at the scale of the target quad size and refined where the flat metric is stretched.
#pragma once
#include <Eigen/Core>
#include <cmath>

#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/core/diagnostics.h"
#include "ricciquad/mesh/feature_edges.h"
#include "ricciquad/mesh/mesh.h"

namespace rq {

struct AutoConeOptions {
  double target_edge = 0;          // target quad edge length in input units (> 0)
  bool align_curvature = false;    // align the field to principal curvature directions too
  double max_log_scale_spread = std::log(4.0);   // refine while max u − min u exceeds this
  int max_refinement_rounds = 4;   // cone pairs added at most
  FeatureCurves features;          // edges (vertex pairs of the mesh passed in) the quads must follow
  ProgressSink progress;
};

/// The chosen cones as a spec a user can edit, and how they were found.
struct AutoCones {
  ConeSpec spec;                   // vertex indices; every boundary corner and feature corner listed ("corners" list)
  int field_singularities = 0;     // vertices where the raw field's valence is not regular
  int cancelled_pairs = 0;         // (+,−) pairs closer than two target edges removed
  int moved = 0;                   // cones moved away from the boundary, a feature or another cone
  double field_log_scale_spread = 0;   // the spread with the field's cones, after clean-up
  int removed_pairs = 0;           // (+,−) pairs removed because the spread stayed within budget
  int added_pairs = 0;             // (valence 3, valence 5) pairs added for distortion
  double log_scale_spread = 0;     // max u − min u of the final cone set's linearized conformal factor, away from the cones
  bool spread_bound_met = true;    // log_scale_spread ≤ max_log_scale_spread
  double seconds = 0;
};

/// Cones for `mesh` (#V×3 positions V) without any user input:
///  1. the smoothest cross field aligned with the boundary and the feature curves
///     (smoothest_cross_field, Knöppel et al. 2013);
///  2. its valence at every vertex (field_valences; field_sector_valences on a feature); on the
///     boundary the valence is the turning θ_v rounded to k·π/2 (k ≥ 1), on a feature each sector's
///     angle rounded so (rounded_sector_valences), and what the field disagrees by becomes interior
///     charge near v in the region between feature curves it belongs to, so Gauss–Bonnet holds
///     exactly, on the surface and on every such region, by construction (checked; a failure is a
///     bug);
///  3. interior charges as unit cones (valence 3 or 5): (+,−) pairs of one region closer than
///     2·target_edge cancel, and a cone closer than one target edge (edge-graph distance) to the
///     boundary, a feature or another cone moves to the nearest vertex of its region that is not
///     (on a region too small for the spacing, e.g. a tetrahedron, to its roomiest one, where units
///     stack up to valence 2) (boundary and feature corners stay where the geometry puts them,
///     however close: cancelling close corners of opposite turning was tried and folded quads on
///     mouth.obj without helping robot.obj);
///  4. (+, −) pairs of one region are removed, each + with its nearest −, the one leaving the
///     smallest spread first, while the spread of u (below) stays within
///     max(max_log_scale_spread, the spread with the field's cones): fewer cones for no more
///     distortion;
///  5. while the log scale factor u (LinearScaleFactor: the first Newton step of the Ricci flow,
///     one back substitution per cone set) spreads more than max_log_scale_spread (over the
///     vertices farther than one target edge from every cone, as u is singular at a cone), a
///     valence-3 cone where u is smallest and a valence-5 cone where it is largest in that
///     region (Ben-Chen, Gotsman, Bunin 2008), at most max_refinement_rounds times, kept only
///     while they help.
/// The spec lists every vertex on a feature whose valence (the sum of its sectors') is not the
/// regular one, as a cone inside and a corner on the boundary; resolve_cones splits it back into
/// the same sector valences. Throws InputError for a non-positive target edge, a feature pair that
/// is not an edge, a mesh the field cannot be built on, or a region with too few interior vertices
/// for its cones; std::logic_error when the result breaks Gauss–Bonnet (a bug).
AutoCones auto_cones(const Mesh& mesh, const Eigen::MatrixXd& V, const AutoConeOptions& options);

}  // namespace rq
