// Cotangent-formula Jacobian of corner angles against central finite differences.
#include "ricciquad/seamless/angle_jacobian.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {
namespace {

Eigen::VectorXd angles_at(const Mesh& mesh, const Eigen::VectorXd& lambda) {
  EdgeData<double> l(static_cast<std::size_t>(lambda.size()));
  for (int e = 0; e < lambda.size(); ++e) l[e] = std::exp(lambda[e]);
  const CornerData<double> a = corner_angles(mesh, l);
  return Eigen::Map<const Eigen::VectorXd>(a.raw().data(), static_cast<Eigen::Index>(a.size()));
}

TEST(AngleJacobian, MatchesFiniteDifferences) {
  const TriangleArrays t = torus(12, 7, 2.0, 0.8);
  const Mesh mesh(static_cast<int>(t.V.rows()), t.F);
  const EdgeData<double> l = edge_lengths(mesh, t.V);
  Eigen::VectorXd lambda(mesh.nEdges());
  for (int e = 0; e < mesh.nEdges(); ++e) lambda[e] = std::log(l[e]);
  const Eigen::SparseMatrix<double> J = corner_angle_jacobian(mesh, l);
  ASSERT_EQ(J.rows(), mesh.nCorners());
  ASSERT_EQ(J.cols(), mesh.nEdges());
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd direction = Eigen::VectorXd::Random(mesh.nEdges());
    const double h = 1e-6;
    const Eigen::VectorXd fd = (angles_at(mesh, lambda + h * direction) - angles_at(mesh, lambda - h * direction)) / (2 * h);
    EXPECT_LT((J * direction - fd).cwiseAbs().maxCoeff(), 1e-7);
  }
}

TEST(AngleJacobian, UniformScalingAndAngleSumsAreInvariant) {
  const TriangleArrays g = grid_rectangle(4, 3, 1.0, 0.7);
  const Mesh mesh(static_cast<int>(g.V.rows()), g.F);
  const Eigen::SparseMatrix<double> J = corner_angle_jacobian(mesh, edge_lengths(mesh, g.V));
  EXPECT_LT((J * Eigen::VectorXd::Ones(mesh.nEdges())).cwiseAbs().maxCoeff(), 1e-13);
  // The three angles of a triangle always sum to π, so their derivatives cancel.
  for (int f = 0; f < mesh.nFaces(); ++f) {
    const Eigen::RowVectorXd sum = J.row(3 * f) + J.row(3 * f + 1) + J.row(3 * f + 2);
    EXPECT_LT(sum.cwiseAbs().maxCoeff(), 1e-13);
  }
}

}  // namespace
}  // namespace rq
