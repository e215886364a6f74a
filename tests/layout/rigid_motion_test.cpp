// Rigid motions: exact recovery by the least-squares fit, quarter-turn rounding.
#include "ricciquad/layout/layout.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ricciquad/core/error.h"

namespace rq {
namespace {

TEST(RigidMotion, FitRecoversAKnownMotion) {
  const RigidMotion truth{2.4, Eigen::Vector2d(-1.5, 0.25)};
  const std::vector<Eigen::Vector2d> from{{0, 0}, {1, 0.2}, {2.5, -1}, {0.3, 4}};
  std::vector<Eigen::Vector2d> to;
  for (const Eigen::Vector2d& p : from) to.push_back(truth.apply(p));
  const RigidMotion fit = fit_rigid_motion(from, to);
  EXPECT_NEAR(fit.rotation, truth.rotation, 1e-14);
  EXPECT_LT((fit.translation - truth.translation).norm(), 1e-14);
}

TEST(RigidMotion, FitOfTwoPointsAlignsTheirSegment) {
  const RigidMotion fit = fit_rigid_motion({{0, 0}, {2, 0}}, {{1, 1}, {1, 3}});
  EXPECT_NEAR(fit.rotation, M_PI / 2, 1e-15);
  EXPECT_LT((fit.apply({1, 0}) - Eigen::Vector2d(1, 2)).norm(), 1e-15);
}

TEST(RigidMotion, FitRefusesDegenerateInput) {
  EXPECT_THROW(fit_rigid_motion({{0, 0}}, {{1, 1}}), InputError);
  EXPECT_THROW(fit_rigid_motion({{0, 0}, {1, 0}}, {{1, 1}}), InputError);
  EXPECT_THROW(fit_rigid_motion({{1, 1}, {1, 1}}, {{0, 0}, {0, 0}}), NumericalError);
}

TEST(RigidMotion, QuarterTurnDistanceAndRounding) {
  EXPECT_EQ(quarter_turn_distance(0.0), 0.0);
  EXPECT_NEAR(quarter_turn_distance(M_PI / 2 + 0.1), 0.1, 1e-15);
  EXPECT_NEAR(quarter_turn_distance(-M_PI + 0.2), 0.2, 1e-15);
  EXPECT_NEAR(quarter_turn_distance(M_PI / 4), M_PI / 4, 1e-15);
  EXPECT_EQ(nearest_quarter_turns(0.01), 0);
  EXPECT_EQ(nearest_quarter_turns(M_PI / 2 - 0.01), 1);
  EXPECT_EQ(nearest_quarter_turns(M_PI), 2);
  EXPECT_EQ(nearest_quarter_turns(-M_PI / 2), 3);
  EXPECT_EQ(nearest_quarter_turns(2 * M_PI), 0);
}

}  // namespace
}  // namespace rq
