// Resolution of a cone spec on a mesh: positions snapped, corner rule applied, conflicts refused.
#include <algorithm>
#include <cmath>
#include <map>

#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/cones/sector_valences.h"
#include "ricciquad/core/error.h"
#include "ricciquad/mesh/intrinsic_geometry.h"
#include "spec_json.h"

namespace rq {
namespace {

/// Largest distance from a position to its nearest vertex that still counts as "on the surface".
double snap_tolerance(const Mesh& mesh, const Eigen::MatrixXd& V) {
  const double diagonal = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
  const EdgeData<double> lengths = edge_lengths(mesh, V);
  double mean = 0;
  for (double l : lengths.raw()) mean += l;
  if (!lengths.raw().empty()) mean /= static_cast<double>(lengths.size());
  return std::max(0.01 * diagonal, mean);
}

class Resolver {
 public:
  Resolver(const Mesh& mesh, const Eigen::MatrixXd& V) : mesh_(mesh), V_(V), tolerance_(snap_tolerance(mesh, V)) {}

  /// The vertex an entry names; `label` is e.g. "cones[2]".
  int vertex_of(const ConeEntry& e, const std::string& label) const {
    if (e.vertex) {
      if (*e.vertex < 0 || *e.vertex >= mesh_.nVertices())
        throw InputError("cone spec: " + label + ": vertex " + std::to_string(*e.vertex) +
                         " is out of range: the mesh has " + std::to_string(mesh_.nVertices()) +
                         " vertices (indices 0.." + std::to_string(mesh_.nVertices() - 1) + ")");
      return *e.vertex;
    }
    if (!e.position)
      throw InputError("cone spec: " + label + " has neither \"vertex\" nor \"position\": give one of them");
    int best = 0;
    double best_distance = INFINITY;
    for (int v = 0; v < mesh_.nVertices(); ++v) {
      const double d = (V_.row(v).transpose() - *e.position).norm();
      if (d < best_distance) best_distance = d, best = v;
    }
    if (best_distance > tolerance_)
      throw InputError("cone spec: " + label + ": position " + spec_json::format(*e.position) + " is " +
                       spec_json::format(best_distance) + " away from the nearest vertex " + std::to_string(best) +
                       " at " + spec_json::format(Eigen::Vector3d(V_.row(best).transpose())) +
                       " (tolerance " + spec_json::format(tolerance_) +
                       "): move it onto the surface, or give \"vertex\": " + std::to_string(best));
    return best;
  }

  /// Records a singular vertex, refusing a second singularity on the same vertex.
  void add(int vertex, int valence, bool boundary, const std::string& label) {
    const auto [it, inserted] = owner_.emplace(vertex, label);
    if (!inserted)
      throw InputError("cone spec: " + it->second + " and " + label + " are both on vertex " + std::to_string(vertex) +
                       ": keep one of them (or move one to another vertex)");
    Cone c;
    c.vertex = vertex;
    c.valence = valence;
    c.boundary = boundary;
    c.position = V_.row(vertex).transpose();
    cones_.push_back(c);
  }

  /// Per vertex, the valence of the cone or corner added there, 0 where none is.
  VertexData<int> prescribed_valences() const {
    VertexData<int> k(static_cast<std::size_t>(mesh_.nVertices()), 0);
    for (const Cone& c : cones_) k[c.vertex] = c.valence;
    return k;
  }

  ConeSet finish() {
    ConeSet set;
    std::sort(cones_.begin(), cones_.end(), [](const Cone& a, const Cone& b) { return a.vertex < b.vertex; });
    set.valence = VertexData<int>(static_cast<std::size_t>(mesh_.nVertices()), 4);
    for (int v = 0; v < mesh_.nVertices(); ++v)
      if (mesh_.isBoundary(Vertex{v})) set.valence[v] = 2;
    for (const Cone& c : cones_) set.valence[c.vertex] = c.valence;
    set.target_angle = VertexData<double>(static_cast<std::size_t>(mesh_.nVertices()));
    for (int v = 0; v < mesh_.nVertices(); ++v) set.target_angle[v] = set.valence[v] * M_PI / 2;
    set.cones = std::move(cones_);
    return set;
  }

 private:
  const Mesh& mesh_;
  const Eigen::MatrixXd& V_;
  double tolerance_;
  std::map<int, std::string> owner_;
  std::vector<Cone> cones_;
};

/// Whether a feature edge meets vertex v.
bool on_feature(const Mesh& mesh, const EdgeData<char>& feature, int v) {
  if (feature.raw().empty()) return false;
  for (const Halfedge h : mesh.outgoingHalfedges(Vertex{v}))
    if (feature[mesh.edge(h)]) return true;
  return false;
}

}  // namespace

ConeSet resolve_cones(const ConeSpec& spec, const Mesh& mesh, const Eigen::MatrixXd& V, const EdgeData<char>& feature) {
  if (V.rows() != mesh.nVertices() || V.cols() != 3)
    throw InputError("cone spec: positions must be #V×3 with #V = " + std::to_string(mesh.nVertices()) + ", got " +
                     std::to_string(V.rows()) + "×" + std::to_string(V.cols()));
  Resolver resolver(mesh, V);
  for (std::size_t i = 0; i < spec.cones.size(); ++i) {
    const std::string label = "cones[" + std::to_string(i) + "]";
    const int v = resolver.vertex_of(spec.cones[i], label);
    if (mesh.isBoundary(Vertex{v}))
      throw InputError("cone spec: " + label + " (vertex " + std::to_string(v) + ", valence " +
                       std::to_string(spec.cones[i].valence) +
                       ") lies on the boundary: list boundary singularities under \"corners\" instead of \"cones\"");
    resolver.add(v, spec.cones[i].valence, false, label);
  }
  if (spec.corners == ConeSpec::Corners::List) {
    for (std::size_t i = 0; i < spec.corner_list.size(); ++i) {
      const std::string label = "corners[" + std::to_string(i) + "]";
      const int v = resolver.vertex_of(spec.corner_list[i], label);
      if (!mesh.isBoundary(Vertex{v}))
        throw InputError("cone spec: " + label + " (vertex " + std::to_string(v) +
                         ") is not on the boundary: list interior singularities under \"cones\" instead of \"corners\"");
      resolver.add(v, spec.corner_list[i].valence, true, label);
    }
  } else if (spec.corners == ConeSpec::Corners::Auto) {
    for (const Cone& c : auto_corners(mesh, V))
      if (!on_feature(mesh, feature, c.vertex))
        resolver.add(c.vertex, c.valence, true, "automatic corner at vertex " + std::to_string(c.vertex));
  }
  if (feature.raw().empty() || !any_feature(feature)) return resolver.finish();
  // Feature corners: the valence their sectors' rounded angles sum to, where nothing is prescribed.
  const VertexData<int> prescribed = resolver.prescribed_valences();
  for (int v = 0; v < mesh.nVertices(); ++v) {
    if (prescribed[v] > 0) continue;
    const std::vector<Sector> sectors = feature_sectors(mesh, feature, Vertex{v});
    if (sectors.empty()) continue;
    int total = 0;
    for (int k : rounded_sector_valences(mesh, V, sectors)) total += k;
    const bool boundary = mesh.isBoundary(Vertex{v});
    if (total != (boundary ? 2 : 4)) resolver.add(v, total, boundary, "feature corner at vertex " + std::to_string(v));
  }
  const VertexData<int> totals = resolver.prescribed_valences();
  ConeSet set = resolver.finish();
  set.sectors = sector_valences(mesh, V, feature, totals);
  return set;
}

}  // namespace rq
