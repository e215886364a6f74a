// Welding: exact and near duplicates, across cell walls, tolerance respected, NaN untouched.
#include "ricciquad/mesh/weld_vertices.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace rq {
namespace {

Eigen::MatrixXd points(std::initializer_list<std::array<double, 3>> rows) {
  Eigen::MatrixXd V(static_cast<Eigen::Index>(rows.size()), 3);
  int i = 0;
  for (const auto& r : rows) V.row(i++) << r[0], r[1], r[2];
  return V;
}

TEST(WeldVertices, ExactDuplicatesMapToSmallestIndex) {
  const Eigen::MatrixXd V = points({{0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  const std::vector<int> rep = weld_coincident_vertices(V, 0.0);
  EXPECT_EQ(rep, (std::vector<int>{0, 1, 0, 1, 4}));
}

TEST(WeldVertices, NearDuplicatesWithinToleranceOnly) {
  const Eigen::MatrixXd V = points({{0, 0, 0}, {1e-13, 0, 0}, {3e-12, 0, 0}, {1, 1, 1}});
  const std::vector<int> rep = weld_coincident_vertices(V, 1e-12);
  EXPECT_EQ(rep[1], 0);
  EXPECT_EQ(rep[2], 2);
  EXPECT_EQ(rep[3], 3);
}

TEST(WeldVertices, NonFiniteRowsAreNeverWelded) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::MatrixXd V = points({{nan, 0, 0}, {nan, 0, 0}, {0, 0, 0}, {0, 0, 0}});
  EXPECT_EQ(weld_coincident_vertices(V, 1e-9), (std::vector<int>{0, 1, 2, 2}));
}

// Random points each duplicated with a tiny jitter: every pair welds, nothing else does,
// whichever side of a hash-cell wall the copies fall on (compared against brute force).
TEST(WeldVertices, MatchesBruteForceOnJitteredCopies) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1), jitter(-1e-10, 1e-10);
  const int n = 400;
  Eigen::MatrixXd V(2 * n, 3);
  for (int i = 0; i < n; ++i) {
    V.row(i) << unit(rng), unit(rng), unit(rng);
    V.row(n + i) = V.row(i) + Eigen::RowVector3d(jitter(rng), jitter(rng), jitter(rng));
  }
  const double tol = 1e-9;
  const std::vector<int> rep = weld_coincident_vertices(V, tol);
  for (int i = 0; i < 2 * n; ++i) {
    int smallest = i;
    for (int j = 0; j < 2 * n; ++j)
      if ((V.row(i) - V.row(j)).norm() <= tol) smallest = std::min(smallest, j);
    EXPECT_EQ(rep[i], smallest) << "vertex " << i;
  }
}

}  // namespace
}  // namespace rq
