// Loading what a front end is given (docs/design.md §2): a mesh file, a CAD model or a planar domain spec.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/core/diagnostics.h"
#include "ricciquad/domain/domain.h"
#include "ricciquad/io/polygon_soup.h"
#include "ricciquad/io/read_cad.h"

namespace rq {

/// A validated triangle mesh ready for the pipeline, and the cones that came with it.
struct LoadedInput {
  Eigen::MatrixXd V;               // #V×3
  Eigen::MatrixXi F;               // #F×3, oriented
  std::vector<int> input_vertex;   // #V: index of each vertex in the file (identity for a domain)
  int file_vertices = 0;           // vertex count as read, before welding/dropping
  bool from_domain = false;
  ConeSpec cones;                  // a domain's cones as vertex indices; empty for a mesh file
  Warnings warnings;               // reader and validator warnings
  double seconds = 0;              // time spent loading
  /// For a CAD model (read_cad), the CAD surface tag of each triangle (#F, row f of F); empty
  /// for a mesh file or a domain spec.
  std::vector<int> cad_surface;
  /// For a CAD model, the tags of its surfaces, increasing; empty otherwise.
  std::vector<int> cad_surfaces;
  /// For a CAD model, its curves as edges between vertices of V (the future feature curves,
  /// docs/design.md §2); empty otherwise.
  std::vector<CadCurve> cad_curves;
  bool from_cad() const { return !cad_surfaces.empty(); }
};

/// True when `path` names a planar domain spec (extension .json) rather than a mesh file.
bool is_domain_spec_path(const std::string& path);

/// Triangulates a domain spec with Gmsh (triangulate_domain); its cones become vertex indices.
LoadedInput load_domain(const DomainSpec& spec, const ProgressSink& progress = {});

/// Triangulates a CAD model (read_cad at the size rule of `size`) and validates the mesh like a
/// mesh file's (load_soup: one manifold, oriented, connected piece), keeping the CAD surface of
/// each triangle and the curves; a closed model is oriented with outward normals.
LoadedInput load_cad(const std::string& path, const CadMeshSize& size = {}, const ProgressSink& progress = {});

/// Reads and validates a mesh file (read_mesh + require_valid), triangulates and validates a
/// CAD model (is_cad_path, load_cad with `cad_size`), or reads and triangulates a domain spec
/// (.json). Throws InputError naming the file and the problem.
LoadedInput load_input(const std::string& path, const ProgressSink& progress = {}, const CadMeshSize& cad_size = {});

/// Validates a mesh as read (require_valid: welding, dropping unreferenced vertices, orienting)
/// into a loaded input with the reader's and the validator's warnings; what load_input does
/// after reading a mesh file, and what the Python module does with arrays. Throws InputError.
LoadedInput load_soup(const PolygonSoup& soup);

/// The cone spec to flatten `input` with: `cones_path` "auto" asks for automatic cones, "none"
/// for no interior cones and corners "auto"; otherwise the domain's cones, or the file at
/// `cones_path` (vertex indices of the file re-indexed onto the validated mesh). A mesh without
/// a cone file, and a domain spec without cones or corners, get automatic cones. Throws
/// InputError when a domain spec is given a second cone file or a cone names a vertex
/// validation dropped.
ConeSpec cone_spec_for(const LoadedInput& input, const std::string& cones_path);

/// `spec` with its vertex indices (of the mesh as read) re-indexed onto the validated mesh of
/// `input`; throws InputError naming `where` when a cone names a vertex validation welded or dropped.
ConeSpec reindexed_cone_spec(const LoadedInput& input, ConeSpec spec, const std::string& where);

}  // namespace rq
