// Validation and repair of raw input (docs/design.md §2): from a PolygonSoup to a clean triangle mesh.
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
/// in a face, zero-area faces (area ≤ 1e-14·bbox diagonal²), polygon faces (planar simple ones
/// triangulated in place with one summary warning: convex ones as fans, others by ear clipping;
/// self-intersecting, far-from-planar or degenerate ones an error), STL duplicate vertices
/// (welded within 1e-12·bbox diagonal), unreferenced vertices (dropped with a warning),
/// non-manifold edges and vertices, inconsistent orientation (re-oriented with a warning when
/// orientable, keeping the majority's orientation per component; an error otherwise), several
/// connected components (an error). Kept vertices and faces stay in input order, so a clean mesh
/// comes back unchanged. Messages quote 0-based soup vertex and face indices; beyond 5 errors of
/// one kind a single "... and N more" finding counts the rest. The soup's own (reader) warnings
/// are not copied into `findings`. Never throws for bad geometry: every problem becomes a Finding.
ValidatedMesh validate(const PolygonSoup& soup);

/// validate() that throws InputError with error_summary() unless the mesh is accepted.
ValidatedMesh require_valid(const PolygonSoup& soup);

}  // namespace rq
