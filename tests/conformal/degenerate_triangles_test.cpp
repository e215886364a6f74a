// Degenerate-triangle detection names the face and the cone to refine around.
#include "ricciquad/conformal/degenerate_triangles.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {
namespace {

TEST(DegenerateTriangles, HealthyMetricPasses) {
  const TriangleArrays g = torus(6, 4, 2.0, 0.7);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  const VertexData<double> t(static_cast<std::size_t>(m.nVertices()), 2 * M_PI);
  EXPECT_NO_THROW(require_nondegenerate_triangles(m, corner_angles(m, edge_lengths(m, g.V)), t));
}

TEST(DegenerateTriangles, BrokenTriangleInequalityNamesFaceAndCone) {
  const TriangleArrays g = torus(6, 4, 2.0, 0.7);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  EdgeData<double> l = edge_lengths(m, g.V);
  const int f = 7;
  const Halfedge h = m.halfedge(Face{f});
  l[m.edge(h)] = l[m.edge(m.next(h))] + l[m.edge(m.prev(h))] + 0.1;   // angles 0, 0, π
  VertexData<double> t(static_cast<std::size_t>(m.nVertices()), 2 * M_PI);
  const int cone = m.tail(h).idx;   // in both faces of the broken edge
  t[cone] = 3 * M_PI;
  try {
    require_nondegenerate_triangles(m, corner_angles(m, l), t);
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    const std::string msg = e.what();
    const int other = m.face(m.twin(h)).idx;   // the broken edge degenerates both its faces
    EXPECT_TRUE(msg.find("face " + std::to_string(f) + " ") != std::string::npos ||
                msg.find("face " + std::to_string(other) + " ") != std::string::npos)
        << msg;
    EXPECT_NE(msg.find("near vertex " + std::to_string(cone)), std::string::npos) << msg;
  }
}

TEST(DegenerateTriangles, WithoutAConeNamesTheFlattenedCorner) {
  const TriangleArrays g = torus(6, 4, 2.0, 0.7);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  EdgeData<double> l = edge_lengths(m, g.V);
  const Halfedge h = m.halfedge(Face{3});
  l[m.edge(h)] = l[m.edge(m.next(h))] + l[m.edge(m.prev(h))] + 0.1;   // angle π opposite h
  const VertexData<double> t(static_cast<std::size_t>(m.nVertices()), 2 * M_PI);
  try {
    require_nondegenerate_triangles(m, corner_angles(m, l), t);
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    const std::string msg = e.what();
    // Both faces of the edge collapse, each with its angle π at the vertex opposite the edge.
    const int a = m.tail(m.prev(h)).idx, b = m.tail(m.prev(m.twin(h))).idx;
    EXPECT_TRUE(msg.find("near vertex " + std::to_string(a) + " ") != std::string::npos ||
                msg.find("near vertex " + std::to_string(b) + " ") != std::string::npos)
        << msg;
  }
}

TEST(DegenerateTriangles, FlattenedCornersAreTheWidestOfEachBrokenFace) {
  const TriangleArrays g = torus(6, 4, 2.0, 0.7);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  EdgeData<double> l = edge_lengths(m, g.V);
  EXPECT_TRUE(flattened_corners(m, corner_angles(m, l)).empty());
  const Halfedge h = m.halfedge(Face{3}), t = m.twin(h);
  l[m.edge(h)] = l[m.edge(m.next(h))] + l[m.edge(m.prev(h))] + l[m.edge(m.next(t))] + l[m.edge(m.prev(t))];
  const std::vector<Corner> flat = flattened_corners(m, corner_angles(m, l));
  ASSERT_EQ(flat.size(), 2u);   // both faces of the stretched edge, each flat opposite it
  const int a = m.corner(m.prev(h)).idx, b = m.corner(m.prev(m.twin(h))).idx;   // listed by face
  EXPECT_EQ(std::minmax(flat[0].idx, flat[1].idx), std::minmax(a, b));
}

TEST(DegenerateTriangles, MarginFollowsTheLawOfSines) {
  // Equilateral: sides 1, 1, 1, margin (1 + 1 − 1) / 3.
  EXPECT_NEAR(triangle_margin(M_PI / 3, M_PI / 3, M_PI / 3), 1.0 / 3.0, 1e-15);
  // Right isosceles: sides 1, 1, √2: (2 − √2) / (2 + √2).
  EXPECT_NEAR(triangle_margin(M_PI / 4, M_PI / 4, M_PI / 2), (2 - std::sqrt(2.0)) / (2 + std::sqrt(2.0)), 1e-15);
  // Nearly flat, angles ε, ε, π − 2ε: sides sin ε ≈ ε − ε³/6 (twice) and sin 2ε ≈ 2ε − 4ε³/3,
  // so a + b − c ≈ ε³ over a perimeter ≈ 4ε: margin ≈ ε²/4.
  const double eps = 1e-3;
  EXPECT_NEAR(triangle_margin(eps, eps, M_PI - 2 * eps), eps * eps / 4, 1e-3 * eps * eps);
}

TEST(DegenerateTriangles, ANearlyFlatTriangleIsDegenerateWithNoTinyAngle) {
  // The face's angles are all above min_nondegenerate_angle, but its triangle-inequality margin
  // is below what the seamless stage accepts: the Ricci flow must not hand it on.
  const TriangleArrays g = torus(6, 4, 2.0, 0.7);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  EdgeData<double> l = edge_lengths(m, g.V);
  const Halfedge h = m.halfedge(Face{3});
  const double b = l[m.edge(m.next(h))], c = l[m.edge(m.prev(h))];
  l[m.edge(h)] = (b + c) * (1 - 1e-10);   // margin ≈ 5e-11, smallest angle about 1e-5
  const CornerData<double> angles = corner_angles(m, l);
  double smallest = INFINITY;
  for (int k = 0; k < 3; ++k) smallest = std::min(smallest, angles[m.corner(Face{3}, k)]);
  EXPECT_GT(smallest, 100 * min_nondegenerate_angle);
  EXPECT_TRUE(is_degenerate_face(m, angles, Face{3}));
  EXPECT_FALSE(is_degenerate_face(m, angles, Face{5}));
  EXPECT_FALSE(flattened_corners(m, angles).empty());
  const VertexData<double> t(static_cast<std::size_t>(m.nVertices()), 2 * M_PI);
  EXPECT_THROW(require_nondegenerate_triangles(m, angles, t), NumericalError);
}

}  // namespace
}  // namespace rq
