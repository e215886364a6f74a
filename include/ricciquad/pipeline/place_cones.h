// The `cones` pipeline: automatic cones for a loaded input, as a cone spec a user can edit.
#pragma once
#include <string>

#include "ricciquad/cones/auto_cones.h"
#include "ricciquad/pipeline/input_features.h"
#include "ricciquad/pipeline/load_input.h"

namespace rq {

struct PlaceConesOptions {
  double size = 0;     // target quad edge in input units (0 = not given)
  int faces = 0;       // approximate quad count (0 = not given); at most one of the two
  AutoConeOptions auto_cones;   // its target_edge is set from size / faces (target_quad_edge)
  FeatureRequest features;      // the feature curves the cones are placed for (input_features)
};

/// Automatic cones and what the output files need.
struct PlacedCones {
  AutoCones cones;
  ConeSpec file_spec;   // for a mesh file: vertex indices of the file; for a domain: positions
  double target_edge = 0;
  Warnings warnings;    // e.g. detected features left out (auto_cones_for_features)
};

/// auto_cones on the input's mesh at the target quad edge of `options` (target_quad_edge, which
/// refuses both or a negative size / faces with an InputError).
PlacedCones place_cones(const LoadedInput& input, const PlaceConesOptions& options);

/// Writes the cone spec (JSON) and, when `report_path` is not empty, a report with the cones'
/// counts and how they were found; atomically, a failure removes what was written.
void write_cones_outputs(const PlacedCones& placed, const std::string& spec_path, const std::string& report_path);

}  // namespace rq
