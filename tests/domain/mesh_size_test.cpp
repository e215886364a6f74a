// Domain area, boundary length and the size ↔ vertex-count estimate.
#include "ricciquad/domain/domain.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rq {
namespace {

DomainSpec rectangle_with_hole() {
  DomainSpec s;
  s.outer.resize(4, 2);
  s.outer << 0, 0, 4, 0, 4, 2, 0, 2;
  DomainHole h;
  h.center = Eigen::Vector2d(1, 1);
  h.radius = 0.5;
  s.holes.push_back(h);
  DomainHole square;
  square.polygon.resize(4, 2);
  square.polygon << 2.5, 0.5, 3.5, 0.5, 3.5, 1.5, 2.5, 1.5;
  s.holes.push_back(square);
  return s;
}

TEST(MeshSize, AreaAndLengthSubtractAndAddHoles) {
  const DomainSpec s = rectangle_with_hole();
  EXPECT_DOUBLE_EQ(domain_area(s), 8.0 - M_PI * 0.25 - 1.0);
  EXPECT_DOUBLE_EQ(domain_boundary_length(s), 12.0 + M_PI + 4.0);
}

TEST(MeshSize, EstimateMatchesAnEquilateralCount) {
  // A unit square of equilateral-ish cells of size h has about 2/(√3h²) vertices inside.
  DomainSpec s;
  s.outer.resize(4, 2);
  s.outer << 0, 0, 1, 0, 1, 1, 0, 1;
  const double h = 0.01;
  EXPECT_NEAR(expected_vertices(s, h), 2 / (std::sqrt(3.0) * h * h) + 4 / (2 * h) + 1, 1e-6);
}

TEST(MeshSize, SizeForVerticesInvertsTheEstimate) {
  const DomainSpec s = rectangle_with_hole();
  for (int n : {100, 10500, 1000000}) EXPECT_NEAR(expected_vertices(s, mesh_size_for_vertices(s, n)), n, 1e-6 * n);
  EXPECT_GT(mesh_size_for_vertices(s, 1000), mesh_size_for_vertices(s, 2000));
}

}  // namespace
}  // namespace rq
