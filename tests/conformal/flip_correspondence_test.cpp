// The map back through Ptolemy flips: identity on cocircular quads, continuity, vertices fixed.
#include "ricciquad/conformal/flip_correspondence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ricciquad/conformal/ricci_flow.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"
#include "bad_triangulations.h"

namespace rq {
namespace {

Mesh quad_mesh() {
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 1, 0, 3;   // (i, j, k) and (j, i, l)
  return Mesh(4, F);
}

Edge diagonal_of(const Mesh& m) {
  for (int e = 0; e < m.nEdges(); ++e)
    if (!m.isBoundary(Edge{e})) return Edge{e};
  return Edge{-1};
}

/// The point of face f of (mesh, V) with barycentric coordinates bary.
Eigen::Vector3d position(const Mesh& mesh, const Eigen::MatrixXd& V, const FacePoint& p) {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) x += p.bary[k] * V.row(mesh.vertex(Face{p.face}, k).idx).transpose();
  return x;
}

std::vector<FacePoint> random_points(const Mesh& mesh, int per_face, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.01, 1.0);
  std::vector<FacePoint> points;
  for (int f = 0; f < mesh.nFaces(); ++f)
    for (int n = 0; n < per_face; ++n) {
      const Eigen::Vector3d w(unit(random), unit(random), unit(random));
      points.push_back({f, w / w.sum()});
    }
  return points;
}

// On four cocircular points Ptolemy's length is the Euclidean diagonal, both triangulations are
// triangulations of the same planar quadrilateral, and the map is the identity.
TEST(FlipCorrespondence, IdentityOnACocircularQuad) {
  Eigen::MatrixXd V(4, 3);
  const double angles[4] = {-2.6, 0.4, 1.9, -1.3};
  for (int a = 0; a < 4; ++a) V.row(a) << std::cos(angles[a]), std::sin(angles[a]), 0;
  const Mesh input = quad_mesh();
  Mesh m = input;
  EdgeData<double> base = edge_lengths(m, V);
  FlipHistory history;
  ASSERT_TRUE(ptolemy_flip(m, base, diagonal_of(m), history));
  const std::vector<FacePoint> points = random_points(m, 20, 1);
  const std::vector<FacePoint> mapped = map_through_flips(m, history, Eigen::VectorXd::Zero(4), points);
  ASSERT_EQ(mapped.size(), points.size());
  for (std::size_t p = 0; p < points.size(); ++p) {
    EXPECT_LE((position(input, V, mapped[p]) - position(m, V, points[p])).norm(), 1e-12) << p;
    EXPECT_GE(mapped[p].bary.minCoeff(), 0);
    EXPECT_NEAR(mapped[p].bary.sum(), 1.0, 1e-14);
  }
}

// A flipped flow on a badly triangulated sphere: every final vertex maps onto its input vertex,
// and the two faces beside an edge map its points to the same point of the input (continuity).
TEST(FlipCorrespondence, AFlippedFlowMapsContinuouslyOntoTheInput) {
  const TriangleArrays g = test::randomly_flipped(cube_surface(6, true), 0.2, 11);
  const Mesh input(static_cast<int>(g.V.rows()), g.F);
  VertexData<double> targets(static_cast<std::size_t>(input.nVertices()), 2 * M_PI);
  for (int s = 0; s < 8; ++s) {   // valence-3 cones at the vertices nearest the cube's corners
    const Eigen::RowVector3d c((s & 1) ? 1 : -1, (s & 2) ? 1 : -1, (s & 4) ? 1 : -1);
    Eigen::Index nearest;
    (g.V.rowwise() - c.normalized()).rowwise().squaredNorm().minCoeff(&nearest);
    targets[static_cast<int>(nearest)] = 1.5 * M_PI;
  }
  const DelaunayConeMetric d = delaunay_ricci_flow(input, edge_lengths(input, g.V), targets);
  ASSERT_GT(d.metric.flips, 0);
  Eigen::VectorXd u(input.nVertices());
  for (int v = 0; v < input.nVertices(); ++v) u[v] = d.metric.u[v];

  std::vector<FacePoint> corners, on_edges;
  std::vector<int> corner_vertex;
  for (int f = 0; f < d.mesh.nFaces(); ++f)
    for (int k = 0; k < 3; ++k) {
      corners.push_back({f, Eigen::Vector3d::Unit(k)});
      corner_vertex.push_back(d.mesh.vertex(Face{f}, k).idx);
    }
  for (int e = 0; e < d.mesh.nEdges(); ++e) {
    const Halfedge h = d.mesh.halfedge(Edge{e}), t = d.mesh.twin(h);
    for (const double s : {0.2, 0.5, 0.9}) {   // the point at s from tail(h) towards head(h), seen from both faces
      Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
      a[h.idx % 3] = 1 - s, a[(h.idx + 1) % 3] = s;
      b[t.idx % 3] = s, b[(t.idx + 1) % 3] = 1 - s;
      on_edges.push_back({d.mesh.face(h).idx, a});
      on_edges.push_back({d.mesh.face(t).idx, b});
    }
  }
  const std::vector<FacePoint> mapped_corners = map_through_flips(d.mesh, d.history, u, corners);
  for (std::size_t c = 0; c < corners.size(); ++c)
    EXPECT_LE((position(input, g.V, mapped_corners[c]) - g.V.row(corner_vertex[c]).transpose()).norm(), 1e-9) << c;
  const std::vector<FacePoint> mapped = map_through_flips(d.mesh, d.history, u, on_edges);
  double worst = 0;
  for (std::size_t p = 0; p < mapped.size(); p += 2)
    worst = std::max(worst, (position(input, g.V, mapped[p]) - position(input, g.V, mapped[p + 1])).norm());
  EXPECT_LE(worst, 1e-9);
}

}  // namespace
}  // namespace rq
