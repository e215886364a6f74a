// Procedural surfaces for the seamless-stage tests (header-only: the test build globs *_test.cpp).
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "ricciquad/mesh/generators.h"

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

}  // namespace rq::test
