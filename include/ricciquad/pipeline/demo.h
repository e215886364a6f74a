// `ricciquad demo`: the whole available pipeline on the built-in default domain.
#pragma once
#include <string>

#include "ricciquad/core/diagnostics.h"
#include "ricciquad/pipeline/flatten.h"
#include "ricciquad/pipeline/load_input.h"
#include "ricciquad/pipeline/mesh_info.h"

namespace rq {

/// The default domain, triangulated, and where the demo writes its files.
struct DemoMesh {
  std::string spec_path, mesh_path, flat_path, report_path;
  LoadedInput input;
  MeshInfo info;
};

/// Creates `dir` if needed and writes the default domain spec (default_domain.h) and its
/// triangulation (OBJ) there. Throws InputError when `dir` cannot be created or written.
DemoMesh demo_mesh(const std::string& dir, const ProgressSink& progress = {});

/// Flattens the demo mesh with its cones and writes the uv mesh and the report next to it.
FlattenResult demo_flatten(const DemoMesh& demo, const ProgressSink& progress = {});

}  // namespace rq
