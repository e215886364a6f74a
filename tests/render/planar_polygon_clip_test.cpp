// Sutherland–Hodgman clipping of triangles to boxes: exact areas and a partition property.
#include "ricciquad/render/planar_polygon_clip.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace rq {
namespace {

double area(const std::vector<Eigen::Vector2d>& polygon) {
  double twice = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return std::abs(twice) / 2;
}

const std::vector<Eigen::Vector2d> kRightTriangle = {{0, 0}, {1, 0}, {0, 1}};

TEST(ClipToBox, BoxInsideTheTriangleIsTheBox) {
  const auto piece = clip_to_box(kRightTriangle, {0.1, 0}, {0.4, 0.5});
  EXPECT_NEAR(area(piece), 0.15, 1e-15);
  EXPECT_EQ(piece.size(), 4u);
  EXPECT_NEAR(area(clip_to_box(kRightTriangle, {0, 0}, {0.5, 0.5})), 0.25, 1e-15) << "corner on the hypotenuse";
}

TEST(ClipToBox, CornerBoxCutByTheHypotenuse) {
  EXPECT_NEAR(area(clip_to_box(kRightTriangle, {0.5, 0}, {1, 0.5})), 0.125, 1e-15);
  EXPECT_NEAR(area(clip_to_box(kRightTriangle, {0.25, 0.25}, {0.75, 0.75})), 0.125, 1e-15);   // cut on its diagonal
}

TEST(ClipToBox, TriangleInsideTheBoxIsKept) {
  const auto piece = clip_to_box(kRightTriangle, {-1, -1}, {2, 2});
  ASSERT_EQ(piece.size(), 3u);
  EXPECT_NEAR(area(piece), 0.5, 1e-15);
}

TEST(ClipToBox, DisjointOrTouchingBoxesLeaveNoArea) {
  EXPECT_LT(clip_to_box(kRightTriangle, {2, 2}, {3, 3}).size(), 3u);
  EXPECT_NEAR(area(clip_to_box(kRightTriangle, {0.6, 0.6}, {1, 1})), 0, 1e-15);   // beyond the hypotenuse
}

TEST(ClipToBox, PiecesOnTheBoxSidesLieExactlyOnThem) {
  for (const Eigen::Vector2d& p : clip_to_box(kRightTriangle, {0.1, 0.2}, {0.3, 0.7})) {
    EXPECT_GE(p.x(), 0.1);
    EXPECT_LE(p.x(), 0.3);
    EXPECT_GE(p.y(), 0.2);
    EXPECT_LE(p.y(), 0.7);
  }
}

// Property: the pieces of a triangle in a grid of boxes that covers it add up to its area.
TEST(ClipToBox, GridPiecesPartitionRandomTriangles) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-2, 3);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Eigen::Vector2d> triangle;
    for (int k = 0; k < 3; ++k) triangle.emplace_back(coordinate(random), coordinate(random));
    const double s = 0.37;
    double sum = 0;
    for (int i = -7; i < 10; ++i)
      for (int j = -7; j < 10; ++j) {
        const auto piece = clip_to_box(triangle, {i * s, j * s}, {(i + 1) * s, (j + 1) * s});
        if (piece.size() >= 3) sum += area(piece);
      }
    EXPECT_NEAR(sum, area(triangle), 1e-12 * (1 + area(triangle))) << "trial " << trial;
  }
}

}  // namespace
}  // namespace rq
