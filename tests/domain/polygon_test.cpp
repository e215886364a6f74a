// Planar polygon predicates on small analytic shapes.
#include "ricciquad/domain/polygon.h"

#include <gtest/gtest.h>

namespace rq {
namespace {

Eigen::MatrixXd poly(std::initializer_list<std::pair<double, double>> points) {
  Eigen::MatrixXd P(static_cast<int>(points.size()), 2);
  int i = 0;
  for (const auto& [x, y] : points) P.row(i++) << x, y;
  return P;
}

TEST(Polygon, AreaAndPerimeterOfARectangle) {
  const Eigen::MatrixXd P = poly({{0, 0}, {4, 0}, {4, 2}, {0, 2}});
  EXPECT_DOUBLE_EQ(polygon_signed_area(P), 8.0);
  EXPECT_DOUBLE_EQ(polygon_signed_area(P.colwise().reverse()), -8.0);
  EXPECT_DOUBLE_EQ(polygon_perimeter(P), 12.0);
}

TEST(Polygon, SegmentsCrossTouchAndOverlap) {
  using V = Eigen::Vector2d;
  EXPECT_TRUE(segments_intersect(V(0, 0), V(2, 2), V(0, 2), V(2, 0)));     // crossing
  EXPECT_TRUE(segments_intersect(V(0, 0), V(2, 0), V(1, 0), V(1, 3)));     // T-touch
  EXPECT_TRUE(segments_intersect(V(0, 0), V(2, 0), V(1, 0), V(3, 0)));     // collinear overlap
  EXPECT_FALSE(segments_intersect(V(0, 0), V(1, 0), V(2, 0), V(3, 0)));    // collinear apart
  EXPECT_FALSE(segments_intersect(V(0, 0), V(2, 2), V(0, 1), V(0.4, 3)));  // apart
}

TEST(Polygon, DistancesAndInsideTest) {
  const Eigen::MatrixXd P = poly({{0, 0}, {4, 0}, {4, 2}, {0, 2}});
  EXPECT_TRUE(point_in_polygon(P, Eigen::Vector2d(1, 1)));
  EXPECT_FALSE(point_in_polygon(P, Eigen::Vector2d(5, 1)));
  EXPECT_FALSE(point_in_polygon(P, Eigen::Vector2d(1, -0.1)));
  EXPECT_DOUBLE_EQ(distance_to_polygon(P, Eigen::Vector2d(1, 0.5)), 0.5);
  EXPECT_DOUBLE_EQ(distance_to_polygon(P, Eigen::Vector2d(7, 6)), 5.0);
  EXPECT_DOUBLE_EQ(point_segment_distance(Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 0)),
                   std::sqrt(2.0));
}

TEST(Polygon, SelfIntersectionNamesTheEdges) {
  EXPECT_FALSE(polygon_self_intersection(poly({{0, 0}, {4, 0}, {4, 2}, {0, 2}})).has_value());
  EXPECT_FALSE(polygon_self_intersection(poly({{0, 0}, {2, 0}, {2, 2}, {1, 0.5}, {0, 2}})).has_value());  // concave
  const auto bowtie = polygon_self_intersection(poly({{0, 0}, {2, 2}, {2, 0}, {0, 2}}));
  ASSERT_TRUE(bowtie.has_value());
  EXPECT_EQ(*bowtie, std::make_pair(0, 2));
  const auto fold = polygon_self_intersection(poly({{0, 0}, {2, 0}, {1, 0}, {1, 1}}));   // edge 1 folds back on 0
  ASSERT_TRUE(fold.has_value());
  EXPECT_EQ(*fold, std::make_pair(0, 1));
  const auto touch = polygon_self_intersection(poly({{0, 0}, {2, 0}, {2, 1}, {1, 0}}));   // point 3 lies on edge 0
  ASSERT_TRUE(touch.has_value());
  EXPECT_EQ(*touch, std::make_pair(0, 2));
}

}  // namespace
}  // namespace rq
