// The files the editor's page downloads, made from the served input and a resolved cone set or a
// quad result (docs/cli.md, `serve`).
#pragma once
#include <string>

#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/pipeline/load_input.h"
#include "ricciquad/pipeline/quad.h"

namespace rq::server {

/// The resolved cones as a cone spec of the mesh file: every cone and corner by its vertex index
/// in the file (input.input_vertex), corners as a list, so `--cones` gives the same cone set.
ConeSpec file_cone_spec(const LoadedInput& input, const ConeSet& cones);

/// The domain spec at `domain_path` (the served input, read again) with "cones" and "corners"
/// replaced by the resolved cones' 2D positions, for `ricciquad quad` to run as it is. Throws
/// InputError when the file cannot be read or parsed.
std::string domain_spec_with_cones(const std::string& domain_path, const LoadedInput& input, const ConeSet& cones);

/// Whether `extension` (with its dot, lower case) is a mesh format the writers know.
bool is_mesh_extension(const std::string& extension);

/// The quad mesh of `result` as the bytes write_quad_outputs writes for `extension` (".obj",
/// ".off", ".ply", ".msh", ".vtk", ".vtu", ".inp"), through a file in a private temporary folder
/// that is removed again. Throws InputError for any other extension.
std::string quad_mesh_text(const QuadResult& result, const std::string& extension);

}  // namespace rq::server
