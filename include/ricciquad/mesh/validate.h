// Validation and repair of raw input (issue 2 §3): from a PolygonSoup to a clean triangle mesh.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "ricciquad/io/polygon_soup.h"

namespace rq {

/// One finding of the validator; an error finding means the pipeline refuses the mesh.
struct Finding {
  enum class Severity { Warning, Error };
  Severity severity;
  std::string message;   // names the element (vertex/face/edge index) and the fix
};

/// Outcome of validation. When `ok()`, V/F form one connected, oriented, manifold triangle
/// mesh with no unreferenced vertex; `input_vertex` maps each kept vertex to its index in the
/// soup (welding and dropping renumber vertices).
struct ValidatedMesh {
  Eigen::MatrixXd V;             // #V×3
  Eigen::MatrixXi F;             // #F×3
  std::vector<int> input_vertex; // #V: soup index of each vertex
  std::vector<Finding> findings;
  bool ok() const;
  /// The first error's message followed by the others (for an InputError).
  std::string error_summary() const;
};

/// Checks and repairs: NaN/inf coordinates, empty mesh, indices out of range, repeated vertex
/// in a face, zero-area faces, polygon faces (convex ones fan-triangulated with a warning,
/// others an error), STL duplicate vertices (welded), unreferenced vertices (dropped with a
/// warning), non-manifold edges and vertices, inconsistent orientation (re-oriented with a
/// warning when orientable, an error otherwise), several connected components (an error).
/// Never throws for bad geometry: every problem becomes a Finding.
ValidatedMesh validate(const PolygonSoup& soup);

/// validate() that throws InputError with error_summary() unless the mesh is accepted.
ValidatedMesh require_valid(const PolygonSoup& soup);

}  // namespace rq
