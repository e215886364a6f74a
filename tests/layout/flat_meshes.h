// Flat cone metrics for the layout tests, built from per-face planar embeddings.
#pragma once
#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "ricciquad/mesh/mesh.h"

namespace rq::test {

/// A mesh whose metric is given by planar coordinates per face corner (#F×3 points).
struct FlatMesh {
  Mesh mesh;
  EdgeData<double> lengths;
};

/// Edge lengths read from each face's own planar corner positions (consistent across edges).
inline FlatMesh flat_mesh(int n_vertices, const Eigen::MatrixXi& F, const std::vector<Eigen::Vector2d>& corner_xy) {
  FlatMesh m{Mesh(n_vertices, F), {}};
  m.lengths = EdgeData<double>(static_cast<std::size_t>(m.mesh.nEdges()), 0.0);
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      m.lengths[m.mesh.edge(Halfedge{3 * f + k})] = (corner_xy[3 * f + (k + 1) % 3] - corner_xy[3 * f + k]).norm();
  return m;
}

/// Flat torus: an nx×ny lattice with steps a (along x) and b (along y), sheared by `shear`,
/// opposite sides identified (wrap-around indices), two triangles per cell.
inline FlatMesh flat_torus(int nx, int ny, double a, double b, double shear) {
  Eigen::MatrixXi F(2 * nx * ny, 3);
  std::vector<Eigen::Vector2d> xy;
  auto id = [&](int i, int j) { return (i % nx) + nx * (j % ny); };
  auto point = [&](int i, int j) { return Eigen::Vector2d(a * i + shear * j, b * j); };
  int f = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      F.row(f++) << id(i, j), id(i + 1, j), id(i + 1, j + 1);
      F.row(f++) << id(i, j), id(i + 1, j + 1), id(i, j + 1);
      const int offsets[6][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
      for (const auto& d : offsets) xy.push_back(point(i + d[0], j + d[1]));
    }
  return flat_mesh(nx * ny, F, xy);
}

/// A planar polar fan with the wedge beyond `cone_angle` removed and its sides glued: vertex 0
/// is an interior cone of angle `cone_angle`, rings 1..rings of m vertices each; flat elsewhere.
inline FlatMesh cone_fan(int m, int rings, double cone_angle) {
  const double step = cone_angle / m;
  auto id = [&](int ring, int ray) { return ring == 0 ? 0 : 1 + (ring - 1) * m + ray % m; };
  auto point = [&](int ring, int ray) {
    return Eigen::Vector2d(ring * std::cos(ray * step), ring * std::sin(ray * step));
  };
  std::vector<Eigen::Vector3i> faces;
  std::vector<Eigen::Vector2d> xy;
  auto add = [&](int r0, int j0, int r1, int j1, int r2, int j2) {
    faces.emplace_back(id(r0, j0), id(r1, j1), id(r2, j2));
    xy.push_back(point(r0, j0));
    xy.push_back(point(r1, j1));
    xy.push_back(point(r2, j2));
  };
  for (int j = 0; j < m; ++j) {
    add(0, 0, 1, j, 1, j + 1);
    for (int r = 1; r < rings; ++r) {
      add(r, j, r + 1, j, r + 1, j + 1);
      add(r, j, r + 1, j + 1, r, j + 1);
    }
  }
  Eigen::MatrixXi F(static_cast<int>(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i) F.row(static_cast<int>(i)) = faces[i].transpose();
  return flat_mesh(1 + rings * m, F, xy);
}

}  // namespace rq::test
