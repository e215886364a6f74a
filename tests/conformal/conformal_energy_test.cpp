// Lobachevsky function and the discrete-conformal energy: values, derivatives, convexity.
#include "ricciquad/conformal/conformal_energy.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ricciquad/conformal/conformal_lengths.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {
namespace {

TEST(Lobachevsky, KnownValues) {
  const double catalan = 0.91596559417721901505;
  EXPECT_NEAR(lobachevsky(M_PI / 4), catalan / 2, 1e-15);
  EXPECT_NEAR(lobachevsky(M_PI / 6), 1.01494160640965362502 / 2, 1e-15);   // Cl₂(π/3)/2, its maximum
  EXPECT_NEAR(lobachevsky(M_PI / 2), 0.0, 1e-15);
  EXPECT_EQ(lobachevsky(0.0), 0.0);
  EXPECT_NEAR(lobachevsky(M_PI), 0.0, 1e-15);
  EXPECT_NEAR(lobachevsky(M_PI + 0.3), lobachevsky(0.3), 1e-15);   // π-periodic
  EXPECT_NEAR(lobachevsky(-0.3), -lobachevsky(0.3), 1e-15);        // odd
}

TEST(Lobachevsky, DerivativeIsMinusLogTwoSine) {
  for (double t : {0.05, 0.4, 1.0, 1.5, 2.2, 3.0}) {
    const double h = 1e-6;   // central differences: error ≈ h²/(6 sin²t) + ε/h
    EXPECT_NEAR((lobachevsky(t + h) - lobachevsky(t - h)) / (2 * h), -std::log(2 * std::sin(t)), 1e-9) << t;
  }
}

/// Energy at u on `m` with initial lengths l0 and targets.
double energy_at(const Mesh& m, const EdgeData<double>& l0, const VertexData<double>& targets,
                 const Eigen::VectorXd& u) {
  const EdgeData<double> l = conformal_lengths(m, l0, u);
  return conformal_energy(m, l, corner_angles(m, l), targets, u);
}

TEST(ConformalEnergy, GradientIsTargetMinusAngleSum) {
  const TriangleArrays g = cube_surface(3, true);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  const EdgeData<double> l0 = edge_lengths(m, g.V);
  VertexData<double> targets(static_cast<std::size_t>(m.nVertices()), 2 * M_PI);
  targets[0] = 3 * M_PI / 2;
  const Eigen::VectorXd u = 0.2 * Eigen::VectorXd::Random(m.nVertices());
  const VertexData<double> sums = angle_sums(m, corner_angles(m, conformal_lengths(m, l0, u)));
  const double h = 1e-6;
  for (int i : {0, 5, 17, 40}) {
    Eigen::VectorXd up = u, down = u;
    up[i] += h;
    down[i] -= h;
    EXPECT_NEAR((energy_at(m, l0, targets, up) - energy_at(m, l0, targets, down)) / (2 * h), targets[i] - sums[i], 1e-7);
  }
}

TEST(ConformalEnergy, ConvexAlongLinesThroughDegenerateTriangles) {
  const TriangleArrays g = torus(6, 5, 2.0, 0.7);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  const EdgeData<double> l0 = edge_lengths(m, g.V);
  const VertexData<double> targets(static_cast<std::size_t>(m.nVertices()), 2 * M_PI);
  const Eigen::VectorXd d = 3.0 * Eigen::VectorXd::Random(m.nVertices());   // large: triangles break
  double previous = energy_at(m, l0, targets, -d), current = energy_at(m, l0, targets, -0.9 * d);
  for (int k = -8; k <= 10; ++k) {
    const double next = energy_at(m, l0, targets, 0.1 * k * d);
    EXPECT_GE(previous + next - 2 * current, -1e-9) << "t = " << 0.1 * k;
    previous = current;
    current = next;
  }
}

}  // namespace
}  // namespace rq
