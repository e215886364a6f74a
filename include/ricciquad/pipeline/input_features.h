// The feature curves of a loaded input (docs/design.md §2a): sharp edges, CAD curves between two
// CAD surfaces, and the edges the cone spec lists.
#pragma once
#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/mesh/feature_edges.h"
#include "ricciquad/pipeline/load_input.h"

namespace rq {

/// `--features auto|ANGLE|none`: interior edges whose dihedral angle exceeds angle_degrees are
/// feature curves — always (Angle), never (None), or by default (Auto) only when the cones are
/// automatic: a prescribed cone set was chosen for the surface without them, and a feature corner
/// is a cone (sector_valences.h) that would change it.
struct FeatureRequest {
  enum class Mode { Auto, Angle, None };
  Mode mode = Mode::Auto;
  double angle_degrees = 35;
  /// Detected curves (connected sets of sharp edges) shorter than this in input units are dropped:
  /// the isolated sharp edges of noise, slivers or flipped triangles are not creases. flatten sets
  /// it to two target quad edges when it is 0.
  double min_curve_length = 0;
};

/// The union of the spec's "features", the sharp edges (FeatureRequest, in curves at least
/// min_curve_length long) and, for a CAD model, every
/// curve between two different CAD surfaces (a seam bounds one surface on both sides and is not a
/// feature). Throws InputError for an angle outside (0, 180) degrees or a listed pair that is not
/// an edge of the input.
FeatureCurves input_features(const LoadedInput& input, const ConeSpec& spec, const FeatureRequest& request);

}  // namespace rq
