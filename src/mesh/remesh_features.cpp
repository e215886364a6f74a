// Feature edges and vertex kinds of the remesher's input, and projection onto the input.
#include "remesh_features.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ricciquad/mesh/feature_edges.h"

namespace rq::remesh {
namespace {

/// Angle in radians between two vectors (0 when either is zero).
double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const double na = a.norm(), nb = b.norm();
  if (!(na > 0) || !(nb > 0)) return 0;
  return std::acos(std::clamp(a.dot(b) / (na * nb), -1.0, 1.0));
}

}  // namespace

InputFeatures mark_features(RemeshMesh& mesh, const Mesh& input, const Eigen::MatrixXd& V, double sharp_angle,
                            const std::vector<int>& kept) {
  InputFeatures out;
  for (int v = 0; v < input.nVertices(); ++v) mesh.boundary[v] = input.isBoundary(Vertex{v});
  for (int e = 0; e < input.nEdges(); ++e) {
    const Halfedge h = input.halfedge(Edge{e});
    const bool boundary = input.isBoundary(Edge{e});
    const bool sharp = !boundary && dihedral_angle(input, V, Edge{e}) > sharp_angle;
    if (!boundary && !sharp) continue;
    out.edges.emplace_back(input.tail(h).idx, input.head(h).idx);
    mesh.set_feature(input.tail(h).idx, input.head(h).idx);
    out.sharp_edges += sharp ? 1 : 0;
  }
  for (int v = 0; v < input.nVertices(); ++v) {
    const std::vector<int> along = mesh.feature_neighbours(v);
    if (along.empty()) continue;
    const Eigen::Vector3d p = mesh.position[v];
    const bool straight = along.size() == 2 &&
                          angle_between(p - mesh.position[along[0]], mesh.position[along[1]] - p) <= sharp_angle;
    mesh.kind[v] = straight ? VertexKind::Feature : VertexKind::Fixed;
  }
  for (int v : kept) mesh.kind[v] = VertexKind::Fixed;
  for (int v = 0; v < input.nVertices(); ++v) out.fixed_vertices += mesh.kind[v] == VertexKind::Fixed ? 1 : 0;
  return out;
}

namespace {

/// The feature edges as degenerate triangles (a, b, b) for a TriangleTree.
Eigen::MatrixXi segment_triangles(const std::vector<std::pair<int, int>>& features) {
  Eigen::MatrixXi T(static_cast<Eigen::Index>(features.size()), 3);
  for (std::size_t i = 0; i < features.size(); ++i)
    T.row(static_cast<Eigen::Index>(i)) << features[i].first, features[i].second, features[i].second;
  return T;
}

}  // namespace

SurfaceProjector::SurfaceProjector(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                   const std::vector<std::pair<int, int>>& features)
    : surface_(V, F) {
  if (!features.empty()) features_.emplace(V, segment_triangles(features));
}

Eigen::Vector3d SurfaceProjector::project(VertexKind kind, const Eigen::Vector3d& p) const {
  switch (kind) {
    case VertexKind::Free: return surface_.closest_point(p).point;
    case VertexKind::Feature:
      if (!features_) throw std::logic_error("internal error: remesh: a feature vertex on a mesh without feature edges");
      return features_->closest_point(p).point;
    case VertexKind::Fixed: break;
  }
  return p;
}

}  // namespace rq::remesh
