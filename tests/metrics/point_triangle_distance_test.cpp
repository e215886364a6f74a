#include "ricciquad/metrics/point_triangle_distance.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>

namespace rq {
namespace {

const Eigen::Vector3d A(0, 0, 0), B(2, 0, 0), C(0, 2, 0);

TEST(PointTriangleDistance, EachVoronoiRegionGivesItsAnalyticPoint) {
  EXPECT_EQ(closest_point_on_triangle({0.5, 0.5, 3}, A, B, C), Eigen::Vector3d(0.5, 0.5, 0));   // face
  EXPECT_EQ(closest_point_on_triangle({-1, -1, 1}, A, B, C), A);                                // vertex a
  EXPECT_EQ(closest_point_on_triangle({3, -1, 0}, A, B, C), B);                                 // vertex b
  EXPECT_EQ(closest_point_on_triangle({-0.5, 4, 0}, A, B, C), C);                               // vertex c
  EXPECT_EQ(closest_point_on_triangle({1, -1, 2}, A, B, C), Eigen::Vector3d(1, 0, 0));          // edge ab
  EXPECT_EQ(closest_point_on_triangle({-1, 1.5, -1}, A, B, C), Eigen::Vector3d(0, 1.5, 0));     // edge ac
  EXPECT_EQ(closest_point_on_triangle({2, 2, 0}, A, B, C), Eigen::Vector3d(1, 1, 0));           // edge bc
}

TEST(PointTriangleDistance, DegenerateTrianglesAreSegmentsOrPoints) {
  const Eigen::Vector3d mid(1, 0, 0);   // collinear: a, middle, b
  EXPECT_TRUE(closest_point_on_triangle({1.5, 3, 0}, A, B, mid).isApprox(Eigen::Vector3d(1.5, 0, 0)));
  EXPECT_TRUE(closest_point_on_triangle({5, 1, 1}, A, mid, B).isApprox(B));
  EXPECT_EQ(closest_point_on_triangle({5, 1, 1}, B, B, B), B);
  EXPECT_EQ(closest_point_on_segment({3, 3, 3}, B, B), B);
  EXPECT_EQ(closest_point_on_segment({0.5, 7, 0}, A, B), Eigen::Vector3d(0.5, 0, 0));
}

// Barycentric coordinates of q (assumed in the plane of a b c).
Eigen::Vector3d barycentric(const Eigen::Vector3d& q, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double area = n.squaredNorm();
  const double u = (c - b).cross(q - b).dot(n) / area, v = (a - c).cross(q - c).dot(n) / area;
  return {u, v, 1 - u - v};
}

TEST(PointTriangleDistance, RandomPointsGetTheNearestPointOfTheTriangle) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2.0, 2.0), w(0.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
    if ((b - a).cross(c - a).norm() < 1e-3) continue;
    const Eigen::Vector3d p(2 * u(rng), 2 * u(rng), 2 * u(rng));
    const Eigen::Vector3d q = closest_point_on_triangle(p, a, b, c);
    const Eigen::Vector3d bary = barycentric(q, a, b, c);
    EXPECT_GE(bary.minCoeff(), -1e-12);   // q lies on the triangle
    EXPECT_NEAR((bary[0] * a + bary[1] * b + bary[2] * c - q).norm(), 0.0, 1e-12);
    for (int s = 0; s < 50; ++s) {   // and no point of the triangle is nearer
      double x = w(rng), y = w(rng);
      if (x + y > 1) x = 1 - x, y = 1 - y;
      const Eigen::Vector3d r = a + x * (b - a) + y * (c - a);
      EXPECT_LE((q - p).norm(), (r - p).norm() + 1e-12);
    }
  }
}

}  // namespace
}  // namespace rq
