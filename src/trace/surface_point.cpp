// Surface points: construction, barycentric coordinates and evaluation.
#include "ricciquad/trace/surface_point.h"

namespace rq {

SurfacePoint vertex_point(int v) {
  SurfacePoint p;
  p.vertex = v;
  p.corners = Eigen::Vector3i::Constant(v);
  p.bary = Eigen::Vector3d(1, 0, 0);
  return p;
}

SurfacePoint face_point(int f, const Eigen::Vector3i& corners, const Eigen::Vector3d& bary) {
  SurfacePoint p;
  p.face = f;
  p.corners = corners;
  p.bary = bary;
  return p;
}

Eigen::Vector3i face_vertex_indices(const Mesh& mesh, int f) {
  return {mesh.vertex(Face{f}, 0).idx, mesh.vertex(Face{f}, 1).idx, mesh.vertex(Face{f}, 2).idx};
}

Eigen::Vector3d barycentric(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                            const Eigen::Vector2d& p) {
  auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double area = cross(b - a, c - a);
  return Eigen::Vector3d(cross(b - p, c - p), cross(c - p, a - p), cross(a - p, b - p)) / area;
}

Eigen::Vector3d surface_position(const SurfacePoint& point, const Eigen::MatrixXd& V) {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k)
    if (point.bary[k] != 0) x += point.bary[k] * V.row(point.corners[k]).transpose();
  return x;
}

bool on_mesh_boundary(const Mesh& mesh, const SurfacePoint& point) {
  if (point.vertex >= 0) return mesh.isBoundary(Vertex{point.vertex});
  for (int i = 0; i < 3; ++i) {   // corner i of the face is vertex i of its halfedge 3f + i
    if (point.bary[i] == 1 && mesh.isBoundary(mesh.vertex(Face{point.face}, i))) return true;
    if (point.bary[i] == 0 && mesh.isBoundary(mesh.edge(Halfedge{3 * point.face + (i + 1) % 3}))) return true;
  }
  return false;
}

}  // namespace rq
