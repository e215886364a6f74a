// Least-squares spreading of closure errors: gauge offsets vanish, a vertex's defect is shared.
#include "ricciquad/layout/closure_least_squares.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "flat_meshes.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {
namespace {

CutGraph no_cut(const Mesh& mesh) { return {EdgeData<char>(static_cast<std::size_t>(mesh.nEdges()), 0)}; }

/// Direction of every interior halfedge from per-corner planar positions.
std::vector<double> directions(const Mesh& mesh, const std::vector<Eigen::Vector2d>& corner_xy) {
  std::vector<double> d(static_cast<std::size_t>(mesh.nInteriorHalfedges()));
  for (int h = 0; h < mesh.nInteriorHalfedges(); ++h) {
    const Eigen::Vector2d e = corner_xy[mesh.next(Halfedge{h}).idx] - corner_xy[h];
    d[h] = std::atan2(e.y(), e.x());
  }
  return d;
}

/// Mismatch of each non-cut interior edge: direction(twin) − direction(h) − π, wrapped.
std::vector<double> mismatches(const Mesh& mesh, const std::vector<double>& d) {
  std::vector<double> m;
  for (int e = 0; e < mesh.nEdges(); ++e) {
    if (mesh.isBoundary(Edge{e})) continue;
    const Halfedge h = mesh.halfedge(Edge{e});
    m.push_back(std::remainder(d[mesh.twin(h).idx] - d[h.idx] - M_PI, 2 * M_PI));
  }
  return m;
}

std::vector<Eigen::Vector2d> grid_corners(const Mesh& mesh, const TriangleArrays& g) {
  std::vector<Eigen::Vector2d> xy;
  for (int c = 0; c < mesh.nCorners(); ++c) xy.push_back(g.V.row(mesh.vertex(Corner{c}).idx).head<2>().transpose());
  return xy;
}

TEST(ClosureLeastSquares, PerFaceRotationOffsetsAreRemovedCompletely) {
  const TriangleArrays g = grid_rectangle(4, 3, 2.0, 1.5);
  const Mesh mesh(static_cast<int>(g.V.rows()), g.F);
  std::vector<double> d = directions(mesh, grid_corners(mesh, g));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> offset(-1e-3, 1e-3);
  for (int f = 1; f < mesh.nFaces(); ++f) {   // face 0 is the fixed root
    const double a = offset(rng);
    for (int k = 0; k < 3; ++k) d[3 * f + k] += a;
  }
  balance_face_rotations(mesh, no_cut(mesh), 0, d);
  for (double m : mismatches(mesh, d)) EXPECT_LT(std::abs(m), 1e-12);
  const std::vector<double> exact = directions(mesh, grid_corners(mesh, g));
  for (int h = 0; h < mesh.nInteriorHalfedges(); ++h) EXPECT_LT(std::abs(std::remainder(d[h] - exact[h], 2 * M_PI)), 1e-12);
}

TEST(ClosureLeastSquares, DefectAroundAVertexIsSharedByItsFan) {
  // One ring of m triangles around a cone of angle 2π(1 + δ), directions from the unwrapped fan:
  // only the dual edge closing the ring mismatches (by 2πδ) before, every one by 2πδ/m after.
  const int m = 12;
  const double delta = 1e-6;
  const test::FlatMesh fan = test::cone_fan(m, 1, 2 * M_PI * (1 + delta));
  std::vector<Eigen::Vector2d> xy;
  const double step = 2 * M_PI * (1 + delta) / m;
  for (int j = 0; j < m; ++j) {
    xy.push_back(Eigen::Vector2d::Zero());
    xy.push_back(Eigen::Vector2d(std::cos(j * step), std::sin(j * step)));
    xy.push_back(Eigen::Vector2d(std::cos((j + 1) * step), std::sin((j + 1) * step)));
  }
  std::vector<double> d = directions(fan.mesh, xy);
  double before = 0;
  for (double x : mismatches(fan.mesh, d)) before = std::max(before, std::abs(x));
  EXPECT_NEAR(before, 2 * M_PI * delta, 1e-14);   // a few roundings of angles near 2π
  EXPECT_EQ(max_direction_mismatch(fan.mesh, no_cut(fan.mesh), d), before);
  balance_face_rotations(fan.mesh, no_cut(fan.mesh), 0, d);
  for (double x : mismatches(fan.mesh, d)) EXPECT_NEAR(std::abs(x), 2 * M_PI * delta / m, 1e-14);
  EXPECT_NEAR(max_direction_mismatch(fan.mesh, no_cut(fan.mesh), d), 2 * M_PI * delta / m, 1e-14);
}

TEST(ClosureLeastSquares, ConsistentEdgeVectorsRestoreThePositions) {
  const TriangleArrays g = grid_rectangle(4, 4, 1.0, 1.0);
  const Mesh mesh(static_cast<int>(g.V.rows()), g.F);
  const CutVertices cv = cut_vertices(mesh, no_cut(mesh));
  ASSERT_EQ(cv.count, mesh.nVertices());   // without a cut, cut vertex ids are vertex indices in order
  const std::vector<double> d = directions(mesh, grid_corners(mesh, g));
  const EdgeData<double> lengths = edge_lengths(mesh, g.V);
  std::vector<Eigen::Vector2d> positions(static_cast<std::size_t>(cv.count));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> noise(-0.01, 0.01);
  for (int c = 0; c < mesh.nCorners(); ++c) positions[cv.id[c]] = g.V.row(mesh.vertex(Corner{c}).idx).head<2>().transpose();
  const std::vector<Eigen::Vector2d> exact = positions;
  const int pinned = cv.id[0];
  for (int i = 0; i < cv.count; ++i)
    if (i != pinned) positions[i] += Eigen::Vector2d(noise(rng), noise(rng));
  least_squares_positions(mesh, cv, lengths, d, pinned, positions);
  // The solve stops at a relative residual of 1e-6: the perturbation must shrink by far more than 1e5.
  EXPECT_EQ(positions[pinned], exact[pinned]);
  for (int i = 0; i < cv.count; ++i) EXPECT_LT((positions[i] - exact[i]).norm(), 1e-5 * 0.01) << "cut vertex " << i;
}

}  // namespace
}  // namespace rq
