// Automatic boundary corners: boundary angles that round to k·π/2 with k ≠ 2 (docs/design.md §4).
#include <cmath>

#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {

namespace {

constexpr double kQuarter = M_PI / 2, kTolerance = M_PI / 8;

/// Interior angle of every vertex (the boundary angle at boundary vertices) in V.
VertexData<double> vertex_angles(const Mesh& mesh, const Eigen::MatrixXd& V) {
  return angle_sums(mesh, corner_angles(mesh, edge_lengths(mesh, V)));
}

}  // namespace

std::vector<int> boundary_features(const Mesh& mesh, const Eigen::MatrixXd& V, const VertexData<int>& valence) {
  const VertexData<double> theta = vertex_angles(mesh, V);
  std::vector<int> features;
  for (int v = 0; v < mesh.nVertices(); ++v)
    if (mesh.isBoundary(Vertex{v}) && std::fabs(theta[v] - valence[v] * kQuarter) > kTolerance) features.push_back(v);
  return features;
}

std::vector<Cone> auto_corners(const Mesh& mesh, const Eigen::MatrixXd& V) {
  const VertexData<double> theta = vertex_angles(mesh, V);
  std::vector<Cone> corners;
  for (int v = 0; v < mesh.nVertices(); ++v) {
    if (!mesh.isBoundary(Vertex{v})) continue;
    const double k = std::round(theta[v] / kQuarter);
    if (k < 1 || k == 2 || std::fabs(theta[v] - k * kQuarter) > kTolerance) continue;
    Cone c;
    c.vertex = v;
    c.valence = static_cast<int>(k);
    c.boundary = true;
    c.position = V.row(v).transpose();
    corners.push_back(c);
  }
  return corners;
}

}  // namespace rq
