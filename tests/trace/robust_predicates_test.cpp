// Tests of the exact orientation predicate.
#include "ricciquad/trace/robust_predicates.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace rq {
namespace {

TEST(Orient2d, SignsOfSimpleTriangles) {
  EXPECT_EQ(orient2d({0, 0}, {1, 0}, {0, 1}), 1);
  EXPECT_EQ(orient2d({0, 0}, {0, 1}, {1, 0}), -1);
  EXPECT_EQ(orient2d({0, 0}, {1, 1}, {3, 3}), 0);
}

TEST(Orient2d, ExactOnNearlyCollinearPointsWhereNaiveArithmeticFails) {
  // Points on the line y = x shifted by one ulp: the naive determinant is unreliable here,
  // the true sign follows from the construction.
  const double base = 0.5;
  for (int i = 1; i < 200; ++i) {
    const double x = base + i * std::ldexp(1.0, -53);
    const Eigen::Vector2d a(12, 12), b(24, 24);
    EXPECT_EQ(orient2d(a, b, {x, x}), 0);
    EXPECT_EQ(orient2d(a, b, {x, std::nextafter(x, 1.0)}), 1);
    EXPECT_EQ(orient2d(a, b, {x, std::nextafter(x, 0.0)}), -1);
  }
}

TEST(Orient2d, AntisymmetricAndCyclicOverRandomNearDegenerateInputs) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector2d a(u(rng), u(rng)), b(u(rng), u(rng));
    const double t = u(rng);
    Eigen::Vector2d c = a + t * (b - a);   // rounded: on or within an ulp of the line
    const int s = orient2d(a, b, c);
    EXPECT_EQ(orient2d(b, c, a), s);
    EXPECT_EQ(orient2d(c, a, b), s);
    EXPECT_EQ(orient2d(b, a, c), -s);
  }
}

}  // namespace
}  // namespace rq
