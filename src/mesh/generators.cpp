// Procedural meshes for analytic tests and benchmarks.
#include "ricciquad/mesh/generators.h"

#include <cmath>
#include <map>
#include <tuple>
#include <vector>

namespace rq {

TriangleArrays grid_rectangle(int nx, int ny, double width, double height) {
  TriangleArrays m;
  m.V.resize((nx + 1) * (ny + 1), 3);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.V.row(j * (nx + 1) + i) << width * i / nx, height * j / ny, 0.0;
  m.F.resize(2 * nx * ny, 3);
  int f = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 1, d = c + 1;
      if ((i + j) % 2 == 0) {
        m.F.row(f++) << a, b, d;
        m.F.row(f++) << a, d, c;
      } else {
        m.F.row(f++) << a, b, c;
        m.F.row(f++) << b, d, c;
      }
    }
  return m;
}

TriangleArrays cube_surface(int n, bool spherical) {
  // Lattice points on the cube surface are keyed by integer coordinates in [0, n]³.
  std::map<std::tuple<int, int, int>, int> index;
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3i> faces;
  auto vertex = [&](int x, int y, int z) {
    const auto key = std::make_tuple(x, y, z);
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    Eigen::Vector3d p(2.0 * x / n - 1, 2.0 * y / n - 1, 2.0 * z / n - 1);
    if (spherical) p.normalize();
    points.push_back(p);
    return index[key] = static_cast<int>(points.size()) - 1;
  };
  // Each side: a fixed axis at 0 or n, two running axes ordered so the normal points outward.
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          auto at = [&](int s, int t) {
            int c[3];
            c[axis] = side * n;
            c[a1] = side ? s : t;
            c[a2] = side ? t : s;
            return vertex(c[0], c[1], c[2]);
          };
          const int p00 = at(i, j), p10 = at(i + 1, j), p01 = at(i, j + 1), p11 = at(i + 1, j + 1);
          faces.emplace_back(p00, p10, p11);
          faces.emplace_back(p00, p11, p01);
        }
    }
  TriangleArrays m;
  m.V.resize(static_cast<int>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i) m.V.row(static_cast<int>(i)) = points[i].transpose();
  m.F.resize(static_cast<int>(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i) m.F.row(static_cast<int>(i)) = faces[i].transpose();
  return m;
}

TriangleArrays torus(int n_major, int n_minor, double R, double r) {
  TriangleArrays m;
  m.V.resize(n_major * n_minor, 3);
  for (int i = 0; i < n_major; ++i)
    for (int j = 0; j < n_minor; ++j) {
      const double a = 2 * M_PI * i / n_major, b = 2 * M_PI * j / n_minor;
      m.V.row(i * n_minor + j) << (R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a),
          r * std::sin(b);
    }
  m.F.resize(2 * n_major * n_minor, 3);
  int f = 0;
  for (int i = 0; i < n_major; ++i)
    for (int j = 0; j < n_minor; ++j) {
      const int a = i * n_minor + j, b = ((i + 1) % n_major) * n_minor + j;
      const int c = i * n_minor + (j + 1) % n_minor, d = ((i + 1) % n_major) * n_minor + (j + 1) % n_minor;
      m.F.row(f++) << a, b, d;
      m.F.row(f++) << a, d, c;
    }
  return m;
}

}  // namespace rq
