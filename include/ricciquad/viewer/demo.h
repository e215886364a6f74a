// `ricciquad demo`: the whole available pipeline on the built-in default domain.
#pragma once
#include <string>

#include "ricciquad/core/diagnostics.h"
#include "ricciquad/pipeline/flatten.h"
#include "ricciquad/pipeline/load_input.h"
#include "ricciquad/pipeline/mesh_info.h"
#include "ricciquad/pipeline/quad.h"

namespace rq {

/// The default domain, triangulated, and where the demo writes its files.
struct DemoMesh {
  std::string spec_path, mesh_path, flat_path, quad_path, skeleton_path, report_path;
  std::string svg_path, png_path, html_path;   // pictures of the quad result
  LoadedInput input;
  MeshInfo info;
};

/// Creates `dir` if needed and writes the default domain spec (default_domain.h) and its
/// triangulation (OBJ) there. Throws InputError when `dir` cannot be created or written.
DemoMesh demo_mesh(const std::string& dir, const ProgressSink& progress = {});

/// Runs the quad pipeline (quad_pipeline, default size) on the demo mesh with its cones and
/// writes the flattened uv mesh, the quad mesh, the skeleton, the quad report and the pictures
/// (SVG and PNG of the quads, skeleton and cones; the 3D HTML view with every layer) next to it.
QuadResult demo_quad(const DemoMesh& demo, const ProgressSink& progress = {});

}  // namespace rq
