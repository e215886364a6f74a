// The feature curves of a loaded input (docs/design.md §2a): the edges the cone spec lists, CAD
// curves between two CAD surfaces, and detected sharp edges.
#pragma once
#include "ricciquad/cones/auto_cones.h"
#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/core/diagnostics.h"
#include "ricciquad/mesh/feature_edges.h"
#include "ricciquad/pipeline/load_input.h"

namespace rq {

/// `--features ANGLE|none`: interior edges whose dihedral angle exceeds angle_degrees are feature
/// curves (Angle), or none are (None, the default: on scans and bad triangulations the detected
/// creases still break later stages, docs/design.md §14).
struct FeatureRequest {
  enum class Mode { Angle, None };
  Mode mode = Mode::None;
  double angle_degrees = 35;
  /// The scale below which detected curves are noise: curves shorter than this, and curves that
  /// enclose a region of less area than its square, are dropped; 0: two target quad edges.
  double min_curve_length = 0;
};

/// The feature curves of an input: those it states and those detected.
struct InputFeatures {
  FeatureCurves stated;     // the spec's "features" and a CAD model's curves between two CAD surfaces
  FeatureCurves detected;   // sharp edges (FeatureRequest), not among `stated`
  FeatureCurves all() const { return merge_feature_curves(stated, detected); }
};

/// The spec's "features", for a CAD model every curve between two different CAD surfaces (a seam
/// bounds one surface on both sides and is not a feature), and the detected sharp edges: curves
/// (sharp edges joined at shared vertices) at least min_curve_length long, and none that bounds a
/// region (feature_regions) of less area than min_curve_length² — the isolated sharp edges and
/// small closed creases of noise, slivers or flipped triangles are not features worth a quad.
/// `target_edge` is the target quad edge (input units) that sets the default min_curve_length.
/// Throws InputError for an angle outside (0, 180) degrees or a listed pair that is not an edge.
InputFeatures input_features(const LoadedInput& input, const ConeSpec& spec, const FeatureRequest& request,
                             double target_edge);

/// auto_cones for the input's feature curves (`options.features` is set here): all of them, or,
/// when the detected ones leave a region no cone set fits (auto_cones' InputError: too small or
/// too thin for its curvature), only the stated ones, with a warning in `warnings`. `used` gets
/// the curves the cones were placed for.
AutoCones auto_cones_for_features(const Mesh& mesh, const Eigen::MatrixXd& V, AutoConeOptions options,
                                  const InputFeatures& features, FeatureCurves& used, Warnings& warnings);

}  // namespace rq
