// `ricciquad info`: validation findings and topology of a mesh file or domain spec (docs/design.md §2).
#pragma once
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "ricciquad/core/diagnostics.h"
#include "ricciquad/io/polygon_soup.h"
#include "ricciquad/mesh/topology.h"
#include "ricciquad/mesh/validate.h"

namespace rq {

/// What is known about an input: counts as read, validation findings and, when the mesh is
/// accepted, its topology (of the validated mesh).
struct MeshInfo {
  int file_vertices = 0, file_faces = 0;
  std::vector<Finding> findings;
  std::optional<Topology> topology;   // empty when validation found errors
  std::string error_summary;          // the validator's summary of its errors (empty when valid)
  bool from_cad = false;              // a CAD model triangulated by read_cad
  int cad_surfaces = 0, cad_curves = 0;   // its surface and curve counts (curves with mesh edges)
  bool valid() const { return topology.has_value(); }
};

/// Validates a polygon soup (validate.h) and, when it is accepted, computes its topology.
MeshInfo mesh_info(const PolygonSoup& soup);

/// mesh_info() of triangle arrays (#V×3, #F×3), e.g. a triangulated domain.
MeshInfo mesh_info(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

/// mesh_info() of a mesh file, of the triangulated domain when `path` is a domain spec, or of
/// the triangulated CAD model (read_cad at the default size) with its surface and curve counts.
/// Throws InputError only when the file cannot be read (or a CAD model not triangulated) at all.
MeshInfo input_info(const std::string& path, const ProgressSink& progress = {});

/// JSON object with keys vertices, faces, edges, euler, genus, components,
/// boundary_loops [{edges, length}], valid and findings [{severity, message}], and for a CAD
/// model cad_surfaces and cad_curves.
std::string mesh_info_json(const MeshInfo& info);

/// Human-readable multi-line summary of the same facts.
std::string mesh_info_text(const MeshInfo& info);

}  // namespace rq
