// Small-angle barrier: zero above the threshold, derivatives match finite differences below.
#include "ricciquad/seamless/angle_barrier.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rq {
namespace {

TEST(AngleBarrier, VanishesAboveTheThreshold) {
  const CornerData<double> angles(3, 0.5);
  const AngleBarrier b = small_angle_barrier(angles, 0.2);
  EXPECT_EQ(b.value, 0.0);
  EXPECT_EQ(b.gradient.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(b.curvature.cwiseAbs().maxCoeff(), 0.0);
}

TEST(AngleBarrier, DerivativesMatchFiniteDifferences) {
  const double threshold = 0.2, theta = 0.05, h = 1e-6;
  auto value = [&](double x) { return small_angle_barrier(CornerData<double>(1, x), threshold).value; };
  const AngleBarrier b = small_angle_barrier(CornerData<double>(1, theta), threshold);
  EXPECT_NEAR(b.gradient[0], (value(theta + h) - value(theta - h)) / (2 * h), 1e-5);
  const double fd2 = (value(theta + h) - 2 * value(theta) + value(theta - h)) / (h * h);
  EXPECT_NEAR(b.curvature[0], fd2, 1e-2 * std::abs(fd2));
  EXPECT_LT(b.gradient[0], 0.0);   // opening the angle lowers the barrier
  EXPECT_GT(b.curvature[0], 0.0);
}

TEST(AngleBarrier, ClosedAngleIsInfinitelyBad) {
  EXPECT_TRUE(std::isinf(small_angle_barrier(CornerData<double>(1, 0.0), 0.2).value));
}

}  // namespace
}  // namespace rq
