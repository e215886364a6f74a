#include "ricciquad/metrics/triangle_tree.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/metrics/point_triangle_distance.h"

namespace rq {
namespace {

double brute_force_squared_distance(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    const Eigen::Vector3d q = closest_point_on_triangle(p, V.row(F(t, 0)), V.row(F(t, 1)), V.row(F(t, 2)));
    best = std::min(best, (q - p).squaredNorm());
  }
  return best;
}

TEST(TriangleTree, MatchesBruteForceOnARandomSoup) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n : {1, 3, 4, 5, 17, 300}) {
    Eigen::MatrixXd V = Eigen::MatrixXd::NullaryExpr(3 * n, 3, [&]() { return u(rng); });
    Eigen::MatrixXi F(n, 3);
    for (int t = 0; t < n; ++t) F.row(t) << 3 * t, 3 * t + 1, 3 * t + 2;
    const TriangleTree tree(V, F);
    for (int s = 0; s < 300; ++s) {
      const Eigen::Vector3d p(2 * u(rng), 2 * u(rng), 2 * u(rng));
      const ClosestPoint c = tree.closest_point(p);
      EXPECT_EQ(c.squared_distance, brute_force_squared_distance(V, F, p)) << n;
      ASSERT_GE(c.triangle, 0);
      EXPECT_EQ(c.point, closest_point_on_triangle(p, V.row(F(c.triangle, 0)), V.row(F(c.triangle, 1)),
                                                   V.row(F(c.triangle, 2))));
      // Any hint, good or bad, gives the same distance.
      EXPECT_EQ(tree.closest_point(p, s % n).squared_distance, c.squared_distance);
    }
  }
}

TEST(TriangleTree, MatchesBruteForceOnASphere) {
  const TriangleArrays sphere = cube_surface(10, true);
  const TriangleTree tree(sphere.V, sphere.F);
  std::mt19937 rng(9);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int s = 0; s < 500; ++s) {
    const Eigen::Vector3d p = Eigen::Vector3d(g(rng), g(rng), g(rng)) * 1.5;
    EXPECT_EQ(tree.closest_point(p).squared_distance, brute_force_squared_distance(sphere.V, sphere.F, p));
  }
  // A vertex of the mesh is at distance 0.
  EXPECT_EQ(tree.closest_point(sphere.V.row(17).transpose()).squared_distance, 0.0);
}

TEST(TriangleTree, GoodEnoughStopsAtAPointWithinTheBound) {
  const TriangleArrays sphere = cube_surface(8, true);
  const TriangleTree tree(sphere.V, sphere.F);
  std::mt19937 rng(4);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int s = 0; s < 300; ++s) {
    const Eigen::Vector3d p = Eigen::Vector3d(g(rng), g(rng), g(rng)) * 1.5;
    const double nearest = tree.closest_point(p).squared_distance;
    for (double bound : {0.5 * nearest, nearest, 2.0 * nearest + 0.01}) {
      const ClosestPoint c = tree.closest_point(p, s % static_cast<int>(sphere.F.rows()), bound);
      EXPECT_EQ(c.squared_distance, (c.point - p).squaredNorm());
      if (bound < nearest) EXPECT_EQ(c.squared_distance, nearest);   // nothing within: the search is exact
      else EXPECT_LE(c.squared_distance, bound);
    }
  }
}

TEST(TriangleTree, EmptyMeshThrows) {
  EXPECT_THROW(TriangleTree(Eigen::MatrixXd(0, 3), Eigen::MatrixXi(0, 3)), InputError);
}

}  // namespace
}  // namespace rq
