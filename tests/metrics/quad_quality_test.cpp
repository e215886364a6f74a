#include "ricciquad/metrics/quad_quality.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>

#include "quad_fixtures.h"
#include "ricciquad/metrics/quad_generators.h"
#include "ricciquad/core/error.h"

namespace rq {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::MatrixXd positions(std::initializer_list<Eigen::RowVector3d> rows) {
  Eigen::MatrixXd V(static_cast<Eigen::Index>(rows.size()), 3);
  Eigen::Index i = 0;
  for (const auto& r : rows) V.row(i++) = r;
  return V;
}

Eigen::MatrixXi one_quad() {
  Eigen::MatrixXi Q(1, 4);
  Q << 0, 1, 2, 3;
  return Q;
}

TEST(QuadQuality, UnitSquareInTwoByTwoQuadsIsPerfect) {
  const QuadArrays m = quad_grid(2, 2);
  const QuadQuality q = quad_quality(m.V, m.Q);
  EXPECT_EQ(q.min_scaled_jacobian, 1.0);
  EXPECT_EQ(q.mean_scaled_jacobian, 1.0);
  EXPECT_EQ(q.max_scaled_jacobian, 1.0);
  EXPECT_EQ(q.mean_angle_deviation, 0.0);
  EXPECT_EQ(q.max_angle_deviation, 0.0);
  EXPECT_EQ(q.mean_edge_ratio, 1.0);
  EXPECT_EQ(q.max_edge_ratio, 1.0);
  EXPECT_EQ(q.inverted, 0);
  EXPECT_EQ(q.interior_valence, (std::map<int, int>{{4, 1}}));
  EXPECT_EQ(q.boundary_valence, (std::map<int, int>{{2, 4}, {3, 4}}));
}

TEST(QuadQuality, RhombusScaledJacobianIsSineOfItsAngle) {
  for (double degrees : {15.0, 30.0, 45.0, 60.0, 75.0, 89.0}) {
    const double t = degrees * kPi / 180;
    const Eigen::MatrixXd V = positions({{0, 0, 0}, {1, 0, 0}, {1 + std::cos(t), std::sin(t), 0}, {std::cos(t), std::sin(t), 0}});
    const QuadQuality q = quad_quality(V, one_quad());
    EXPECT_NEAR(q.min_scaled_jacobian, std::sin(t), 1e-15) << degrees;
    EXPECT_NEAR(q.max_angle_deviation, 90 - degrees, 1e-12) << degrees;
    EXPECT_NEAR(q.mean_angle_deviation, 90 - degrees, 1e-12) << degrees;
    EXPECT_NEAR(q.max_edge_ratio, 1.0, 1e-15) << degrees;
    EXPECT_EQ(q.inverted, 0);
  }
}

TEST(QuadQuality, RectangleEdgeRatioIsItsAspect) {
  const QuadArrays m = quad_grid(1, 1, 3.0, 1.0);
  const QuadQuality q = quad_quality(m.V, m.Q);
  EXPECT_EQ(q.max_edge_ratio, 3.0);
  EXPECT_EQ(q.min_scaled_jacobian, 1.0);
}

TEST(QuadQuality, BowTieIsInverted) {
  // The edges 1→2 and 3→0 cross at (2/3, 2/3); unequal lobes give a non-zero average normal.
  const Eigen::MatrixXd V = positions({{0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1.5, 1.5, 0}});
  const QuadQuality q = quad_quality(V, one_quad());
  EXPECT_LT(q.min_scaled_jacobian, 0.0);
  EXPECT_EQ(q.inverted, 1);
  // A symmetric bow-tie has zero vector area: no normal, scaled Jacobian 0, still inverted.
  const Eigen::MatrixXd S = positions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}});
  EXPECT_EQ(quad_quality(S, one_quad()).min_scaled_jacobian, 0.0);
  EXPECT_EQ(quad_quality(S, one_quad()).inverted, 1);
}

TEST(QuadQuality, DartWithReflexCornerIsInvertedAndFarFromRightAngles) {
  const Eigen::MatrixXd V = positions({{0, 0, 0}, {2, 0, 0}, {0.5, 0.5, 0}, {0, 2, 0}});
  const QuadQuality q = quad_quality(V, one_quad());
  // At the reflex corner (0.5, 0.5) the edges (−0.5, 1.5) and (1.5, −0.5) have cross −2 and
  // lengths² 2.5: scaled Jacobian −0.8, angle 360° − acos(−0.6).
  EXPECT_NEAR(q.min_scaled_jacobian, -0.8, 1e-15);
  EXPECT_EQ(q.inverted, 1);
  EXPECT_NEAR(q.max_angle_deviation, 270.0 - std::acos(-0.6) * 180 / kPi, 1e-12);
}

TEST(QuadQuality, ClockwiseQuadIsInvertedAgainstAReferenceNormal) {
  const Eigen::MatrixXd V = positions({{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}});
  Eigen::MatrixXd up(1, 3);
  up << 0, 0, 1;
  const QuadQuality against = quad_quality(V, one_quad(), up);
  EXPECT_EQ(against.min_scaled_jacobian, -1.0);
  EXPECT_EQ(against.inverted, 1);
  EXPECT_NEAR(against.max_angle_deviation, 180.0, 1e-12);   // every corner is a 270° reflex corner
  // Against its own average normal (the default) a clockwise square is a perfect square.
  EXPECT_EQ(quad_quality(V, one_quad()).min_scaled_jacobian, 1.0);
}

TEST(QuadQuality, FlippedQuadInAPlanarGridIsCounted) {
  QuadArrays m = quad_grid(3, 3);
  m.Q.row(4) = m.Q.row(4).reverse().eval();
  Eigen::MatrixXd up(1, 3);
  up << 0, 0, 1;
  EXPECT_EQ(quad_quality(m.V, m.Q, up).inverted, 1);
  Eigen::MatrixXd perQuad = up.replicate(m.Q.rows(), 1);
  EXPECT_EQ(quad_quality(m.V, m.Q, perQuad).inverted, 1);
}

TEST(QuadQuality, ZeroLengthEdgeGivesZeroJacobianInfiniteRatio) {
  const Eigen::MatrixXd V = positions({{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}});
  const QuadQuality q = quad_quality(V, one_quad());
  EXPECT_EQ(q.min_scaled_jacobian, 0.0);
  EXPECT_EQ(q.inverted, 1);
  EXPECT_EQ(q.max_edge_ratio, std::numeric_limits<double>::infinity());
  EXPECT_EQ(q.max_angle_deviation, 90.0);
  EXPECT_FALSE(std::isnan(q.mean_angle_deviation));
}

TEST(QuadQuality, ParallelogramsAreInvariantUnderSimilarityAndNegateWhenReversed) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d a(u(rng), u(rng), 0), b(u(rng), u(rng), 0), o(u(rng), u(rng), 0);
    if (std::abs(a.x() * b.y() - a.y() * b.x()) < 1e-3) continue;
    const Eigen::MatrixXd V = positions({o.transpose(), (o + a).transpose(), (o + a + b).transpose(), (o + b).transpose()});
    Eigen::MatrixXd up(1, 3);
    up << 0, 0, 1;
    const double sj = quad_quality(V, one_quad(), up).min_scaled_jacobian;
    // Every corner of a parallelogram has the same value: sine of the signed angle from a to b.
    EXPECT_NEAR(sj, a.cross(b).z() / (a.norm() * b.norm()), 1e-12);
    const Eigen::MatrixXi reversed = one_quad().rowwise().reverse();
    EXPECT_NEAR(quad_quality(V, reversed, up).min_scaled_jacobian, -sj, 1e-12);
    // Rotated, scaled and moved in space, the parallelogram keeps its value against its own normal.
    const Eigen::Matrix3d R = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
    const Eigen::MatrixXd W = ((3.5 * V * R.transpose()).rowwise() + Eigen::RowVector3d(u(rng), u(rng), u(rng))).eval();
    EXPECT_NEAR(quad_quality(W, one_quad()).min_scaled_jacobian, std::abs(sj), 1e-12);
  }
}

TEST(QuadQuality, ClosedTorusHasOnlyInteriorValenceFour) {
  const QuadArrays m = quad_torus(24, 12, 2.0, 0.5);
  const QuadQuality q = quad_quality(m.V, m.Q);
  EXPECT_EQ(q.interior_valence, (std::map<int, int>{{4, 24 * 12}}));
  EXPECT_TRUE(q.boundary_valence.empty());
  EXPECT_EQ(q.inverted, 0);
  EXPECT_GT(q.min_scaled_jacobian, 0.9);   // rectangles bent slightly out of plane
  EXPECT_LE(q.max_scaled_jacobian, 1.0);
}

TEST(QuadQuality, MalformedInputThrowsInputError) {
  const QuadArrays m = quad_grid(2, 2);
  EXPECT_THROW(quad_quality(m.V, m.Q.leftCols(3)), InputError);
  EXPECT_THROW(quad_quality(m.V.leftCols(2), m.Q), InputError);
  EXPECT_THROW(quad_quality(m.V, Eigen::MatrixXi(0, 4)), InputError);
  Eigen::MatrixXi bad = m.Q;
  bad(1, 2) = 99;
  EXPECT_THROW(quad_quality(m.V, bad), InputError);
  Eigen::MatrixXd nan = m.V;
  nan(4, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(quad_quality(nan, m.Q), InputError);
  EXPECT_THROW(quad_quality(m.V, m.Q, Eigen::MatrixXd::Ones(2, 3)), InputError);
  EXPECT_THROW(quad_quality(m.V, m.Q, Eigen::MatrixXd::Zero(1, 3)), InputError);
}

}  // namespace
}  // namespace rq
