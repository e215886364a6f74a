// A patch's integer grid in its rectangle: the Coons blend, or the Tutte embedding where it folds.
#include "ricciquad/extract/grid_embedding.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <stdexcept>
#include <string>

#include "ricciquad/core/error.h"

namespace rq {
namespace {

/// Throws InputError unless `values` rises strictly from 0 to `length` (both up to round-off) in
/// `count` points.
void require_side(const std::vector<double>& values, std::size_t count, double length, const char* side) {
  const double tolerance = 1e-12 * length;
  bool ok = values.size() == count && std::abs(values.front()) <= tolerance &&
            std::abs(values.back() - length) <= tolerance;
  for (std::size_t k = 1; ok && k < values.size(); ++k) ok = values[k] > values[k - 1];
  if (!ok)
    throw InputError(std::string("extract: the ") + side + " side of a patch grid must rise strictly from 0 to " +
                     std::to_string(length) + " in " + std::to_string(count) + " points");
}

double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }

/// Whether every quad of the (a+1)×(b+1) row-major grid p turns left at all four corners.
bool all_quads_convex(const Eigen::MatrixX2d& p, int a, int b) {
  auto index = [&](int i, int j) { return j * (a + 1) + i; };
  for (int j = 0; j < b; ++j)
    for (int i = 0; i < a; ++i) {
      const Eigen::Vector2d q[4] = {p.row(index(i, j)), p.row(index(i + 1, j)), p.row(index(i + 1, j + 1)),
                                    p.row(index(i, j + 1))};
      for (int k = 0; k < 4; ++k)
        if (!(cross(q[(k + 1) % 4] - q[k], q[(k + 3) % 4] - q[k]) > 0)) return false;
    }
  return true;
}

/// The transfinite (Coons) blend of the border: x between the bottom and top points of the
/// column, y between the left and right points of the row.
void coons_interior(const GridBorder& border, int a, int b, Eigen::MatrixX2d& p) {
  for (int j = 1; j < b; ++j)
    for (int i = 1; i < a; ++i) {
      const double xi = double(i) / a, eta = double(j) / b;
      p.row(j * (a + 1) + i) << (1 - eta) * border.bottom_x[static_cast<std::size_t>(i)] +
                                    eta * border.top_x[static_cast<std::size_t>(i)],
          (1 - xi) * border.left_y[static_cast<std::size_t>(j)] + xi * border.right_y[static_cast<std::size_t>(j)];
    }
}

/// The Tutte embedding of the interior: the weighted graph Laplacian restricted to the interior
/// points (symmetric positive definite), the border as right-hand side.
void tutte_interior(const GridBorder& border, int a, int b, Eigen::MatrixX2d& p) {
  auto index = [&](int i, int j) { return j * (a + 1) + i; };
  const double wx = std::pow(a / border.width, 2), wy = std::pow(b / border.height, 2);
  auto unknown = [&](int i, int j) { return (j - 1) * (a - 1) + (i - 1); };
  const int n = (a - 1) * (b - 1);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(5 * n));
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(n, 2);
  for (int j = 1; j < b; ++j)
    for (int i = 1; i < a; ++i) {
      const int row = unknown(i, j);
      entries.emplace_back(row, row, 2 * wx + 2 * wy);
      const int di[] = {-1, 1, 0, 0}, dj[] = {0, 0, -1, 1};
      for (int k = 0; k < 4; ++k) {
        const int ni = i + di[k], nj = j + dj[k];
        const double w = k < 2 ? wx : wy;
        if (ni > 0 && ni < a && nj > 0 && nj < b) entries.emplace_back(row, unknown(ni, nj), -w);
        else rhs.row(row) += w * p.row(index(ni, nj));
      }
    }
  Eigen::SparseMatrix<double> laplacian(n, n);
  laplacian.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(laplacian);
  if (solver.info() != Eigen::Success)
    throw std::logic_error("internal error: extract: the grid Laplacian of a patch did not factorize");
  const Eigen::MatrixX2d interior = solver.solve(rhs);
  for (int j = 1; j < b; ++j)
    for (int i = 1; i < a; ++i) p.row(index(i, j)) = interior.row(unknown(i, j));
}

}  // namespace

Eigen::MatrixX2d embed_grid(const GridBorder& border) {
  if (border.bottom_x.size() < 2 || border.left_y.size() < 2 || !(border.width > 0) || !(border.height > 0))
    throw InputError("extract: a patch grid needs at least one quad and a rectangle of positive size");
  const int a = static_cast<int>(border.bottom_x.size()) - 1, b = static_cast<int>(border.left_y.size()) - 1;
  require_side(border.bottom_x, a + 1, border.width, "bottom");
  require_side(border.top_x, a + 1, border.width, "top");
  require_side(border.left_y, b + 1, border.height, "left");
  require_side(border.right_y, b + 1, border.height, "right");
  auto index = [&](int i, int j) { return j * (a + 1) + i; };
  Eigen::MatrixX2d p(static_cast<Eigen::Index>((a + 1) * (b + 1)), 2);
  for (int i = 0; i <= a; ++i) {
    p.row(index(i, 0)) << border.bottom_x[static_cast<std::size_t>(i)], 0;
    p.row(index(i, b)) << border.top_x[static_cast<std::size_t>(i)], border.height;
  }
  for (int j = 0; j <= b; ++j) {
    p.row(index(0, j)) << 0, border.left_y[static_cast<std::size_t>(j)];
    p.row(index(a, j)) << border.width, border.right_y[static_cast<std::size_t>(j)];
  }
  p.row(index(0, 0)) << 0, 0;   // the corners exactly, whatever the round-off of the sides
  p.row(index(a, 0)) << border.width, 0;
  p.row(index(0, b)) << 0, border.height;
  p.row(index(a, b)) << border.width, border.height;
  if (a < 2 || b < 2) return p;   // no interior point: the quads between monotone sides are convex
  coons_interior(border, a, b, p);
  if (all_quads_convex(p, a, b)) return p;
  tutte_interior(border, a, b, p);
  if (!all_quads_convex(p, a, b))
    throw std::logic_error("internal error: extract: the Tutte embedding of a patch grid has a quad that is not convex");
  return p;
}

}  // namespace rq
