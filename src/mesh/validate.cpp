// Validation and repair of a polygon soup (docs/design.md §2): element checks, STL welding, polygon
// triangulation, unreferenced vertices, then manifoldness, orientation and connectivity on the
// triangles. Every problem becomes a Finding that names the input element and the fix.
#include "ricciquad/mesh/validate.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstddef>
#include <map>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/edge_groups.h"
#include "ricciquad/mesh/face_components.h"
#include "ricciquad/mesh/face_orientation.h"
#include "ricciquad/mesh/polygon_triangulation.h"
#include "ricciquad/mesh/vertex_fans.h"
#include "ricciquad/mesh/weld_vertices.h"

namespace rq {

namespace {

constexpr double kZeroAreaFactor = 1e-14;   // zero area: area ≤ factor · bbox diagonal²
constexpr double kWeldFactor = 1e-12;       // STL welding distance: factor · bbox diagonal
constexpr int kMaxReportedPerKind = 5;      // errors of one kind listed before "and N more"
constexpr int kMaxListedIndices = 5;        // indices quoted in a summary message

std::string str(int i) { return std::to_string(i); }

std::string index_list(const std::vector<int>& indices) {
  std::string s;
  for (std::size_t i = 0; i < indices.size() && i < static_cast<std::size_t>(kMaxListedIndices); ++i)
    s += (i ? ", " : "") + str(indices[i]);
  if (indices.size() > static_cast<std::size_t>(kMaxListedIndices)) s += ", ...";
  return s;
}

// Collects findings; lists at most kMaxReportedPerKind errors of one kind and counts the rest
// in one "... and N more" finding per kind, appended when the log goes out of scope.
class FindingLog {
 public:
  explicit FindingLog(std::vector<Finding>& findings) : findings_(findings) {}
  ~FindingLog() {
    for (const auto& [kind, count] : overflow_)
      findings_.push_back({Finding::Severity::Error, "... and " + str(count) + " more " + kind});
  }
  void warning(std::string message) { findings_.push_back({Finding::Severity::Warning, std::move(message)}); }
  /// `kind` names the class in plural for the overflow line, e.g. "faces with a repeated vertex".
  void error(const std::string& kind, std::string message) {
    if (++reported_[kind] <= kMaxReportedPerKind)
      findings_.push_back({Finding::Severity::Error, std::move(message)});
    else
      ++overflow_[kind];
  }

 private:
  std::vector<Finding>& findings_;
  std::map<std::string, int> reported_, overflow_;   // a handful of kinds, not one per element
};

// Triangles built from the soup's faces, each remembering its input face.
struct Triangles {
  std::vector<Eigen::Vector3i> corners;   // soup vertex indices
  std::vector<int> source;                // soup face index per triangle
};

bool has_repeated_vertex(const std::vector<int>& face) {
  if (face.size() == 3) return face[0] == face[1] || face[1] == face[2] || face[0] == face[2];
  std::vector<int> sorted = face;
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
}

// Faces whose indices are all valid (at least 3, in range); errors for the others.
std::vector<char> check_face_indices(const PolygonSoup& soup, FindingLog& log) {
  const int nV = static_cast<int>(soup.V.rows());
  std::vector<char> usable(soup.faces.size(), 1);
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    const std::vector<int>& face = soup.faces[f];
    if (face.size() < 3) {
      log.error("faces with fewer than 3 vertices",
                "face " + str(static_cast<int>(f)) + " has only " + str(static_cast<int>(face.size())) +
                    " vertices; a face needs at least 3, remove it");
      usable[f] = 0;
      continue;
    }
    for (int v : face)
      if (v < 0 || v >= nV) {
        log.error("faces with an out-of-range vertex index",
                  "face " + str(static_cast<int>(f)) + " references vertex " + str(v) + ", but the mesh has " +
                      str(nV) + " vertices (valid indices 0.." + str(nV - 1) + "); fix the face's indices");
        usable[f] = 0;
        break;
      }
  }
  return usable;
}

// Errors for referenced vertices with NaN/inf coordinates; returns the finite-vertex flags.
std::vector<char> check_finite(const PolygonSoup& soup, const std::vector<char>& referenced, FindingLog& log) {
  std::vector<char> finite(static_cast<std::size_t>(soup.V.rows()), 1);
  for (int v = 0; v < static_cast<int>(soup.V.rows()); ++v) {
    finite[v] = soup.V.row(v).allFinite();
    if (!finite[v] && referenced[v])
      log.error("vertices with a NaN or infinite coordinate",
                "vertex " + str(v) + " has a NaN or infinite coordinate; fix its position or remove it");
  }
  return finite;
}

double bbox_diagonal(const Eigen::MatrixXd& V, const std::vector<char>& referenced, const std::vector<char>& finite) {
  Eigen::RowVector3d lo = Eigen::RowVector3d::Constant(1e300), hi = -lo;
  bool any = false;
  for (int v = 0; v < static_cast<int>(V.rows()); ++v)
    if (referenced[v] && finite[v]) {
      lo = lo.cwiseMin(V.row(v));
      hi = hi.cwiseMax(V.row(v));
      any = true;
    }
  return any ? (hi - lo).norm() : 0.0;
}

// Faces (through the weld map) checked for repeated vertices; polygons triangulated in their plane.
Triangles triangulate_faces(const PolygonSoup& soup, const std::vector<char>& usable, const std::vector<int>& weld,
                            const std::vector<char>& finite, FindingLog& log) {
  auto finite_face = [&](const std::vector<int>& face) {
    return std::all_of(face.begin(), face.end(), [&](int v) { return finite[v] != 0; });
  };
  Triangles out;
  out.corners.reserve(soup.faces.size());
  out.source.reserve(soup.faces.size());
  int quads = 0, polygons = 0;
  std::vector<int> face;
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    if (!usable[f]) continue;
    const int fi = static_cast<int>(f);
    face.clear();
    for (int v : soup.faces[f]) face.push_back(weld[v]);
    if (has_repeated_vertex(face)) {
      log.error("faces with a repeated vertex",
                "face " + str(fi) + " repeats a vertex (vertices " + index_list(face) + ")" +
                    (soup.from_stl ? " after welding coincident vertices" : "") +
                    "; remove the face or fix its indices");
      continue;
    }
    if (face.size() == 3) {
      out.corners.emplace_back(face[0], face[1], face[2]);
      out.source.push_back(fi);
      continue;
    }
    if (!finite_face(face)) continue;   // already an error; its vertices stay referenced
    const PolygonTriangulation split = triangulate_polygon(soup.V, face);
    if (split.triangles.empty()) {
      log.error("polygon faces that cannot be triangulated",
                "face " + str(fi) + " (a polygon with " + str(static_cast<int>(face.size())) + " vertices) " +
                    split.problem + ", so it cannot be triangulated; triangulate it in a mesh editor");
      continue;
    }
    ++(face.size() == 4 ? quads : polygons);
    for (const Eigen::Vector3i& t : split.triangles) {
      out.corners.push_back(t);
      out.source.push_back(fi);
    }
  }
  if (quads + polygons > 0) {
    std::string what;
    if (quads) what += str(quads) + (quads == 1 ? " quad" : " quads");
    if (quads && polygons) what += " and ";
    if (polygons) what += str(polygons) + (polygons == 1 ? " polygon" : " polygons");
    log.warning("triangulated " + what + " (convex ones as fans, others by ear clipping)");
  }
  return out;
}

void check_zero_area(const Eigen::MatrixXd& V, const Triangles& tris, const std::vector<char>& finite,
                     double diagonal, FindingLog& log) {
  const double threshold = kZeroAreaFactor * diagonal * diagonal;
  for (std::size_t t = 0; t < tris.corners.size(); ++t) {
    const Eigen::Vector3i& c = tris.corners[t];
    if (!finite[c[0]] || !finite[c[1]] || !finite[c[2]]) continue;   // already an error
    const Eigen::Vector3d a = V.row(c[0]), b = V.row(c[1]), d = V.row(c[2]);
    if (0.5 * (b - a).cross(d - a).norm() <= threshold)
      log.error("zero-area faces", "face " + str(tris.source[t]) + " has zero area (vertices " + str(c[0]) + ", " +
                                       str(c[1]) + ", " + str(c[2]) + " are collinear or coincide); remove the face");
  }
}

// True for the first triangle of each input face (a polygon's triangles are consecutive), so
// counting those counts input faces.
bool first_of_source(const std::vector<int>& source, std::size_t t) { return t == 0 || source[t] != source[t - 1]; }

// Manifold edges and vertices, orientation and connectivity of the compact triangles F.
void check_surface(ValidatedMesh& out, const std::vector<int>& source, FindingLog& log) {
  const Eigen::MatrixXi& F = out.F;
  const int nV = static_cast<int>(out.V.rows());
  const std::vector<int>& soupIndex = out.input_vertex;
  auto edgeName = [&](int h) {
    const int a = soupIndex[halfedge_tail(F, h)], b = soupIndex[halfedge_head(F, h)];
    return "edge (" + str(std::min(a, b)) + ", " + str(std::max(a, b)) + ")";
  };
  const EdgeGroups groups = group_halfedges_by_edge(F, nV);

  std::vector<char> onBadEdge(static_cast<std::size_t>(nV), 0);
  for (int g = 0; g < groups.size(); ++g) {
    if (groups.count(g) <= 2) continue;
    std::vector<int> faces;
    for (int i = 0; i < groups.count(g); ++i) faces.push_back(source[groups.halfedge(g, i) / 3]);
    const int h = groups.halfedge(g, 0);
    onBadEdge[halfedge_tail(F, h)] = onBadEdge[halfedge_head(F, h)] = 1;
    log.error("non-manifold edges", edgeName(h) + " is non-manifold: " + str(groups.count(g)) + " faces share it (faces " +
                                        index_list(faces) + "); remove the extra faces or split the mesh along the edge");
  }

  const std::vector<int> fans = vertex_fan_counts(F, groups, nV);
  for (int v = 0; v < nV; ++v)
    if (fans[v] > 1 && !onBadEdge[v])
      log.error("non-manifold vertices",
                "vertex " + str(soupIndex[v]) + " is non-manifold: its faces form " + str(fans[v]) +
                    " separate fans (a pinched or bow-tie vertex); duplicate the vertex once per fan, "
                    "or remove the faces on one side");

  const FaceOrientation orientation = orient_faces(F, groups);
  for (int h : orientation.conflict_halfedges)
    log.error("non-orientable components",
              "the surface is non-orientable (like a Möbius strip): no consistent orientation exists across " +
                  edgeName(h) + " near face " + str(source[h / 3]) + "; the pipeline needs an orientable surface");
  std::vector<int> flipped;
  for (std::size_t t = 0; t < source.size(); ++t)
    if (orientation.flip[t] && first_of_source(source, t)) flipped.push_back(source[t]);
  if (!flipped.empty()) {
    const int n = static_cast<int>(flipped.size());
    log.warning("re-oriented " + str(n) + (n == 1 ? " face" : " faces") + " (" + index_list(flipped) +
                ") to agree with their neighbours");
    for (int t = 0; t < static_cast<int>(F.rows()); ++t)
      if (orientation.flip[t]) std::swap(out.F(t, 1), out.F(t, 2));
  }

  const FaceComponents components = face_components(F, groups);
  if (components.sizes.size() > 1) {
    std::vector<int> sizes(components.sizes.size(), 0);
    for (std::size_t t = 0; t < source.size(); ++t)
      if (first_of_source(source, t)) ++sizes[components.component[t]];
    std::sort(sizes.rbegin(), sizes.rend());
    log.error("component errors", "the mesh has " + str(static_cast<int>(sizes.size())) + " connected components (sizes " +
                      index_list(sizes) + " faces); keep one, e.g. the largest");
  }
}

}  // namespace

bool ValidatedMesh::ok() const {
  return std::none_of(findings.begin(), findings.end(),
                      [](const Finding& f) { return f.severity == Finding::Severity::Error; });
}

std::string ValidatedMesh::error_summary() const {
  std::string summary;
  for (const Finding& f : findings)
    if (f.severity == Finding::Severity::Error) summary += (summary.empty() ? "invalid mesh: " : "\n  also: ") + f.message;
  return summary;
}

ValidatedMesh validate(const PolygonSoup& soup) {
  ValidatedMesh out;
  {
    FindingLog log(out.findings);
    const int nV = static_cast<int>(soup.V.rows());
    if (nV > 0 && soup.V.cols() != 3) {
      log.error("position errors", "vertex positions have " + str(static_cast<int>(soup.V.cols())) +
                        " coordinates instead of 3; give x y z per vertex");
      return out;
    }
    if (nV == 0 || soup.faces.empty()) {
      log.error("emptiness errors", nV == 0 ? "the mesh has no vertices; give a file with a triangle surface"
                            : "the mesh has no faces (only points); give a file with a triangle surface");
      return out;
    }

    const std::vector<char> usable = check_face_indices(soup, log);
    std::vector<char> referenced(static_cast<std::size_t>(nV), 0);
    for (std::size_t f = 0; f < soup.faces.size(); ++f)
      if (usable[f])
        for (int v : soup.faces[f]) referenced[v] = 1;
    const std::vector<char> finite = check_finite(soup, referenced, log);
    const double diagonal = bbox_diagonal(soup.V, referenced, finite);

    std::vector<int> weld(static_cast<std::size_t>(nV));
    for (int v = 0; v < nV; ++v) weld[v] = v;
    if (soup.from_stl) {
      weld = weld_coincident_vertices(soup.V, kWeldFactor * diagonal);
      int welded = 0;
      for (int v = 0; v < nV; ++v)
        if (weld[v] != v && referenced[v]) {
          ++welded;
          referenced[weld[v]] = 1;
        }
      if (welded > 0)
        log.warning("welded " + str(welded) + " coincident vertices (STL stores every triangle's corners separately)");
    }

    const Triangles tris = triangulate_faces(soup, usable, weld, finite, log);
    check_zero_area(soup.V, tris, finite, diagonal, log);

    // Keep the vertices the usable faces reference (after welding), in input order.
    std::vector<int> compact(static_cast<std::size_t>(nV), -1), dropped;
    for (int v = 0; v < nV; ++v) {
      if (weld[v] != v) continue;
      if (!referenced[v]) {
        dropped.push_back(v);
        continue;
      }
      compact[v] = static_cast<int>(out.input_vertex.size());
      out.input_vertex.push_back(v);
    }
    if (!dropped.empty())
      log.warning("dropped " + str(static_cast<int>(dropped.size())) + " unreferenced " +
                  (dropped.size() == 1 ? "vertex" : "vertices") + " (" + index_list(dropped) + "): they belong to no face");
    out.V.resize(static_cast<Eigen::Index>(out.input_vertex.size()), 3);
    for (std::size_t i = 0; i < out.input_vertex.size(); ++i) out.V.row(static_cast<Eigen::Index>(i)) = soup.V.row(out.input_vertex[i]);
    out.F.resize(static_cast<Eigen::Index>(tris.corners.size()), 3);
    for (std::size_t t = 0; t < tris.corners.size(); ++t)
      for (int k = 0; k < 3; ++k) out.F(static_cast<Eigen::Index>(t), k) = compact[tris.corners[t][k]];

    check_surface(out, tris.source, log);
  }
  return out;
}

ValidatedMesh require_valid(const PolygonSoup& soup) {
  ValidatedMesh mesh = validate(soup);
  if (!mesh.ok()) throw InputError(mesh.error_summary());
  return mesh;
}

}  // namespace rq
