// --remesh: the loaded mesh remeshed (isotropic_remesh) and its cone spec re-indexed.
#include "ricciquad/pipeline/remesh_input.h"

#include <chrono>
#include <sstream>
#include <stdexcept>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/isotropic_remesh.h"

namespace rq {
namespace {

/// The vertex indices a cone spec names (cones and listed corners).
std::vector<int> spec_vertices(const ConeSpec& spec) {
  std::vector<int> out;
  for (const std::vector<ConeEntry>* entries : {&spec.cones, &spec.corner_list})
    for (const ConeEntry& e : *entries)
      if (e.vertex) out.push_back(*e.vertex);
  return out;
}

}  // namespace

RemeshedInput remesh_input(const LoadedInput& input, const ConeSpec& cones, double length,
                           const ProgressSink& progress) {
  if (input.from_domain)
    throw InputError("remesh: --remesh is for mesh files and CAD models; a domain spec is triangulated by Gmsh at "
                     "its mesh_size or target_vertices already, change those instead");
  const auto start = std::chrono::steady_clock::now();
  RemeshOptions options;
  options.target_length = length;
  options.kept_vertices = spec_vertices(cones);
  for (int v : options.kept_vertices)
    if (v < 0 || v >= input.V.rows())
      throw InputError("remesh: cone vertex " + std::to_string(v) + " is not a vertex of the mesh (0.." +
                       std::to_string(input.V.rows() - 1) + ")");
  if (progress) {
    std::ostringstream line;
    line << "remesh: isotropic remeshing of " << input.V.rows() << " vertices, " << input.F.rows()
         << " faces to edge length " << length;
    progress(line.str());
  }
  const RemeshedMesh remeshed = isotropic_remesh(input.V, input.F, options);

  RemeshedInput out;
  out.input.V = remeshed.mesh.V;
  out.input.F = remeshed.mesh.F;
  out.input.input_vertex.assign(static_cast<std::size_t>(remeshed.mesh.V.rows()), -1);
  for (std::size_t v = 0; v < remeshed.new_index.size(); ++v)
    if (remeshed.new_index[v] >= 0) out.input.input_vertex[static_cast<std::size_t>(remeshed.new_index[v])] = input.input_vertex[v];
  out.input.file_vertices = input.file_vertices;
  out.input.warnings = input.warnings;
  out.input.seconds = input.seconds;
  out.cones = cones;
  for (std::vector<ConeEntry>* entries : {&out.cones.cones, &out.cones.corner_list})
    for (ConeEntry& e : *entries)
      if (e.vertex) {
        const int moved = remeshed.new_index[static_cast<std::size_t>(*e.vertex)];
        if (moved < 0) throw std::logic_error("internal error: remesh: kept vertex " + std::to_string(*e.vertex) + " was lost");
        e.vertex = moved;
      }
  RemeshSummary& s = out.summary;
  s.target_length = length;
  s.vertices_before = static_cast<int>(input.V.rows());
  s.faces_before = static_cast<int>(input.F.rows());
  s.vertices_after = static_cast<int>(remeshed.mesh.V.rows());
  s.faces_after = static_cast<int>(remeshed.mesh.F.rows());
  s.sharp_edges = remeshed.sharp_edges;
  s.fixed_vertices = remeshed.fixed_vertices;
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (progress)
    progress("remesh: " + std::to_string(s.vertices_after) + " vertices, " + std::to_string(s.faces_after) +
             " faces (" + std::to_string(s.sharp_edges) + " sharp edges and " + std::to_string(s.fixed_vertices) +
             " vertices kept)");
  return out;
}

}  // namespace rq
