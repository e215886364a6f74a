// Intrinsic Delaunay flips: the Delaunay test, Ptolemy lengths, flip_to_delaunay, the flip-invariant energy.
#include "ricciquad/conformal/delaunay_flips.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ricciquad/conformal/conformal_energy.h"
#include "ricciquad/conformal/conformal_lengths.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"
#include "bad_triangulations.h"

namespace rq {
namespace {

/// The two triangles (i, j, k) = (0, 1, 2) and (j, i, l) = (1, 0, 3) with vertices V.
Mesh quad_mesh() {
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 1, 0, 3;
  return Mesh(4, F);
}

Edge diagonal_of(const Mesh& m) {
  for (int e = 0; e < m.nEdges(); ++e)
    if (!m.isBoundary(Edge{e})) return Edge{e};
  return Edge{-1};
}

/// Four points on the unit circle, i and j opposite-ish, k and l on either side of ij.
Eigen::MatrixXd cocircular_quad() {
  Eigen::MatrixXd V(4, 3);
  const double angles[4] = {-2.6, 0.4, 1.9, -1.3};   // i, j, k (left of i→j), l (right)
  for (int a = 0; a < 4; ++a) V.row(a) << std::cos(angles[a]), std::sin(angles[a]), 0;
  return V;
}

TEST(DelaunayFlips, LawOfCosinesAndItsExtension) {
  EXPECT_NEAR(law_of_cosines(5, 3, 4), 0.0, 1e-15);                  // right angle opposite 5
  EXPECT_NEAR(law_of_cosines(1, 1, 1), 0.5, 1e-15);                  // equilateral
  EXPECT_LT(law_of_cosines(3, 1, 1), -1.0);                          // broken triangle inequality
  EXPECT_NEAR(law_of_cosines(1e-200 * 5, 1e-200 * 3, 1e-200 * 4), 0.0, 1e-15);   // scale-free
}

TEST(DelaunayFlips, PtolemyLengthOfACocircularQuadIsItsEuclideanDiagonal) {
  const Eigen::MatrixXd V = cocircular_quad();
  auto d = [&](int a, int b) { return (V.row(a) - V.row(b)).norm(); };
  EXPECT_NEAR(ptolemy_length(d(0, 1), d(1, 2), d(2, 0), d(0, 3), d(3, 1)), d(2, 3), 1e-14);
  // The unit square: both diagonals √2.
  EXPECT_NEAR(ptolemy_length(std::sqrt(2.0), 1, 1, 1, 1), std::sqrt(2.0), 1e-15);
}

TEST(DelaunayFlips, ALongDiagonalIsFlippedAndRecorded) {
  Mesh m = quad_mesh();
  Eigen::MatrixXd V(4, 3);
  V << 0, 0, 0, 4, 0, 0, 2, 0.3, 0, 2, -0.3, 0;   // ij long, k and l close to its middle
  EdgeData<double> base = edge_lengths(m, V);
  const Edge e = diagonal_of(m);
  EXPECT_FALSE(is_delaunay_edge(m, base, e));
  FlipHistory history;
  EXPECT_EQ(flip_to_delaunay(m, base, Eigen::VectorXd::Zero(4), history), 1);
  ASSERT_EQ(history.flips.size(), 1u);
  EXPECT_TRUE(is_delaunay_edge(m, base, e));
  const FlipRecord& r = history.flips[0];
  EXPECT_NEAR(r.ij, 4.0, 1e-15);
  EXPECT_NEAR(base[e], r.kl, 0);
  EXPECT_NEAR(r.kl, ptolemy_length(r.ij, r.jk, r.ki, r.il, r.lj), 0);
  // The Ptolemy diagonal is not the Euclidean one (0.6): the flip changes the metric conformally.
  EXPECT_GT(r.kl, 0.6);
}

TEST(DelaunayFlips, ScalingDoesNotChangeWhichEdgesAreDelaunayForAUniformScale) {
  const TriangleArrays g = test::randomly_flipped(cube_surface(5, true), 0.3, 7);
  Mesh a(static_cast<int>(g.V.rows()), g.F), b = a;
  EdgeData<double> la = edge_lengths(a, g.V), lb = la;
  FlipHistory ha, hb;
  const int flips = flip_to_delaunay(a, la, Eigen::VectorXd::Zero(a.nVertices()), ha);
  EXPECT_GT(flips, 0);
  EXPECT_EQ(flip_to_delaunay(b, lb, Eigen::VectorXd::Constant(b.nVertices(), 3.0), hb), flips);
  EXPECT_EQ(a.faces(), b.faces());
  for (int e = 0; e < a.nEdges(); ++e) EXPECT_TRUE(is_delaunay_edge(a, la, Edge{e}));
}

TEST(DelaunayFlips, EveryEdgeIsDelaunayAfterFlippingAScaledMetric) {
  const TriangleArrays g = test::randomly_flipped(cube_surface(6, true), 0.2, 3);
  Mesh m(static_cast<int>(g.V.rows()), g.F);
  EdgeData<double> base = edge_lengths(m, g.V);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> scale(-0.5, 0.5);
  Eigen::VectorXd u(m.nVertices());
  for (int v = 0; v < m.nVertices(); ++v) u[v] = scale(random);
  FlipHistory history;
  EXPECT_GT(flip_to_delaunay(m, base, u, history), 0);
  const EdgeData<double> lengths = conformal_lengths(m, base, u);
  // Every edge that Mesh::flip can turn is Delaunay; those it refuses (at a vertex of degree 2, whose
  // flip would make a loop edge) keep their triangles.
  int refused = 0;
  for (int e = 0; e < m.nEdges(); ++e) {
    Mesh copy = m;
    if (copy.flip(Edge{e})) {
      EXPECT_TRUE(is_delaunay_edge(m, lengths, Edge{e}, 1e-10)) << e;
    } else if (!m.isBoundary(Edge{e})) {
      ++refused;
    }
  }
  EXPECT_LT(refused, m.nEdges() / 10);
  // Its triangles are proper (a Delaunay triangulation of a decorated surface has no others,
  // Springborn 2020).
  for (int f = 0; f < m.nFaces(); ++f) {
    double l[3];
    for (int k = 0; k < 3; ++k) l[k] = lengths[m.edge(m.halfedge(m.corner(Face{f}, k)))];
    EXPECT_GT(triangle_area(l[0], l[1], l[2]), 0) << f;
  }
}

// The energy plus flip_invariant_offset is the same on both triangulations of a quadrilateral
// that is cocircular in the metric at u (where the Delaunay triangulation changes): base lengths
// whose scaling by u is a cyclic quadrilateral.
TEST(DelaunayFlips, TheOffsetMakesTheEnergyFlipInvariant) {
  const Eigen::MatrixXd V = cocircular_quad();
  Mesh m = quad_mesh();
  const Eigen::Vector4d u(0.3, -0.7, 1.1, 0.2);
  EdgeData<double> base = edge_lengths(m, V);
  for (int e = 0; e < m.nEdges(); ++e) {
    const Halfedge h = m.halfedge(Edge{e});
    base[e] *= std::exp(-0.5 * (u[m.tail(h).idx] + u[m.head(h).idx]));
  }
  VertexData<double> targets(4);
  for (int v = 0; v < 4; ++v) targets[v] = 0.5 + v;   // any targets: their term does not see the flip
  auto energy = [&] {
    const EdgeData<double> l = conformal_lengths(m, base, u);
    return conformal_energy(m, l, corner_angles(m, l), targets, u) + flip_invariant_offset(m, base);
  };
  const double before = energy();
  FlipHistory history;
  ASSERT_TRUE(ptolemy_flip(m, base, diagonal_of(m), history));
  EXPECT_NEAR(conformal_lengths(m, base, u)[diagonal_of(m)], (V.row(2) - V.row(3)).norm(), 1e-14);
  EXPECT_NEAR(energy(), before, 1e-12 * std::abs(before) + 1e-12);
  // Without the offset the energies differ by 2π·log(l⁰_kl / l⁰_ij).
  const FlipRecord& r = history.flips[0];
  EXPECT_GT(std::abs(std::log(r.kl / r.ij)), 0.1);
}

}  // namespace
}  // namespace rq
