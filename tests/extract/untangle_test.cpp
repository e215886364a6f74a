// Tests of untangle_quads on a planar grid with a vertex pushed until its quads fold.
#include "ricciquad/extract/untangle.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "ricciquad/mesh/generators.h"
#include "ricciquad/metrics/quad_quality.h"

namespace rq {
namespace {

/// The unit square as 20×20 squares of two triangles, and an n×n quad grid on it with its
/// vertices located on those triangles.
struct Fixture {
  TriangleArrays surface = grid_rectangle(20, 20, 1, 1);
  Mesh mesh{static_cast<int>(surface.V.rows()), surface.F};
  QuadMesh quads;

  SurfacePoint locate(double x, double y) const {
    for (int f = 0; f < surface.F.rows(); ++f) {
      const Eigen::Vector2d a = surface.V.row(surface.F(f, 0)).head<2>(), b = surface.V.row(surface.F(f, 1)).head<2>(),
                            c = surface.V.row(surface.F(f, 2)).head<2>();
      const Eigen::Vector3d w = barycentric(a, b, c, Eigen::Vector2d(x, y));
      if (w.minCoeff() >= -1e-12) return face_point(f, face_vertex_indices(mesh, f), w.cwiseMax(0.0) / w.cwiseMax(0.0).sum());
    }
    ADD_FAILURE() << "no face holds (" << x << ", " << y << ")";
    return {};
  }
  void move(int v, double x, double y) {
    quads.points[static_cast<std::size_t>(v)] = locate(x, y);
    quads.V.row(v) = surface_position(quads.points[static_cast<std::size_t>(v)], surface.V).transpose();
  }
  explicit Fixture(int n) {
    quads.V.resize((n + 1) * (n + 1), 3);
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        quads.points.push_back({});
        move(j * (n + 1) + i, double(i) / n, double(j) / n);
      }
    quads.Q.resize(n * n, 4);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        quads.Q.row(j * n + i) << j * (n + 1) + i, j * (n + 1) + i + 1, (j + 1) * (n + 1) + i + 1, (j + 1) * (n + 1) + i;
  }
  int inverted() const { return quad_quality(quads.V, quads.Q, quad_surface_normals(quads, mesh, surface.V)).inverted; }
};

TEST(UntangleQuads, UnfoldsAPushedVertexAndMovesOnlyFreeOnes) {
  Fixture f(5);
  f.move(2 * 6 + 2, 0.63, 0.61);   // vertex (2, 2) past its neighbour diagonal (3, 3)
  ASSERT_GT(f.inverted(), 0);
  const Eigen::MatrixXd before = f.quads.V;
  const Untangling u = untangle_quads(f.quads, f.mesh, f.surface.V, f.surface.F);
  EXPECT_GT(u.inverted_before, 0);
  EXPECT_EQ(u.inverted_after, 0);
  EXPECT_EQ(f.inverted(), 0);
  EXPECT_GE(u.moved_vertices, 1);
  for (int j = 0; j <= 5; ++j)
    for (int i = 0; i <= 5; ++i)
      if (i == 0 || j == 0 || i == 5 || j == 5) { EXPECT_EQ(f.quads.V.row(j * 6 + i), before.row(j * 6 + i)) << i << "," << j; }
  for (int v = 0; v < f.quads.V.rows(); ++v) {   // still on the surface (z = 0, inside the square)
    EXPECT_EQ(f.quads.V(v, 2), 0);
    EXPECT_GE(f.quads.V.row(v).head<2>().minCoeff(), 0);
    EXPECT_LE(f.quads.V.row(v).head<2>().maxCoeff(), 1);
  }
}

TEST(UntangleQuads, LeavesSingularVerticesWhereTheyAre) {
  Fixture f(5);
  f.move(2 * 6 + 2, 0.63, 0.61);
  f.quads.singular_vertices = {2 * 6 + 2};   // the pushed vertex may not move: its neighbours must
  const Eigen::RowVector3d pinned = f.quads.V.row(2 * 6 + 2);
  const Untangling u = untangle_quads(f.quads, f.mesh, f.surface.V, f.surface.F);
  EXPECT_EQ(f.quads.V.row(2 * 6 + 2), pinned);
  EXPECT_LE(u.inverted_after, u.inverted_before);
  EXPECT_EQ(u.inverted_after, f.inverted());
}

TEST(UntangleQuads, RaisesSliversAboveTheTarget) {
  Fixture f(4);
  f.move(1 * 5 + 1, 0.37, 0.36);   // quad (1, 1) gets a corner of almost 180°, not folded
  const auto min_jacobian = [&] {
    return quad_quality(f.quads.V, f.quads.Q, quad_surface_normals(f.quads, f.mesh, f.surface.V)).min_scaled_jacobian;
  };
  ASSERT_EQ(f.inverted(), 0);
  ASSERT_LT(min_jacobian(), 0.3);
  const Untangling u = untangle_quads(f.quads, f.mesh, f.surface.V, f.surface.F);
  EXPECT_EQ(u.inverted_before, 0);
  EXPECT_GT(u.below_target_before, 0);
  EXPECT_EQ(u.below_target_after, 0);
  EXPECT_GT(min_jacobian(), 0.3);
}

TEST(UntangleQuads, AMeshAboveTheTargetIsLeftExactlyAsItIs) {
  Fixture f(4);
  f.move(1 * 5 + 1, 0.3, 0.2);   // distorted but not folded
  ASSERT_EQ(f.inverted(), 0);
  const Eigen::MatrixXd before = f.quads.V;
  const Untangling u = untangle_quads(f.quads, f.mesh, f.surface.V, f.surface.F);
  EXPECT_EQ(u.inverted_before, 0);
  EXPECT_EQ(u.moved_vertices, 0);
  EXPECT_EQ(f.quads.V, before);
}

}  // namespace
}  // namespace rq
