#include "ricciquad/metrics/hausdorff.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "quad_fixtures.h"
#include "ricciquad/metrics/quad_generators.h"
#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/loop_subdivision.h"
#include "ricciquad/metrics/point_triangle_distance.h"
#include "test_support.h"

namespace rq {
namespace {

// Rounding of the closest-point arithmetic on coordinates of size ~1.
constexpr double kRounding = 1e-14;

double brute_force_one_sided(const Eigen::MatrixXd& VA, const Eigen::MatrixXi& FA, const Eigen::MatrixXd& VB,
                             const Eigen::MatrixXi& FB) {
  const Eigen::MatrixXd S = surface_samples(VA, FA);
  double largest2 = 0;
  for (Eigen::Index s = 0; s < S.rows(); ++s) {
    const Eigen::Vector3d p = S.row(s);
    double best2 = std::numeric_limits<double>::infinity();
    for (Eigen::Index t = 0; t < FB.rows(); ++t)
      best2 = std::min(best2, (closest_point_on_triangle(p, VB.row(FB(t, 0)), VB.row(FB(t, 1)), VB.row(FB(t, 2))) - p).squaredNorm());
    largest2 = std::max(largest2, best2);
  }
  return std::sqrt(largest2);
}

TEST(Hausdorff, SamplesAreVerticesMidpointsCentroidsAndInteriorPoints) {
  Eigen::MatrixXd V(4, 3);
  V << 0, 0, 0, 6, 0, 0, 0, 6, 0, 9, 9, 9;   // vertex 3 unreferenced
  Eigen::MatrixXi F(1, 3);
  F << 0, 1, 2;
  const Eigen::MatrixXd S = surface_samples(V, F);
  ASSERT_EQ(S.rows(), 3 + 7);
  EXPECT_EQ(S.row(3), Eigen::RowVector3d(3, 0, 0));
  EXPECT_EQ(S.row(4), Eigen::RowVector3d(3, 3, 0));
  EXPECT_EQ(S.row(5), Eigen::RowVector3d(0, 3, 0));
  EXPECT_EQ(S.row(6), Eigen::RowVector3d(2, 2, 0));
  EXPECT_TRUE(S.row(7).isApprox(Eigen::RowVector3d(1, 1, 0)));
  EXPECT_TRUE(S.row(8).isApprox(Eigen::RowVector3d(4, 1, 0)));
  EXPECT_TRUE(S.row(9).isApprox(Eigen::RowVector3d(1, 4, 0)));
}

TEST(Hausdorff, MeshToItselfIsZero) {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  ASSERT_TRUE(test::read_triangles(test::shared_mesh("bunny.off"), V, F));
  const Hausdorff h = hausdorff_distance(V, F, V, F);
  EXPECT_LE(h.symmetric, kRounding * h.diagonal_b);
  EXPECT_GT(h.diagonal_b, 0.0);
}

TEST(Hausdorff, ParallelPlanesAreTheirOffsetApart) {
  const TriangleArrays a = grid_rectangle(10, 10, 1.0, 1.0);
  for (double d : {1e-3, 0.25, 3.0}) {
    Eigen::MatrixXd VB = a.V;
    VB.col(2).array() += d;
    const Hausdorff h = hausdorff_distance(a.V, a.F, VB, a.F);
    EXPECT_NEAR(h.a_to_b, d, kRounding);
    EXPECT_NEAR(h.b_to_a, d, kRounding);
    EXPECT_NEAR(h.symmetric, d, kRounding);
    EXPECT_NEAR(h.symmetric_percent, 100 * d / std::sqrt(2.0), 100 * kRounding);
  }
}

TEST(Hausdorff, SmallPatchInsideABigOneIsOneSided) {
  const TriangleArrays small = grid_rectangle(2, 2, 1.0, 1.0);
  const TriangleArrays big = grid_rectangle(8, 8, 4.0, 4.0);
  const Hausdorff h = hausdorff_distance(small.V, small.F, big.V, big.F);
  EXPECT_LE(h.a_to_b, kRounding);
  EXPECT_DOUBLE_EQ(h.b_to_a, 3 * std::sqrt(2.0));   // the corner (4, 4) to the corner (1, 1)
  EXPECT_DOUBLE_EQ(h.symmetric, h.b_to_a);
  EXPECT_DOUBLE_EQ(h.diagonal_b, 4 * std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(h.b_to_a_percent, 75.0);
}

TEST(Hausdorff, QuadsAreMeasuredAsTheirTwoTriangles) {
  const QuadArrays quads = quad_grid(4, 4, 2.0, 2.0);
  const TriangleArrays triangles = grid_rectangle(3, 5, 2.0, 2.0);
  const Hausdorff h = hausdorff_distance(quads.V, quads.Q, triangles.V, triangles.F);
  EXPECT_LE(h.symmetric, kRounding);
  QuadArrays lifted = quads;
  lifted.V(12, 2) = 0.5;   // the interior vertex (1, 1) lifted: it is a sample, exactly 0.5 off
  EXPECT_NEAR(hausdorff_distance(lifted.V, lifted.Q, triangles.V, triangles.F).a_to_b, 0.5, kRounding);
}

TEST(Hausdorff, MatchesBruteForceOnRandomMeshes) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (int trial = 0; trial < 4; ++trial) {
    TriangleArrays a = cube_surface(3 + trial, true), b = torus(10 + trial, 6, 0.8, 0.3);
    for (Eigen::Index i = 0; i < a.V.size(); ++i) a.V.data()[i] += u(rng);
    for (Eigen::Index i = 0; i < b.V.size(); ++i) b.V.data()[i] += u(rng);
    const Hausdorff h = hausdorff_distance(a.V, a.F, b.V, b.F);
    EXPECT_EQ(h.a_to_b, brute_force_one_sided(a.V, a.F, b.V, b.F));
    EXPECT_EQ(h.b_to_a, brute_force_one_sided(b.V, b.F, a.V, a.F));
    EXPECT_EQ(h.symmetric, std::max(h.a_to_b, h.b_to_a));
    EXPECT_GT(h.symmetric, 0.0);
  }
}

TEST(Hausdorff, LoopSubdividedBunnyIsSlightlyOff) {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  ASSERT_TRUE(test::read_triangles(test::shared_mesh("bunny.off"), V, F));
  const TriangleArrays fine = loop_subdivision(V, F, 1);
  const Hausdorff h = hausdorff_distance(fine.V, fine.F, V, F);
  EXPECT_GT(h.symmetric_percent, 0.0);
  EXPECT_LT(h.symmetric_percent, 1.0);
  EXPECT_GT(h.a_to_b, 0.0);
  EXPECT_GT(h.b_to_a, 0.0);
}

TEST(Hausdorff, SharedMeshesAreAtMostATranslationFromTheirTranslate) {
  // Every point p of a mesh has p + t on the translated copy, so each one-sided distance is at
  // most |t|; it is positive because no closed or bounded surface is invariant under translation.
  int measured = 0;
  for (const std::string& name : test::shared_mesh_names()) {
    Eigen::MatrixXd V;
    Eigen::MatrixXi F;
    if (!test::read_triangles(test::shared_mesh(name), V, F)) continue;
    const double diagonal = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
    const Eigen::RowVector3d t = Eigen::RowVector3d(0.3, -0.2, 0.1) * 0.01 * diagonal;
    const Eigen::MatrixXd moved = V.rowwise() + t;
    const Hausdorff h = hausdorff_distance(V, F, moved, F);
    EXPECT_GT(h.a_to_b, 0.0) << name;
    EXPECT_GT(h.b_to_a, 0.0) << name;
    EXPECT_LE(h.symmetric, t.norm() * (1 + 1e-12)) << name;
    EXPECT_LE(hausdorff_distance(V, F, V, F).symmetric, kRounding * diagonal) << name;
    ++measured;
  }
  EXPECT_GE(measured, 10);
}

TEST(Hausdorff, BadInputThrowsInputError) {
  const TriangleArrays a = grid_rectangle(2, 2, 1.0, 1.0);
  Eigen::MatrixXd point = a.V;
  point.setZero();
  EXPECT_THROW(hausdorff_distance(a.V, a.F, point, a.F), InputError);
  EXPECT_THROW(hausdorff_distance(a.V, Eigen::MatrixXi(0, 3), a.V, a.F), InputError);
  EXPECT_THROW(hausdorff_distance(a.V, a.F, a.V, a.F.leftCols(2)), InputError);
}

}  // namespace
}  // namespace rq
