// Polygon triangulation: fans for convex faces, ear clipping for simple non-convex ones, refusal
// of self-intersecting, non-planar and degenerate ones. Checked by orientation and total area.
#include "ricciquad/mesh/polygon_triangulation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace rq {
namespace {

Eigen::MatrixXd regular_polygon(int n, double z_wobble = 0) {
  Eigen::MatrixXd V(n, 3);
  for (int i = 0; i < n; ++i) V.row(i) << std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), (i % 2) * z_wobble;
  return V;
}

std::vector<int> range(int n) {
  std::vector<int> r;
  for (int i = 0; i < n; ++i) r.push_back(i);
  return r;
}

// Shoelace area of a polygon in the z = 0 plane (positive when counter-clockwise).
double shoelace(const Eigen::MatrixXd& V, const std::vector<int>& polygon) {
  double a = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const int p = polygon[i], q = polygon[(i + 1) % polygon.size()];
    a += V(p, 0) * V(q, 1) - V(q, 0) * V(p, 1);
  }
  return 0.5 * a;
}

// n − 2 triangles, each with the polygon's orientation, whose areas add up to the polygon's.
void expect_valid_triangulation(const Eigen::MatrixXd& V, const std::vector<int>& polygon,
                                const PolygonTriangulation& result) {
  ASSERT_TRUE(result.problem.empty()) << result.problem;
  ASSERT_EQ(result.triangles.size(), polygon.size() - 2);
  const double total = shoelace(V, polygon);
  double sum = 0;
  for (const Eigen::Vector3i& t : result.triangles) {
    const double a = shoelace(V, {t[0], t[1], t[2]});
    EXPECT_GT(a * total, 0) << "triangle " << t.transpose() << " is reversed or flat";
    sum += a;
  }
  EXPECT_NEAR(sum, total, 1e-12 * std::abs(total));
}

TEST(PolygonTriangulation, ConvexPolygonGivesAFanFromTheFirstCorner) {
  const Eigen::MatrixXd V = regular_polygon(7);
  const PolygonTriangulation t = triangulate_polygon(V, range(7));
  expect_valid_triangulation(V, range(7), t);
  for (const Eigen::Vector3i& tri : t.triangles) EXPECT_EQ(tri[0], 0);
}

TEST(PolygonTriangulation, ClockwisePolygonKeepsItsOrientation) {
  const Eigen::MatrixXd V = regular_polygon(5);
  expect_valid_triangulation(V, {4, 3, 2, 1, 0}, triangulate_polygon(V, {4, 3, 2, 1, 0}));
}

TEST(PolygonTriangulation, SlightlyNonPlanarQuadIsAccepted) {
  const Eigen::MatrixXd V = regular_polygon(4, 0.05);
  EXPECT_EQ(triangulate_polygon(V, range(4)).triangles.size(), 2u);
}

TEST(PolygonTriangulation, NonConvexQuadIsSplitAtItsReflexCorner) {
  Eigen::MatrixXd V(4, 3);   // counter-clockwise dart; vertex 2 is the reflex corner
  V << 1, 0, 0, 2, 2, 0, 1, 1.5, 0, 0, 2, 0;
  expect_valid_triangulation(V, range(4), triangulate_polygon(V, range(4)));
}

TEST(PolygonTriangulation, CombShapedPolygonIsEarClipped) {
  // A comb with 20 teeth: bottom edge, then up and down each tooth.
  const int teeth = 20;
  std::vector<Eigen::Vector3d> pts = {{0, 0, 0}, {2.0 * teeth, 0, 0}};
  for (int k = teeth - 1; k >= 0; --k) {
    pts.emplace_back(2.0 * k + 2, 3, 0);
    pts.emplace_back(2.0 * k + 1, 3, 0);
    pts.emplace_back(2.0 * k + 1, 1, 0);
    if (k > 0) pts.emplace_back(2.0 * k, 1, 0);
  }
  pts.emplace_back(0, 1, 0);
  Eigen::MatrixXd V(static_cast<int>(pts.size()), 3);
  for (std::size_t i = 0; i < pts.size(); ++i) V.row(static_cast<int>(i)) = pts[i].transpose();
  const std::vector<int> polygon = range(static_cast<int>(pts.size()));
  ASSERT_GT(shoelace(V, polygon), 0);
  expect_valid_triangulation(V, polygon, triangulate_polygon(V, polygon));
}

TEST(PolygonTriangulation, SelfIntersectingPolygonsAreRefused) {
  const Eigen::MatrixXd V = regular_polygon(5);
  const PolygonTriangulation star = triangulate_polygon(V, {0, 2, 4, 1, 3});
  EXPECT_TRUE(star.triangles.empty());
  EXPECT_NE(star.problem.find("intersects itself"), std::string::npos) << star.problem;
  Eigen::MatrixXd B(4, 3);
  B << 0, 0, 0, 1, 1, 0, 1, 0, 0, 0, 1, 0;   // bow-tie quad
  const PolygonTriangulation bowtie = triangulate_polygon(B, range(4));
  EXPECT_TRUE(bowtie.triangles.empty());
  EXPECT_FALSE(bowtie.problem.empty());
}

TEST(PolygonTriangulation, FoldedQuadIsRefusedAsNonPlanar) {
  Eigen::MatrixXd V(4, 3);
  V << 0, 0, 0, 1, 0, 1, 1, 1, 0, 0, 1, 1;
  const PolygonTriangulation t = triangulate_polygon(V, range(4));
  EXPECT_TRUE(t.triangles.empty());
  EXPECT_NE(t.problem.find("far from planar"), std::string::npos) << t.problem;
}

TEST(PolygonTriangulation, CollinearPolygonIsRefusedAsZeroArea) {
  Eigen::MatrixXd V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0;
  const PolygonTriangulation t = triangulate_polygon(V, range(4));
  EXPECT_TRUE(t.triangles.empty());
  EXPECT_NE(t.problem.find("zero area"), std::string::npos) << t.problem;
}

}  // namespace
}  // namespace rq
