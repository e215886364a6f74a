// Loading a mesh file, a CAD model or a domain spec into a validated triangle mesh.
#include "ricciquad/pipeline/load_input.h"

#include <Eigen/Geometry>
#include <chrono>
#include <numeric>
#include <stdexcept>

#include "ricciquad/core/error.h"
#include "ricciquad/io/file_extension.h"
#include "ricciquad/io/read_mesh.h"
#include "ricciquad/mesh/mesh.h"
#include "ricciquad/mesh/validate.h"

namespace rq {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

bool is_domain_spec_path(const std::string& path) { return lowercase_extension(path) == ".json"; }

LoadedInput load_domain(const DomainSpec& spec, const ProgressSink& progress) {
  const auto start = std::chrono::steady_clock::now();
  DomainMesh domain = triangulate_domain(spec, progress);
  LoadedInput input;
  input.V = std::move(domain.V);
  input.F = std::move(domain.F);
  input.file_vertices = static_cast<int>(input.V.rows());
  input.input_vertex.resize(static_cast<std::size_t>(input.V.rows()));
  std::iota(input.input_vertex.begin(), input.input_vertex.end(), 0);
  input.from_domain = true;
  input.cones = std::move(domain.cones);
  input.seconds = seconds_since(start);
  return input;
}

LoadedInput load_cad(const std::string& path, const CadMeshSize& size, const ProgressSink& progress) {
  const auto start = std::chrono::steady_clock::now();
  CadMesh cad = read_cad(path, size, progress);
  PolygonSoup soup;
  soup.V = cad.V;
  soup.faces.reserve(static_cast<std::size_t>(cad.F.rows()));
  for (Eigen::Index f = 0; f < cad.F.rows(); ++f) soup.faces.push_back({cad.F(f, 0), cad.F(f, 1), cad.F(f, 2)});
  soup.warnings = cad.warnings;
  LoadedInput input;
  try {
    input = load_soup(soup);
  } catch (const InputError& e) {
    throw InputError(path + ": the triangulated CAD model is not one manifold, oriented surface: " + e.what());
  }
  if (input.F.rows() != cad.F.rows())
    throw std::logic_error("internal error: validation dropped triangles of the CAD mesh of " + path);
  // Validation keeps the triangles in order and maps kept vertices to Gmsh's (input_vertex).
  std::vector<int> kept(static_cast<std::size_t>(cad.V.rows()), -1);
  for (std::size_t v = 0; v < input.input_vertex.size(); ++v) kept[static_cast<std::size_t>(input.input_vertex[v])] = static_cast<int>(v);
  for (CadCurve& curve : cad.curves)
    for (std::array<int, 2>& e : curve.edges)
      for (int& v : e) v = kept[static_cast<std::size_t>(v)];
  // A closed part: outward normals (positive enclosed volume), as a solid's faces are in CAD.
  if (Mesh(static_cast<int>(input.V.rows()), input.F).boundaryLoops().empty()) {
    double volume = 0;
    for (Eigen::Index f = 0; f < input.F.rows(); ++f) {
      const Eigen::Vector3d a = input.V.row(input.F(f, 0)), b = input.V.row(input.F(f, 1)), c = input.V.row(input.F(f, 2));
      volume += a.dot(b.cross(c));
    }
    if (volume < 0) input.F.col(1).swap(input.F.col(2));
  }
  input.cad_surface = std::move(cad.face_surface);
  input.cad_surfaces = std::move(cad.surfaces);
  input.cad_curves = std::move(cad.curves);
  input.seconds = seconds_since(start);
  return input;
}

LoadedInput load_input(const std::string& path, const ProgressSink& progress, const CadMeshSize& cad_size) {
  if (is_domain_spec_path(path)) return load_domain(read_domain_spec(path), progress);
  if (is_cad_path(path)) return load_cad(path, cad_size, progress);
  const auto start = std::chrono::steady_clock::now();
  if (progress) progress("reading " + path);
  LoadedInput input = load_soup(read_mesh(path));
  input.seconds = seconds_since(start);
  return input;
}

LoadedInput load_soup(const PolygonSoup& soup) {
  const auto start = std::chrono::steady_clock::now();
  ValidatedMesh mesh = require_valid(soup);
  LoadedInput input;
  input.V = std::move(mesh.V);
  input.F = std::move(mesh.F);
  input.input_vertex = std::move(mesh.input_vertex);
  input.file_vertices = static_cast<int>(soup.V.rows());
  input.warnings = soup.warnings;
  for (const Finding& f : mesh.findings)
    if (f.severity == Finding::Severity::Warning) input.warnings.add(f.message);
  input.seconds = seconds_since(start);
  return input;
}

ConeSpec cone_spec_for(const LoadedInput& input, const std::string& cones_path) {
  ConeSpec automatic;
  automatic.automatic = true;
  automatic.source = "auto";
  if (cones_path == "auto") return automatic;
  if (cones_path == "none") {
    ConeSpec none;   // no interior cones, corners "auto"
    none.source = "none";
    return none;
  }
  if (input.from_domain) {
    if (!cones_path.empty())
      throw InputError("cones: the domain spec already carries its cones; drop --cones " + cones_path +
                       " or move its entries into the domain spec's \"cones\"");
    const bool has_cones = !input.cones.cones.empty() || input.cones.corners != ConeSpec::Corners::Auto;
    if (!has_cones) return automatic;
    ConeSpec spec = input.cones;
    spec.source = "domain";
    return spec;
  }
  if (cones_path.empty()) return automatic;
  ConeSpec spec = reindexed_cone_spec(input, read_cone_spec(cones_path), cones_path);
  spec.source = cones_path;
  return spec;
}

ConeSpec reindexed_cone_spec(const LoadedInput& input, ConeSpec spec, const std::string& where) {
  // The validator may weld or drop vertices: map file indices onto the kept vertices.
  std::vector<int> kept(static_cast<std::size_t>(input.file_vertices), -1);
  for (std::size_t v = 0; v < input.input_vertex.size(); ++v) kept[input.input_vertex[v]] = static_cast<int>(v);
  auto reindex = [&](std::vector<ConeEntry>& entries) {
    for (ConeEntry& c : entries) {
      if (!c.vertex || *c.vertex < 0 || *c.vertex >= input.file_vertices) continue;   // resolve_cones reports it
      const int v = kept[static_cast<std::size_t>(*c.vertex)];
      if (v < 0)
        throw InputError("cones: " + where + ": vertex " + std::to_string(*c.vertex) +
                         " was welded into another vertex or dropped as unreferenced by validation; give its `position` instead or pick a vertex that a face uses");
      c.vertex = v;
    }
  };
  reindex(spec.cones);
  reindex(spec.corner_list);
  for (auto& pair : spec.features)
    for (int* end : {&pair.first, &pair.second}) {
      if (*end < 0 || *end >= input.file_vertices)
        throw InputError("cones: " + where + ": features: vertex " + std::to_string(*end) +
                         " is out of range: the mesh file has " + std::to_string(input.file_vertices) + " vertices");
      const int v = kept[static_cast<std::size_t>(*end)];
      if (v < 0)
        throw InputError("cones: " + where + ": features: vertex " + std::to_string(*end) +
                         " was welded into another vertex or dropped as unreferenced by validation; list the vertex "
                         "that a face uses");
      *end = v;
    }
  return spec;
}

}  // namespace rq
