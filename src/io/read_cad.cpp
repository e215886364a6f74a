// CAD models opened and triangulated with Gmsh (OpenCASCADE): every surface meshed, with the
// surface tag of every triangle and the mesh edges of every curve (docs/design.md §2).
#include "ricciquad/io/read_cad.h"

#include <gmsh.h>
#include <unistd.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <map>
#include <stdexcept>

#include "gmsh_session.h"
#include "ricciquad/core/error.h"
#include "ricciquad/io/file_extension.h"
#include "ricciquad/io/number_text.h"

namespace rq {
namespace {

/// OpenCASCADE's STEP and IGES readers print their parse errors on standard output, past Gmsh's
/// logger: while an import runs, file descriptor 1 points at /dev/null (so `info --json` stays JSON).
class QuietStdout {
 public:
  QuietStdout() {
    std::cout.flush();
    std::fflush(stdout);
    saved_ = dup(1);
    const int null = open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null >= 0) dup2(null, 1);
    if (null >= 0) close(null);
  }
  ~QuietStdout() {
    std::fflush(stdout);
    if (saved_ >= 0) {
      dup2(saved_, 1);
      close(saved_);
    }
  }
  QuietStdout(const QuietStdout&) = delete;
  QuietStdout& operator=(const QuietStdout&) = delete;

 private:
  int saved_ = -1;
};

/// "a STEP file", "an IGES file", … for the messages.
std::string format_name(const std::string& extension) {
  if (extension == ".step" || extension == ".stp") return "a STEP file";
  if (extension == ".iges" || extension == ".igs") return "an IGES file";
  if (extension == ".brep") return "an OpenCASCADE BRep file";
  return "a Gmsh .geo script";
}

std::string text(double x) {
  std::string out;
  append_real(out, x, 6);
  return out;
}

/// Triangles of every surface as Gmsh meshed them: node tags, 3 per triangle, and the surface of each.
struct SurfaceTriangles {
  std::vector<std::size_t> nodes;
  std::vector<int> surface;
};

/// Sum of the triangle areas of the current mesh (surface by surface).
double mesh_area(const std::vector<int>& surfaces) {
  double area = 0;
  for (int s : surfaces) {
    std::vector<std::size_t> node_tags, tags, nodes;
    std::vector<double> xyz, params;
    gmsh::model::mesh::getNodes(node_tags, xyz, params, 2, s, true, false);
    std::map<std::size_t, Eigen::Vector3d> position;
    for (std::size_t i = 0; i < node_tags.size(); ++i)
      position[node_tags[i]] = Eigen::Vector3d(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    gmsh::model::mesh::getElementsByType(2, tags, nodes, s);
    for (std::size_t t = 0; t + 2 < nodes.size(); t += 3) {
      const Eigen::Vector3d a = position[nodes[t]], b = position[nodes[t + 1]], c = position[nodes[t + 2]];
      area += 0.5 * (b - a).cross(c - a).norm();
    }
  }
  return area;
}

/// The model's surface area: OpenCASCADE's exact areas, or for a model of Gmsh's own kernel
/// (a .geo without SetFactory("OpenCASCADE")) the area of a coarse mesh (a fiftieth of the
/// bounding-box diagonal), removed again.
double model_area(const std::string& path, const std::vector<int>& surfaces) {
  double area = 0;
  const std::string failure = gmsh_failure([&] {
    gmsh::vectorpair occ;
    gmsh::model::occ::getEntities(occ, 2);
    if (occ.size() == surfaces.size()) {
      for (int s : surfaces) {
        double a = 0;
        gmsh::model::occ::getMass(2, s, a);
        area += a;
      }
      return;
    }
    double x0, y0, z0, x1, y1, z1;
    gmsh::model::getBoundingBox(-1, -1, x0, y0, z0, x1, y1, z1);
    const double diagonal = std::sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0) + (z1 - z0) * (z1 - z0));
    gmsh::option::setNumber("Mesh.MeshSizeMin", 0);
    gmsh::option::setNumber("Mesh.MeshSizeMax", diagonal / 50);
    gmsh::model::mesh::generate(2);
    area = mesh_area(surfaces);
    gmsh::model::mesh::clear();
  });
  if (!failure.empty()) throw InputError(path + ": Gmsh could not mesh the CAD surfaces (" + failure + ")");
  return area;
}

}  // namespace

bool is_cad_path(const std::string& path) {
  const std::string e = lowercase_extension(path);
  return e == ".step" || e == ".stp" || e == ".iges" || e == ".igs" || e == ".brep" || e == ".geo";
}

/// IGES faces are sewn where their edges lie within this fraction of the model's diagonal.
constexpr double kIgesSewing = 1e-6;

CadMesh read_cad(const std::string& path, const CadMeshSize& size, const ProgressSink& progress) {
  if (!std::ifstream(path)) throw InputError("cannot open " + path + " (missing or unreadable)");
  const std::string extension = lowercase_extension(path);
  const GmshSession session;
  if (progress) progress("reading " + path + " with Gmsh");
  std::string failure;
  {
    const QuietStdout quiet;
    failure = gmsh_failure([&] {
      gmsh::model::add("cad");
      if (extension == ".iges" || extension == ".igs") {
        // IGES files hold trimmed faces without shared edges: sew them into one shell, at a
        // tolerance relative to the model's size (OpenCASCADE's default 1e-8 leaves the faces of
        // an exported solid partly unsewn, Gmsh's own IGES export among them).
        gmsh::open(path);
        double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
        gmsh::model::getBoundingBox(-1, -1, x0, y0, z0, x1, y1, z1);
        const double diagonal = std::sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0) + (z1 - z0) * (z1 - z0));
        gmsh::clear();
        gmsh::model::add("cad");
        gmsh::option::setNumber("Geometry.OCCSewFaces", 1);
        if (std::isfinite(diagonal) && diagonal > 0) gmsh::option::setNumber("Geometry.Tolerance", kIgesSewing * diagonal);
      } else {
        gmsh::option::setNumber("Geometry.OCCSewFaces", 0);
      }
      gmsh::open(path);
    });
  }
  if (!failure.empty())
    throw InputError(path + ": Gmsh could not read it as a CAD model (" + failure + "): is it truncated, or not " +
                     format_name(extension) + "?");

  CadMesh out;
  gmsh::vectorpair entities;
  gmsh::model::getEntities(entities);
  for (const auto& [dim, tag] : entities)
    if (dim == 2) out.surfaces.push_back(tag);
  std::sort(out.surfaces.begin(), out.surfaces.end());
  if (entities.empty()) throw InputError(path + ": the CAD model is empty (no points, curves or surfaces)");
  if (out.surfaces.empty())
    throw InputError(path + ": the CAD model has no surfaces (only " + std::to_string(entities.size()) +
                     " points and curves): ricciquad meshes surfaces");

  out.triangle_size = cad_triangle_size(model_area(path, out.surfaces), size);
  if (progress)
    progress("meshing " + std::to_string(out.surfaces.size()) + " CAD surfaces at size " + text(out.triangle_size));
  std::vector<std::vector<std::size_t>> surface_nodes(out.surfaces.size());
  std::vector<std::size_t> node_tags;
  std::vector<double> coords;
  failure = gmsh_failure([&] {
    gmsh::option::setNumber("Mesh.Algorithm", 6);   // Frontal-Delaunay, as for domains
    gmsh::option::setNumber("Mesh.MeshSizeMin", out.triangle_size / 10);
    gmsh::option::setNumber("Mesh.MeshSizeMax", out.triangle_size);
    gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);      // a .geo's point sizes do not override the rule
    gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 12);  // 12 triangles per full turn on fillets and holes
    gmsh::option::setNumber("Mesh.ElementOrder", 1);
    gmsh::option::setNumber("Mesh.RecombineAll", 0);
    gmsh::model::mesh::generate(2);
  });
  if (!failure.empty()) throw InputError(path + ": Gmsh could not mesh the CAD surfaces (" + failure + ")");
  failure = gmsh_failure([&] {
    for (std::size_t i = 0; i < out.surfaces.size(); ++i) {
      std::vector<std::size_t> tags;
      gmsh::model::mesh::getElementsByType(2, tags, surface_nodes[i], out.surfaces[i]);
    }
    std::vector<double> params;
    gmsh::model::mesh::getNodes(node_tags, coords, params, -1, -1, true, false);
  });
  if (!failure.empty()) throw InputError(path + ": Gmsh could not read back the surface mesh (" + failure + ")");
  SurfaceTriangles triangles;
  for (std::size_t i = 0; i < out.surfaces.size(); ++i) {
    if (surface_nodes[i].empty())
      throw InputError(path + ": Gmsh could not triangulate CAD surface " + std::to_string(out.surfaces[i]) +
                       ": repair or remove that face");
    triangles.nodes.insert(triangles.nodes.end(), surface_nodes[i].begin(), surface_nodes[i].end());
    triangles.surface.insert(triangles.surface.end(), surface_nodes[i].size() / 3, out.surfaces[i]);
  }

  // Compact numbering: the nodes the triangles use, in increasing tag order.
  std::size_t max_tag = 0;
  for (std::size_t t : node_tags) max_tag = std::max(max_tag, t);
  std::vector<long long> position_of(max_tag + 1, -1);
  for (std::size_t i = 0; i < node_tags.size(); ++i) position_of[node_tags[i]] = static_cast<long long>(i);
  std::vector<int> index(max_tag + 1, -1);
  for (std::size_t t : triangles.nodes) {
    if (t > max_tag || position_of[t] < 0)
      throw std::logic_error("internal error: Gmsh returned a triangle of " + path + " with an unknown node");
    index[t] = 0;
  }
  int n = 0;
  for (std::size_t t = 0; t <= max_tag; ++t)
    if (index[t] == 0) index[t] = n++;
  out.V.resize(n, 3);
  for (std::size_t t = 0; t <= max_tag; ++t)
    if (index[t] >= 0)
      for (int k = 0; k < 3; ++k) out.V(index[t], k) = coords[3 * static_cast<std::size_t>(position_of[t]) + k];
  const int nf = static_cast<int>(triangles.surface.size());
  out.F.resize(nf, 3);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) out.F(f, k) = index[triangles.nodes[3 * static_cast<std::size_t>(f) + k]];
  out.face_surface = std::move(triangles.surface);

  // Curves: the 2-node lines Gmsh put on each, and the surfaces each bounds.
  std::vector<int> curve_tags;
  for (const auto& [dim, tag] : entities)
    if (dim == 1) curve_tags.push_back(tag);
  std::sort(curve_tags.begin(), curve_tags.end());
  struct CurveMesh {
    std::vector<int> surfaces;
    std::vector<std::size_t> nodes;
  };
  std::vector<CurveMesh> curve_meshes(curve_tags.size());
  failure = gmsh_failure([&] {
    for (std::size_t i = 0; i < curve_tags.size(); ++i) {
      std::vector<int> down;
      std::vector<std::size_t> tags;
      gmsh::model::getAdjacencies(1, curve_tags[i], curve_meshes[i].surfaces, down);
      gmsh::model::mesh::getElementsByType(1, tags, curve_meshes[i].nodes, curve_tags[i]);
    }
  });
  if (!failure.empty()) throw InputError(path + ": Gmsh could not read back the curve mesh (" + failure + ")");
  std::vector<int> free_curves;
  for (std::size_t i = 0; i < curve_tags.size(); ++i) {
    const CurveMesh& m = curve_meshes[i];
    if (m.nodes.empty()) continue;   // a degenerate curve (a cone's apex, a sphere's pole)
    if (m.surfaces.empty()) {
      free_curves.push_back(curve_tags[i]);
      continue;
    }
    CadCurve curve;
    curve.tag = curve_tags[i];
    curve.surfaces = m.surfaces;
    std::sort(curve.surfaces.begin(), curve.surfaces.end());
    for (std::size_t e = 0; e + 1 < m.nodes.size(); e += 2) {
      const std::size_t a = m.nodes[e], b = m.nodes[e + 1];
      if (a > max_tag || b > max_tag || index[a] < 0 || index[b] < 0)
        throw std::logic_error("internal error: a mesh edge of CAD curve " + std::to_string(curve.tag) + " of " + path +
                               " is not on the surface mesh");
      curve.edges.push_back({index[a], index[b]});
    }
    out.curves.push_back(std::move(curve));
  }
  if (!free_curves.empty())
    out.warnings.add(path + ": " + std::to_string(free_curves.size()) +
                     " CAD curves bound no surface and were left out (first: curve " + std::to_string(free_curves[0]) + ")");
  if (progress)
    progress(path + ": " + std::to_string(out.V.rows()) + " vertices, " + std::to_string(out.F.rows()) +
             " triangles on " + std::to_string(out.surfaces.size()) + " CAD surfaces");
  return out;
}

}  // namespace rq
