// The per-format checks of check_input: each accepted result is tested against facts recomputed
// here from the result alone (indices in range, counts, Euler characteristic, a spec's round trip).
#include "input_checks.h"

#include <cmath>
#include <set>
#include <utility>

#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/core/error.h"
#include "ricciquad/domain/domain.h"
#include "ricciquad/io/format_readers.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/mesh.h"
#include "ricciquad/pipeline/mesh_info.h"

namespace rq::fuzz {
namespace {

/// Accepted domain specs are triangulated (Gmsh) up to this expected vertex count.
constexpr double kMaxTriangulatedVertices = 1000;

void require(bool condition, const std::string& what) {
  if (!condition) throw ContractViolation(what);
}

void check_soup(const PolygonSoup& soup) {
  require(soup.V.cols() == 3, "the soup's positions are not #V×3");
  for (const std::vector<int>& face : soup.faces) require(face.size() >= 3, "a face with fewer than 3 vertices");
  if (soup.from_stl) require(soup.V.rows() == 3 * static_cast<Eigen::Index>(soup.faces.size()),
                             "an STL soup without three fresh vertices per triangle");
}

/// The accepted mesh: finite positions kept from the soup, triangles on every vertex, and the
/// topology `info` prints recomputed from the triangles.
void check_validated(const ValidatedMesh& mesh, const PolygonSoup& soup, const Topology& t) {
  const Eigen::Index n = mesh.V.rows();
  require(n > 0 && mesh.V.cols() == 3 && mesh.F.cols() == 3 && mesh.V.allFinite(), "a malformed accepted mesh");
  require(mesh.input_vertex.size() == static_cast<std::size_t>(n), "input_vertex does not cover the vertices");
  for (Eigen::Index v = 0; v < n; ++v) {
    const int source = mesh.input_vertex[static_cast<std::size_t>(v)];
    require(source >= 0 && source < soup.V.rows(), "input_vertex points outside the soup");
    require(mesh.V.row(v) == soup.V.row(source), "a kept vertex moved away from its soup position");
  }
  std::vector<bool> used(static_cast<std::size_t>(n), false);
  std::set<std::pair<int, int>> edges;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.F(f, k), b = mesh.F(f, (k + 1) % 3);
      require(a >= 0 && a < n && a != b, "a triangle with an index out of range or a repeated vertex");
      used[static_cast<std::size_t>(a)] = true;
      edges.insert(std::minmax(a, b));
    }
  for (const bool u : used) require(u, "an accepted mesh keeps an unreferenced vertex");
  const int n_edges = static_cast<int>(edges.size());
  require(t.vertices == n && t.faces == mesh.F.rows() && t.edges == n_edges, "info's counts are wrong");
  require(t.euler == t.vertices - t.edges + t.faces && t.components == 1, "info's Euler characteristic is wrong");
  int boundary_edges = 0;
  for (const int size : t.boundary_loop_sizes) boundary_edges += size;
  require(boundary_edges <= n_edges && 2 * t.genus == 2 - t.euler - static_cast<int>(t.boundary_loop_sizes.size()),
          "info's boundary loops or genus are wrong");
}

void check_mesh(PolygonSoup (*reader)(std::string_view, const std::string&), const std::string& bytes) {
  const PolygonSoup soup = reader(bytes, "fuzz-input");
  check_soup(soup);
  const MeshInfo info = mesh_info(soup);
  mesh_info_json(info);
  mesh_info_text(info);
  ValidatedMesh mesh;
  bool accepted = true;
  try {
    mesh = require_valid(soup);
  } catch (const InputError&) {
    accepted = false;
  }
  require(accepted == info.valid(), "info and require_valid disagree on whether the mesh is valid");
  if (!accepted) throw InputError(info.error_summary);
  check_validated(mesh, soup, *info.topology);
}

void check_entries(const std::vector<ConeEntry>& entries) {
  for (const ConeEntry& e : entries) {
    require(e.vertex.has_value() != e.position.has_value(), "a cone entry without exactly one of vertex/position");
    require(!e.vertex || *e.vertex >= 0, "a negative cone vertex");
    require(!e.position || e.position->allFinite(), "a non-finite cone position");
    require(e.valence >= 1, "a cone valence below 1");
  }
}

bool same_entries(const std::vector<ConeEntry>& a, const std::vector<ConeEntry>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].vertex != b[i].vertex || a[i].valence != b[i].valence || a[i].position.has_value() != b[i].position.has_value() ||
        (a[i].position && *a[i].position != *b[i].position))
      return false;
  return true;
}

void check_cones(const std::string& bytes) {
  const ConeSpec spec = parse_cone_spec(bytes, "fuzz-input");
  check_entries(spec.cones);
  check_entries(spec.corner_list);
  const ConeSpec again = parse_cone_spec(cone_spec_json(spec), "written back");
  require(same_entries(spec.cones, again.cones) && same_entries(spec.corner_list, again.corner_list) &&
              spec.corners == again.corners,
          "a cone spec does not read back as written");
  static const TriangleArrays grid = grid_rectangle(4, 4, 1, 1);
  const Mesh mesh(static_cast<int>(grid.V.rows()), grid.F);
  const ConeSet cones = resolve_cones(spec, mesh, grid.V);
  for (const Cone& c : cones.cones) require(c.vertex >= 0 && c.vertex < mesh.nVertices(), "a resolved cone off the mesh");
  require_gauss_bonnet(mesh, cones);
}

void check_domain(const std::string& bytes, bool triangulate) {
  const DomainSpec spec = parse_domain_spec(bytes, "fuzz-input");
  check_domain_spec(spec, "parsed");
  require((spec.mesh_size > 0) != (spec.target_vertices > 0), "a domain spec without exactly one size setting");
  const double area = domain_area(spec), length = domain_boundary_length(spec);
  require(std::isfinite(area) && area > 0 && std::isfinite(length) && length > 0,
          "an accepted domain without a finite positive area and boundary length");
  check_entries(spec.cones.cones);
  check_entries(spec.cones.corner_list);
  const double h = spec.mesh_size > 0 ? spec.mesh_size : mesh_size_for_vertices(spec, spec.target_vertices);
  if (!triangulate || !(expected_vertices(spec, h) <= kMaxTriangulatedVertices)) return;
  const DomainMesh domain = triangulate_domain(spec);
  require(mesh_info(domain.V, domain.F).valid(), "Gmsh's triangulation of an accepted domain is not a valid mesh");
  const double eps = domain_tolerance(spec);
  require(domain.cones.cones.size() == spec.cones.cones.size(), "a cone got lost in the triangulation");
  for (std::size_t i = 0; i < spec.cones.cones.size(); ++i) {
    const auto& vertex = domain.cones.cones[i].vertex;
    require(vertex && *vertex >= 0 && *vertex < domain.V.rows() &&
                (domain.V.row(*vertex).transpose() - *spec.cones.cones[i].position).norm() <= eps,
            "a cone is not a mesh vertex at its position");
  }
}

}  // namespace

void check_input(const std::string& format, const std::string& bytes) {
  if (format == "obj") return check_mesh(&read_obj, bytes);
  if (format == "off") return check_mesh(&read_off, bytes);
  if (format == "ply-ascii" || format == "ply-binary") return check_mesh(&read_ply, bytes);
  if (format == "stl-ascii" || format == "stl-binary") return check_mesh(&read_stl, bytes);
  if (format == "cones") return check_cones(bytes);
  if (format == "domain" || format == "domain-gmsh") return check_domain(bytes, format == "domain-gmsh");
  throw std::invalid_argument("no checks for fuzz format '" + format + "'");
}

}  // namespace rq::fuzz
