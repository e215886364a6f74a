// `--remesh`: isotropic remeshing of a loaded mesh before the pipeline (docs/design.md §2), an
// option for the quad quality of ugly inputs that no stage depends on.
#pragma once
#include <optional>

#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/core/diagnostics.h"
#include "ricciquad/pipeline/load_input.h"

namespace rq {

/// The `--remesh [--remesh-length L]` choice.
struct RemeshRequest {
  bool enabled = false;
  std::optional<double> length;   // target edge length in input units; unset: the command's default
};

/// What the remeshing did, as the reports state it.
struct RemeshSummary {
  double target_length = 0;
  int vertices_before = 0, faces_before = 0, vertices_after = 0, faces_after = 0;
  int sharp_edges = 0;      // input edges kept as sharp features
  int fixed_vertices = 0;   // input vertices kept in place (cones, corners, feature ends)
  double seconds = 0;
};

/// A loaded input remeshed, with the cone spec that follows it.
struct RemeshedInput {
  /// The remeshed surface with the original's warnings and load time; input_vertex is the file
  /// index of each vertex kept in place and −1 for the others; no CAD tags (the original keeps them).
  LoadedInput input;
  ConeSpec cones;   // the spec's vertex entries (cones and listed corners) re-indexed; positions as given
  RemeshSummary summary;
};

/// isotropic_remesh of `input` to edge length `length` with the vertices the cone spec names by
/// index (cones and listed corners) kept in place, and the spec re-indexed onto the result;
/// automatic cones and cones given by position are then found on the remeshed surface. Throws
/// InputError for a domain spec (Gmsh triangulates it at its own mesh size already: remeshing
/// is for mesh files and CAD models), for a length that is not finite and positive and for a
/// cone vertex out of range.
RemeshedInput remesh_input(const LoadedInput& input, const ConeSpec& cones, double length,
                           const ProgressSink& progress = {});

}  // namespace rq
