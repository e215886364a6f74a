// Feature curves: sharp edges by dihedral angle, per-edge flags, splits, and the sectors at a vertex.
#include "ricciquad/mesh/feature_edges.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/disjoint_sets.h"

namespace rq {
namespace {

Eigen::Vector3d face_normal(const Mesh& mesh, const Eigen::MatrixXd& V, Face f) {
  const Eigen::Vector3d a = V.row(mesh.vertex(f, 0).idx), b = V.row(mesh.vertex(f, 1).idx),
                        c = V.row(mesh.vertex(f, 2).idx);
  return (b - a).cross(c - a);
}

/// Angle in radians between two vectors (0 when either is zero).
double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double na = a.norm(), nb = b.norm();
  if (!(na > 0) || !(nb > 0)) return 0;
  return std::acos(std::clamp(a.dot(b) / (na * nb), -1.0, 1.0));
}

std::string pair_text(const std::pair<int, int>& p) {
  return "[" + std::to_string(p.first) + ", " + std::to_string(p.second) + "]";
}

/// Edge index of every undirected vertex pair of `mesh`.
std::map<std::pair<int, int>, int> edge_index(const Mesh& mesh) {
  std::map<std::pair<int, int>, int> index;
  for (int e = 0; e < mesh.nEdges(); ++e) {
    const Halfedge h = mesh.halfedge(Edge{e});
    const int a = mesh.tail(h).idx, b = mesh.head(h).idx;
    index.emplace(std::minmax(a, b), e);
  }
  return index;
}

}  // namespace

FeatureCurves make_feature_curves(std::vector<std::pair<int, int>> pairs) {
  for (auto& p : pairs) {
    if (p.first < 0 || p.second < 0 || p.first == p.second)
      throw InputError("features: " + pair_text(p) + " is not an edge (two different vertex indices ≥ 0)");
    if (p.first > p.second) std::swap(p.first, p.second);
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return {std::move(pairs)};
}

double dihedral_angle(const Mesh& mesh, const Eigen::MatrixXd& V, Edge e) {
  if (mesh.isBoundary(e)) return 0;
  const Halfedge h = mesh.halfedge(e);
  return angle_between(face_normal(mesh, V, mesh.face(h)), face_normal(mesh, V, mesh.face(mesh.twin(h))));
}

FeatureCurves sharp_edges(const Mesh& mesh, const Eigen::MatrixXd& V, double dihedral_threshold) {
  std::vector<std::pair<int, int>> pairs;
  for (int e = 0; e < mesh.nEdges(); ++e) {
    const Halfedge h = mesh.halfedge(Edge{e});
    if (dihedral_angle(mesh, V, Edge{e}) > dihedral_threshold) pairs.emplace_back(mesh.tail(h).idx, mesh.head(h).idx);
  }
  return make_feature_curves(std::move(pairs));
}

EdgeData<char> feature_edge_flags(const Mesh& mesh, const FeatureCurves& features) {
  EdgeData<char> flags(static_cast<std::size_t>(mesh.nEdges()), 0);
  if (features.empty()) return flags;
  const auto index = edge_index(mesh);
  for (const auto& p : features.edges) {
    const auto it = index.find(p);
    if (it == index.end())
      throw InputError("features: " + pair_text(p) + " is not an edge of the mesh; list features as pairs of "
                       "vertices joined by an edge, in order along each curve");
    if (!mesh.isBoundary(Edge{it->second})) flags[it->second] = 1;
  }
  return flags;
}

FeatureCurves merge_feature_curves(const FeatureCurves& a, const FeatureCurves& b) {
  std::vector<std::pair<int, int>> pairs = a.edges;
  pairs.insert(pairs.end(), b.edges.begin(), b.edges.end());
  return make_feature_curves(std::move(pairs));
}

FeatureCurves carry_features_through_splits(const FeatureCurves& features, const Mesh& mesh, const Eigen::MatrixXd& V) {
  if (features.empty()) return features;
  const auto index = edge_index(mesh);
  std::map<std::array<double, 3>, int> at;   // vertex by exact position: a midpoint split is found by its point
  for (int v = 0; v < static_cast<int>(V.rows()); ++v) at.emplace(std::array<double, 3>{V(v, 0), V(v, 1), V(v, 2)}, v);
  std::vector<std::pair<int, int>> out;
  std::vector<std::pair<int, int>> todo(features.edges.rbegin(), features.edges.rend());
  while (!todo.empty()) {
    const auto [a, b] = todo.back();
    todo.pop_back();
    if (index.count(std::minmax(a, b))) {
      out.emplace_back(a, b);
      continue;
    }
    const Eigen::RowVector3d mid = 0.5 * (V.row(a) + V.row(b));
    const auto found = at.find({mid[0], mid[1], mid[2]});
    const int split = found == at.end() ? -1 : found->second;
    if (split < 0 || split == a || split == b)
      throw std::logic_error("internal error: feature edge " + pair_text({a, b}) +
                             " is neither an edge of the mesh nor split at its midpoint (a stage flipped it)");
    todo.emplace_back(split, b);
    todo.emplace_back(a, split);
  }
  return make_feature_curves(std::move(out));
}

std::vector<Sector> feature_sectors(const Mesh& mesh, const EdgeData<char>& feature, Vertex v) {
  const std::vector<Halfedge> out = mesh.outgoingHalfedges(v);
  const auto is_wall = [&](Halfedge h) { return feature[mesh.edge(h)] != 0 || mesh.isBoundary(mesh.edge(h)); };
  std::size_t first = out.size();
  for (std::size_t i = 0; i < out.size() && first == out.size(); ++i)
    if (feature[mesh.edge(out[i])]) first = i;
  if (first == out.size()) return {};
  if (mesh.isBoundary(v)) first = 0;   // the boundary edge starts the fan
  std::vector<Sector> sectors;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const Halfedge h = out[(first + k) % out.size()];
    if (is_wall(h)) sectors.push_back({v.idx, mesh.head(h).idx, {}});
    sectors.back().corners.push_back(mesh.corner(h));
  }
  return sectors;
}

std::vector<int> feature_regions(const Mesh& mesh, const EdgeData<char>& feature) {
  DisjointSets sets(mesh.nFaces());
  for (int e = 0; e < mesh.nEdges(); ++e) {
    if (mesh.isBoundary(Edge{e}) || (!feature.raw().empty() && feature[e])) continue;
    const Halfedge h = mesh.halfedge(Edge{e});
    sets.unite(mesh.face(h).idx, mesh.face(mesh.twin(h)).idx);
  }
  std::vector<int> region(static_cast<std::size_t>(mesh.nFaces()), -1);
  std::map<int, int> index;
  for (int f = 0; f < mesh.nFaces(); ++f)
    region[static_cast<std::size_t>(f)] = index.emplace(sets.find(f), static_cast<int>(index.size())).first->second;
  return region;
}

bool any_feature(const EdgeData<char>& feature) {
  return std::any_of(feature.raw().begin(), feature.raw().end(), [](char c) { return c != 0; });
}

}  // namespace rq
