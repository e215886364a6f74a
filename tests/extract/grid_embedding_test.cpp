// Tests of embed_grid: the evenly spaced grid exactly, a valid Coons blend kept, convex quads
// where the Coons blend folds, bad borders refused.
#include "ricciquad/extract/grid_embedding.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ricciquad/core/error.h"

namespace rq {
namespace {

std::vector<double> even(int n, double length) {
  std::vector<double> v;
  for (int k = 0; k <= n; ++k) v.push_back(length * k / n);
  return v;
}

/// Points 0 = t_0 < … < t_n = length crowded toward one end by the power `p`.
std::vector<double> crowded(int n, double length, double p) {
  std::vector<double> v;
  for (int k = 0; k <= n; ++k) v.push_back(length * std::pow(double(k) / n, p));
  return v;
}

double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }

/// Smallest corner cross product (normalised) over the grid's quads: > 0 when all are convex.
double smallest_corner(const Eigen::MatrixX2d& p, int a, int b) {
  double worst = INFINITY;
  for (int j = 0; j < b; ++j)
    for (int i = 0; i < a; ++i) {
      const Eigen::Vector2d q[4] = {p.row(j * (a + 1) + i), p.row(j * (a + 1) + i + 1), p.row((j + 1) * (a + 1) + i + 1),
                                    p.row((j + 1) * (a + 1) + i)};
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector2d u = q[(k + 1) % 4] - q[k], v = q[(k + 3) % 4] - q[k];
        worst = std::min(worst, cross(u, v) / (u.norm() * v.norm()));
      }
    }
  return worst;
}

TEST(EmbedGrid, EvenBorderGivesTheEvenGrid) {
  const GridBorder border{3.0, 1.5, even(6, 3.0), even(6, 3.0), even(4, 1.5), even(4, 1.5)};
  const Eigen::MatrixX2d p = embed_grid(border);
  ASSERT_EQ(p.rows(), 7 * 5);
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 6; ++i) {
      EXPECT_NEAR(p(j * 7 + i, 0), 0.5 * i, 1e-13);
      EXPECT_NEAR(p(j * 7 + i, 1), 0.375 * j, 1e-13);
    }
}

TEST(EmbedGrid, BordersParametrizedAtOppositeRatesGiveConvexQuads) {
  // Bottom crowded left, top crowded right, left crowded low, right crowded high: the Coons
  // blend x = (1−η)·bottom(ξ) + η·top(ξ), y = (1−ξ)·left(η) + ξ·right(η) has Jacobian
  // x_ξ y_η − (top − bottom)(right − left), negative in the middle here.
  const int a = 12, b = 10;
  const GridBorder border{1.0, 1.0, crowded(a, 1, 3), crowded(a, 1, 1.0 / 3), crowded(b, 1, 3), crowded(b, 1, 1.0 / 3)};
  const Eigen::MatrixX2d p = embed_grid(border);
  EXPECT_GT(smallest_corner(p, a, b), 0);
  // The Coons grid of the same border folds (the case the embedding replaces).
  Eigen::MatrixX2d coons(p.rows(), 2);
  for (int j = 0; j <= b; ++j)
    for (int i = 0; i <= a; ++i) {
      const double xi = double(i) / a, eta = double(j) / b;
      coons.row(j * (a + 1) + i) << (1 - eta) * border.bottom_x[i] + eta * border.top_x[i],
          (1 - xi) * border.left_y[j] + xi * border.right_y[j];
    }
  EXPECT_LT(smallest_corner(coons, a, b), 0);
}

TEST(EmbedGrid, AValidCoonsBlendIsKept) {
  // One pair of sides evenly spaced, the other crowded alike on both sides: the blend is convex
  // and carries the crowding straight across (x of column i is the bottom's, y of row j the left's).
  const int a = 5, b = 4;
  const GridBorder border{2.0, 1.0, even(a, 2), even(a, 2), crowded(b, 1, 2), crowded(b, 1, 2)};
  const Eigen::MatrixX2d p = embed_grid(border);
  for (int j = 0; j <= b; ++j)
    for (int i = 0; i <= a; ++i) {
      EXPECT_DOUBLE_EQ(p(j * (a + 1) + i, 0), border.bottom_x[i]);
      EXPECT_DOUBLE_EQ(p(j * (a + 1) + i, 1), border.left_y[j]);
    }
}

TEST(EmbedGrid, RandomMonotoneBordersGiveConvexQuads) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> gap(0.01, 1.0);
  auto random_side = [&](int n, double length) {
    std::vector<double> v{0};
    for (int k = 0; k < n; ++k) v.push_back(v.back() + gap(rng));
    for (double& x : v) x *= length / v.back();
    v.back() = length;
    return v;
  };
  for (int trial = 0; trial < 50; ++trial) {
    const int a = 1 + trial % 9, b = 1 + (trial * 7) % 11;
    const double w = 0.5 + gap(rng), h = 0.5 + gap(rng);
    const GridBorder border{w, h, random_side(a, w), random_side(a, w), random_side(b, h), random_side(b, h)};
    EXPECT_GT(smallest_corner(embed_grid(border), a, b), 0) << "trial " << trial;
  }
}

TEST(EmbedGrid, RefusesBordersThatDoNotRiseOrDoNotFit) {
  GridBorder border{1.0, 1.0, even(3, 1), even(3, 1), even(2, 1), even(2, 1)};
  GridBorder backwards = border;
  std::swap(backwards.bottom_x[1], backwards.bottom_x[2]);
  EXPECT_THROW(embed_grid(backwards), InputError);
  GridBorder short_top = border;
  short_top.top_x.back() = 0.9;
  EXPECT_THROW(embed_grid(short_top), InputError);
  GridBorder mismatched = border;
  mismatched.right_y = even(3, 1);
  EXPECT_THROW(embed_grid(mismatched), InputError);
  GridBorder empty = border;
  empty.width = 0;
  EXPECT_THROW(embed_grid(empty), InputError);
}

}  // namespace
}  // namespace rq
