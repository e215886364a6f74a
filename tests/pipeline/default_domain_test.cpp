// The built-in default domain of `demo` (src/pipeline/default_domain.cpp).
#include "ricciquad/pipeline/default_domain.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "test_support.h"

namespace rq {
namespace {

TEST(DefaultDomain, IsThePapersRectangleWithTwoHolesAndFourCones) {
  const DomainSpec spec = default_domain_spec();
  ASSERT_EQ(spec.outer.rows(), 4);
  EXPECT_DOUBLE_EQ(spec.outer.col(0).maxCoeff(), 4.0);
  EXPECT_DOUBLE_EQ(spec.outer.col(1).maxCoeff(), 2.0);
  ASSERT_EQ(spec.holes.size(), 2u);
  EXPECT_TRUE(spec.holes[0].center.isApprox(Eigen::Vector2d(1, 1)));
  EXPECT_TRUE(spec.holes[1].center.isApprox(Eigen::Vector2d(3, 1)));
  EXPECT_DOUBLE_EQ(spec.holes[0].radius, 0.4);
  EXPECT_EQ(spec.target_vertices, 10500);
  ASSERT_EQ(spec.cones.cones.size(), 4u);
  for (const ConeEntry& c : spec.cones.cones) EXPECT_EQ(c.valence, 5);
  EXPECT_EQ(spec.cones.corners, ConeSpec::Corners::None);
}

void expect_same_points(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.cols(), b.cols());
  EXPECT_TRUE(a.isApprox(b, 1e-12)) << a << "\nvs\n" << b;
}

TEST(DefaultDomain, EqualsTheRectHoles4Example) {
  const std::string path = test::example("rect-holes-4.json");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is not on this branch yet";
  const DomainSpec example = read_domain_spec(path), spec = default_domain_spec();
  expect_same_points(example.outer, spec.outer);
  ASSERT_EQ(example.holes.size(), spec.holes.size());
  for (std::size_t i = 0; i < spec.holes.size(); ++i) {
    expect_same_points(example.holes[i].polygon, spec.holes[i].polygon);
    EXPECT_TRUE(example.holes[i].center.isApprox(spec.holes[i].center));
    EXPECT_DOUBLE_EQ(example.holes[i].radius, spec.holes[i].radius);
  }
  EXPECT_EQ(example.mesh_size, spec.mesh_size);
  EXPECT_EQ(example.target_vertices, spec.target_vertices);
  EXPECT_EQ(example.cones.corners, spec.cones.corners);
  ASSERT_EQ(example.cones.cones.size(), spec.cones.cones.size());
  for (std::size_t i = 0; i < spec.cones.cones.size(); ++i) {
    const ConeEntry &a = example.cones.cones[i], &b = spec.cones.cones[i];
    EXPECT_EQ(a.valence, b.valence);
    EXPECT_EQ(a.vertex, b.vertex);
    ASSERT_EQ(a.position.has_value(), b.position.has_value());
    if (a.position) { EXPECT_TRUE(a.position->isApprox(*b.position, 1e-12)) << i; }
  }
}

}  // namespace
}  // namespace rq
