// Procedural surfaces for the seamless-stage tests (header-only: the test build globs *_test.cpp).
#pragma once
#include <algorithm>
#include <map>
#include <utility>
#include <cmath>
#include <vector>

#include "ricciquad/io/read_mesh.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"
#include "ricciquad/mesh/mesh.h"

namespace rq::test {

/// The unit square minus the centred square [0.35, 0.65]² on an n×n grid (n a multiple of 20),
/// with the hole rotated by `twist` radians and the ring in between twisted smoothly, so the
/// Euclidean metric is flat but the hole's edges are `twist` off the axes.
inline TriangleArrays square_annulus(int n, double twist) {
  const TriangleArrays grid = grid_rectangle(n, n, 1.0, 1.0);
  const double lo = 0.35, hi = 0.65;
  std::vector<int> keep_face;
  std::vector<int> new_index(static_cast<std::size_t>(grid.V.rows()), -1);
  for (int f = 0; f < grid.F.rows(); ++f) {
    Eigen::RowVector3d c = Eigen::RowVector3d::Zero();
    for (int k = 0; k < 3; ++k) c += grid.V.row(grid.F(f, k)) / 3.0;
    if (c.x() > lo && c.x() < hi && c.y() > lo && c.y() < hi) continue;
    keep_face.push_back(f);
    for (int k = 0; k < 3; ++k) new_index[static_cast<std::size_t>(grid.F(f, k))] = 0;
  }
  TriangleArrays m;
  int count = 0;
  for (int& i : new_index)
    if (i == 0) i = count++;
  m.V.resize(count, 3);
  for (int v = 0; v < grid.V.rows(); ++v) {
    if (new_index[static_cast<std::size_t>(v)] < 0) continue;
    const double x = grid.V(v, 0) - 0.5, y = grid.V(v, 1) - 0.5;
    const double r = std::max(std::abs(x), std::abs(y));
    const double a = twist * (0.5 - r) / (0.5 - (hi - 0.5));
    m.V.row(new_index[static_cast<std::size_t>(v)]) << 0.5 + std::cos(a) * x - std::sin(a) * y,
        0.5 + std::sin(a) * x + std::cos(a) * y, 0.0;
  }
  m.F.resize(static_cast<int>(keep_face.size()), 3);
  for (std::size_t i = 0; i < keep_face.size(); ++i)
    for (int k = 0; k < 3; ++k) m.F(static_cast<int>(i), k) = new_index[static_cast<std::size_t>(grid.F(keep_face[i], k))];
  return m;
}

/// A triangle-only mesh file as arrays (the shared meshes used here need no repair).
inline TriangleArrays read_triangles(const std::string& path) {
  const PolygonSoup soup = read_mesh(path);
  TriangleArrays m;
  m.V = soup.V;
  m.F.resize(static_cast<int>(soup.faces.size()), 3);
  for (std::size_t f = 0; f < soup.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) m.F(static_cast<int>(f), k) = soup.faces[f].at(static_cast<std::size_t>(k));
  return m;
}

/// `count` vertices of most negative angle defect (the saddles, where valence > 4 cones go),
/// greedily kept at least `spacing` apart in space.
inline std::vector<int> saddle_vertices(const Mesh& mesh, const Eigen::MatrixXd& V, int count, double spacing) {
  const VertexData<double> sums = angle_sums(mesh, corner_angles(mesh, edge_lengths(mesh, V)));
  std::vector<int> order(static_cast<std::size_t>(mesh.nVertices()));
  for (int v = 0; v < mesh.nVertices(); ++v) order[static_cast<std::size_t>(v)] = v;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return sums[a] > sums[b]; });
  std::vector<int> chosen;
  for (const int v : order) {
    bool far = true;
    for (const int c : chosen) far = far && (V.row(v) - V.row(c)).norm() >= spacing;
    if (far) chosen.push_back(v);
    if (static_cast<int>(chosen.size()) == count) break;
  }
  return chosen;
}

/// 1-to-4 midpoint subdivision (the same polyhedral surface with 4× the triangles).
inline TriangleArrays midpoint_subdivision(const TriangleArrays& in) {
  std::map<std::pair<int, int>, int> midpoint;
  std::vector<Eigen::RowVector3d> points;
  for (int v = 0; v < in.V.rows(); ++v) points.push_back(in.V.row(v));
  auto mid = [&](int a, int b) {
    const std::pair<int, int> key(std::min(a, b), std::max(a, b));
    const auto it = midpoint.find(key);
    if (it != midpoint.end()) return it->second;
    points.push_back(0.5 * (in.V.row(a) + in.V.row(b)));
    return midpoint[key] = static_cast<int>(points.size()) - 1;
  };
  TriangleArrays out;
  out.F.resize(4 * in.F.rows(), 3);
  for (int f = 0; f < in.F.rows(); ++f) {
    const int a = in.F(f, 0), b = in.F(f, 1), c = in.F(f, 2);
    const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
    out.F.row(4 * f) << a, ab, ca;
    out.F.row(4 * f + 1) << ab, b, bc;
    out.F.row(4 * f + 2) << ca, bc, c;
    out.F.row(4 * f + 3) << ab, bc, ca;
  }
  out.V.resize(static_cast<int>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i) out.V.row(static_cast<int>(i)) = points[i];
  return out;
}

/// Splits every triangle around vertex `v` at its centroid (1-to-3), doubling v's degree, so a
/// cone of large angle at v has room for its corners (each corner angle is below π).
inline TriangleArrays star_refinement(const TriangleArrays& in, int v) {
  TriangleArrays out;
  std::vector<Eigen::Vector3i> faces;
  std::vector<Eigen::RowVector3d> points;
  for (int i = 0; i < in.V.rows(); ++i) points.push_back(in.V.row(i));
  for (int f = 0; f < in.F.rows(); ++f) {
    const int a = in.F(f, 0), b = in.F(f, 1), c = in.F(f, 2);
    if (a != v && b != v && c != v) {
      faces.emplace_back(a, b, c);
      continue;
    }
    points.push_back((in.V.row(a) + in.V.row(b) + in.V.row(c)) / 3.0);
    const int m = static_cast<int>(points.size()) - 1;
    faces.emplace_back(a, b, m);
    faces.emplace_back(b, c, m);
    faces.emplace_back(c, a, m);
  }
  out.V.resize(static_cast<int>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i) out.V.row(static_cast<int>(i)) = points[i];
  out.F.resize(static_cast<int>(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i) out.F.row(static_cast<int>(i)) = faces[i].transpose();
  return out;
}

}  // namespace rq::test
