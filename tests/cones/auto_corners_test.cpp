// Automatic corners: rectangle corners become valence 1, straight sides and circles stay regular.
#include "ricciquad/cones/cone_spec.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ricciquad/mesh/generators.h"

namespace rq {
namespace {

/// A disk of radius 1: a center vertex and `rings` rings of `6·ring` vertices each.
TriangleArrays polar_disk(int rings) {
  std::vector<Eigen::Vector3d> p{Eigen::Vector3d::Zero()};
  std::vector<int> start{0};
  for (int r = 1; r <= rings; ++r) {
    start.push_back(static_cast<int>(p.size()));
    for (int i = 0; i < 6 * r; ++i) {
      const double a = 2 * M_PI * i / (6 * r);
      p.emplace_back(r * std::cos(a) / rings, r * std::sin(a) / rings, 0.0);
    }
  }
  // Connect consecutive rings by walking both by angle, always advancing the one that lags.
  std::vector<Eigen::Vector3i> faces;
  for (int r = 1; r <= rings; ++r) {
    const int n_in = r == 1 ? 1 : 6 * (r - 1), n_out = 6 * r;
    int i = 0, o = 0;
    while (i < (r == 1 ? 0 : n_in) || o < n_out) {
      const auto in = [&](int k) { return r == 1 ? 0 : start[r - 1] + k % n_in; };
      const auto out = [&](int k) { return start[r] + k % n_out; };
      const bool advance_out = r == 1 || i >= n_in || (o < n_out && double(o + 1) / n_out <= double(i + 1) / n_in);
      if (advance_out) {
        faces.emplace_back(in(i), out(o), out(o + 1));
        ++o;
      } else {
        faces.emplace_back(in(i), out(o), in(i + 1));
        ++i;
      }
    }
  }
  TriangleArrays m;
  m.V.resize(static_cast<int>(p.size()), 3);
  for (std::size_t k = 0; k < p.size(); ++k) m.V.row(static_cast<int>(k)) = p[k].transpose();
  m.F.resize(static_cast<int>(faces.size()), 3);
  for (std::size_t k = 0; k < faces.size(); ++k) m.F.row(static_cast<int>(k)) = faces[k].transpose();
  return m;
}

TEST(AutoCorners, RectangleHasExactlyItsFourCornersOfValenceOne) {
  const TriangleArrays g = grid_rectangle(6, 3, 3.0, 1.5);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  const std::vector<Cone> c = auto_corners(m, g.V);
  ASSERT_EQ(c.size(), 4u);
  const int corner_ids[4] = {0, 6, 21, 27};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(c[i].vertex, corner_ids[i]);
    EXPECT_EQ(c[i].valence, 1);
    EXPECT_TRUE(c[i].boundary);
    EXPECT_EQ(c[i].position, Eigen::Vector3d(g.V.row(corner_ids[i]).transpose()));
  }
}

TEST(AutoCorners, CircleBoundaryHasNoCorners) {
  for (int rings : {1, 3, 8}) {
    const TriangleArrays d = polar_disk(rings);
    const Mesh m(static_cast<int>(d.V.rows()), d.F);
    ASSERT_EQ(m.nVertices() - m.nEdges() + m.nFaces(), 1);
    EXPECT_TRUE(auto_corners(m, d.V).empty()) << rings << " rings";
  }
}

TEST(AutoCorners, ReflexCornerOfAnLShapeHasValenceThree) {
  // L-shape: the 2×2 grid minus its upper-right unit square.
  const TriangleArrays g = grid_rectangle(2, 2, 2.0, 2.0);
  Eigen::MatrixXi F(6, 3);
  int k = 0;
  for (int f = 0; f < g.F.rows(); ++f) {
    const Eigen::Vector3d c = (g.V.row(g.F(f, 0)) + g.V.row(g.F(f, 1)) + g.V.row(g.F(f, 2))).transpose() / 3;
    if (!(c.x() > 1 && c.y() > 1)) F.row(k++) = g.F.row(f);
  }
  Eigen::MatrixXd V = g.V.topRows(8);   // drops vertex 8 = (2, 2), used only by the removed square
  const Mesh m(8, F);
  const std::vector<Cone> c = auto_corners(m, V);
  ASSERT_EQ(c.size(), 6u);
  int reflex = 0;
  for (const Cone& x : c) {
    if (x.vertex == 4) {
      EXPECT_EQ(x.valence, 3);
      ++reflex;
    } else {
      EXPECT_EQ(x.valence, 1);
    }
  }
  EXPECT_EQ(reflex, 1);
}

}  // namespace
}  // namespace rq

namespace rq {
namespace {

TEST(BoundaryFeatures, RectangleCornersLeftStraightAreFeatures) {
  const TriangleArrays g = grid_rectangle(6, 3, 3.0, 1.5);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  VertexData<int> valence(m.nVertices(), 4);
  for (int v = 0; v < m.nVertices(); ++v)
    if (m.isBoundary(Vertex{v})) valence[v] = 2;   // "corners": "none"
  EXPECT_EQ(boundary_features(m, g.V, valence), (std::vector<int>{0, 6, 21, 27}));
  for (int v : {0, 6, 21, 27}) valence[v] = 1;      // prescribed as corners: nothing is bent
  EXPECT_TRUE(boundary_features(m, g.V, valence).empty());
}

}  // namespace
}  // namespace rq
