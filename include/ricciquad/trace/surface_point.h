// A point on a triangle mesh: a vertex or a face with barycentric coordinates (docs/design.md §3,
// after geometry-central's SurfacePoint); edge points are face points with one zero coordinate.
#pragma once
#include <Eigen/Core>

#include "ricciquad/mesh/mesh.h"

namespace rq {

/// A point of the surface; self-contained (it carries the face's vertex indices), so it can
/// be evaluated on any #V×3 position array of the same mesh.
struct SurfacePoint {
  int vertex = -1;                                  // ≥ 0 when the point is a mesh vertex
  int face = -1;                                    // the containing face otherwise
  Eigen::Vector3i corners = Eigen::Vector3i::Constant(-1);   // vertex indices of `face`
  Eigen::Vector3d bary = Eigen::Vector3d::Zero();   // barycentric coordinates in `face`
};

/// The surface point at vertex v.
SurfacePoint vertex_point(int v);
/// The surface point of face f (vertices a, b, c) with barycentric coordinates bary.
SurfacePoint face_point(int f, const Eigen::Vector3i& corners, const Eigen::Vector3d& bary);
/// Vertex indices of face f in corner order (the `corners` of its face points).
Eigen::Vector3i face_vertex_indices(const Mesh& mesh, int f);
/// Barycentric coordinates of the planar point p in the triangle (a, b, c) (signed areas).
Eigen::Vector3d barycentric(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                            const Eigen::Vector2d& p);
/// Whether the point lies on the mesh's boundary: a boundary vertex, or a face point whose zero
/// barycentric coordinates put it on a boundary edge or at a boundary vertex.
bool on_mesh_boundary(const Mesh& mesh, const SurfacePoint& point);
/// Position of the point on the surface with #V×3 vertex positions V.
Eigen::Vector3d surface_position(const SurfacePoint& point, const Eigen::MatrixXd& V);

}  // namespace rq
