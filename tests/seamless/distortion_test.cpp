// Conformal distortion: identity, similarity, stretch and mirror maps with known σ1/σ2.
#include "ricciquad/seamless/distortion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ricciquad/mesh/generators.h"

namespace rq {
namespace {

/// A layout that maps every corner through the 2×2 matrix A applied to its vertex's xy.
Layout affine_layout(const Mesh& mesh, const Eigen::MatrixXd& V, const Eigen::Matrix2d& A) {
  Layout layout;
  layout.uv = CornerData<Eigen::Vector2d>(static_cast<std::size_t>(mesh.nCorners()), Eigen::Vector2d::Zero());
  for (int c = 0; c < mesh.nCorners(); ++c) {
    const int v = mesh.vertex(Corner{c}).idx;
    layout.uv[c] = A * Eigen::Vector2d(V(v, 0), V(v, 1));
  }
  return layout;
}

TEST(Distortion, SimilarityIsConformal) {
  const TriangleArrays g = grid_rectangle(6, 4, 1.5, 1.0);
  const Mesh mesh(static_cast<int>(g.V.rows()), g.F);
  Eigen::Matrix2d A;
  A << 0.6, -1.7, 1.7, 0.6;   // rotation and scale
  const Distortion d = conformal_distortion(mesh, g.V, affine_layout(mesh, g.V, A));
  EXPECT_NEAR(d.mean, 1.0, 1e-12);
  EXPECT_NEAR(d.max, 1.0, 1e-12);
  EXPECT_EQ(d.inverted, 0);
  EXPECT_EQ(d.degenerate, 0);
}

TEST(Distortion, StretchGivesItsRatio) {
  const TriangleArrays g = grid_rectangle(3, 5, 1.0, 2.0);
  const Mesh mesh(static_cast<int>(g.V.rows()), g.F);
  const Distortion d = conformal_distortion(mesh, g.V, affine_layout(mesh, g.V, Eigen::Vector2d(3.0, 0.5).asDiagonal()));
  EXPECT_NEAR(d.mean, 6.0, 1e-12);
  EXPECT_NEAR(d.max, 6.0, 1e-12);
  EXPECT_EQ(d.inverted, 0);
}

TEST(Distortion, MirrorInvertsEveryTriangle) {
  const TriangleArrays g = grid_rectangle(2, 2, 1.0, 1.0);
  const Mesh mesh(static_cast<int>(g.V.rows()), g.F);
  const Distortion d = conformal_distortion(mesh, g.V, affine_layout(mesh, g.V, Eigen::Vector2d(-1.0, 1.0).asDiagonal()));
  EXPECT_EQ(d.inverted, mesh.nFaces());
}

TEST(Distortion, ThreeDimensionalInputUsesItsOwnPlane) {
  // The grid tilted rigidly into 3D keeps its shape: its xy layout is isometric, while the
  // projection of the tilted grid onto the xy plane shrinks it by cos(tilt) across the tilt axis.
  const TriangleArrays g = grid_rectangle(4, 4, 1.0, 1.0);
  const Mesh mesh(static_cast<int>(g.V.rows()), g.F);
  const double tilt = 0.5;
  Eigen::MatrixXd V3 = g.V;
  for (int v = 0; v < V3.rows(); ++v) V3.row(v) << g.V(v, 0), g.V(v, 1) * std::cos(tilt), g.V(v, 1) * std::sin(tilt);
  const Distortion rigid = conformal_distortion(mesh, V3, affine_layout(mesh, g.V, Eigen::Matrix2d::Identity()));
  EXPECT_NEAR(rigid.max, 1.0, 1e-12);
  const Distortion projected = conformal_distortion(mesh, V3, affine_layout(mesh, V3, Eigen::Matrix2d::Identity()));
  EXPECT_NEAR(projected.mean, 1.0 / std::cos(tilt), 1e-12);
  EXPECT_NEAR(projected.max, 1.0 / std::cos(tilt), 1e-12);
}

}  // namespace
}  // namespace rq
