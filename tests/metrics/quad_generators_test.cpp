#include "ricciquad/metrics/quad_generators.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <vector>

#include "ricciquad/core/error.h"

namespace rq {
namespace {

TEST(QuadGenerators, GridQuadsTileTheRectangleCounterClockwise) {
  const QuadArrays m = quad_grid(4, 3, 2.0, 1.5);
  ASSERT_EQ(m.V.rows(), 20);
  ASSERT_EQ(m.Q.rows(), 12);
  double area = 0;
  for (Eigen::Index q = 0; q < m.Q.rows(); ++q) {
    double signedArea = 0;   // shoelace formula
    for (int k = 0; k < 4; ++k) {
      const Eigen::RowVector3d a = m.V.row(m.Q(q, k)), b = m.V.row(m.Q(q, (k + 1) % 4));
      signedArea += 0.5 * (a.x() * b.y() - b.x() * a.y());
    }
    EXPECT_NEAR(signedArea, 0.25, 1e-15);
    area += signedArea;
  }
  EXPECT_NEAR(area, 3.0, 1e-14);
  EXPECT_EQ(m.V.row(3 * 5 + 4), Eigen::RowVector3d(2.0, 1.5, 0.0));
}

TEST(QuadGenerators, TorusIsClosedAndOutward) {
  const QuadArrays m = quad_torus(12, 6, 2.0, 0.5);
  ASSERT_EQ(m.V.rows(), 72);
  std::vector<int> quadsAt(72, 0);
  for (Eigen::Index i = 0; i < m.Q.size(); ++i) ++quadsAt[m.Q.data()[i]];
  for (int c : quadsAt) EXPECT_EQ(c, 4);
  for (Eigen::Index q = 0; q < m.Q.rows(); ++q) {
    const Eigen::Vector3d p0 = m.V.row(m.Q(q, 0)), p1 = m.V.row(m.Q(q, 1)), p2 = m.V.row(m.Q(q, 2)), p3 = m.V.row(m.Q(q, 3));
    const Eigen::Vector3d centre = (p0 + p1 + p2 + p3) / 4;
    const Eigen::Vector3d axisPoint = 2.0 * Eigen::Vector3d(centre.x(), centre.y(), 0).normalized();
    EXPECT_GT((p2 - p0).cross(p3 - p1).dot(centre - axisPoint), 0.0) << q;   // normal away from the core circle
  }
}

TEST(QuadGenerators, TooFewQuadsThrow) {
  EXPECT_THROW(quad_grid(0, 3), InputError);
  EXPECT_THROW(quad_torus(2, 5, 2.0, 0.5), InputError);
}

}  // namespace
}  // namespace rq
