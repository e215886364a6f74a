// Tests of LinearScaleFactor: zero for the input's own angles, first-order agreement with the
// Ricci flow, and the sign of a cone's effect.
#include "ricciquad/conformal/linear_scale_factor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "ricciquad/conformal/ricci_flow.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {
namespace {

struct Surface {
  TriangleArrays arrays;
  Mesh mesh;
  EdgeData<double> lengths;
  VertexData<double> sums;
  explicit Surface(TriangleArrays a)
      : arrays(std::move(a)), mesh(static_cast<int>(arrays.V.rows()), arrays.F), lengths(edge_lengths(mesh, arrays.V)),
        sums(angle_sums(mesh, corner_angles(mesh, lengths))) {}
};

TEST(LinearScaleFactor, TheInputsOwnAnglesGiveZero) {
  const Surface s(cube_surface(4, true));
  std::vector<std::pair<int, double>> own;
  for (int v = 0; v < s.mesh.nVertices(); ++v) own.emplace_back(v, s.sums[v]);
  const VertexData<double> u = LinearScaleFactor(s.mesh, s.lengths).solve(own);
  for (int v = 0; v < s.mesh.nVertices(); ++v) EXPECT_NEAR(u[v], 0, 1e-12) << v;
}

TEST(LinearScaleFactor, IsLinearInTheTargetsByItsUnitResponses) {
  // A cone set's u is the regular targets' u plus (regular − target angle) times the unit
  // response of each cone vertex; the pinned vertex 0 responds to nothing.
  const Surface s(cube_surface(4, true));
  const LinearScaleFactor scale(s.mesh, s.lengths);
  const VertexData<double> base = scale.solve({});
  const int a = 7, b = s.mesh.nVertices() - 3;
  const VertexData<double> cones = scale.solve({{a, 1.5 * M_PI}, {b, 2.5 * M_PI}});
  const VertexData<double> ga = scale.unit_response(a), gb = scale.unit_response(b);
  for (int v = 0; v < s.mesh.nVertices(); ++v)
    EXPECT_NEAR(cones[v], base[v] + (M_PI / 2) * ga[v] - (M_PI / 2) * gb[v], 1e-10) << v;
  const VertexData<double> pinned = scale.unit_response(0);
  for (int v = 0; v < s.mesh.nVertices(); ++v) EXPECT_EQ(pinned[v], 0.0);
  EXPECT_THROW(scale.unit_response(s.mesh.nVertices()), std::logic_error);
}

TEST(LinearScaleFactor, AgreesWithTheRicciFlowToFirstOrder) {
  // Targets ε·δ away from the input's angle sums (Σδ = 0): the flow's u(ε) = ε·u₁ + O(ε²),
  // and the linear factor is exactly ε·u₁.
  const Surface s(cube_surface(4, true));
  const double eps = 1e-4;
  VertexData<double> target(static_cast<std::size_t>(s.mesh.nVertices()));
  std::vector<std::pair<int, double>> listed;
  for (int v = 0; v < s.mesh.nVertices(); ++v) {
    target[v] = s.sums[v];
    listed.emplace_back(v, s.sums[v]);
  }
  // δ: +1 at even vertices, −1 at odd ones, balanced by the last vertex.
  double total = 0;
  for (int v = 0; v + 1 < s.mesh.nVertices(); ++v) {
    const double delta = v % 2 == 0 ? 1.0 : -1.0;
    target[v] += eps * delta, listed[static_cast<std::size_t>(v)].second += eps * delta, total += delta;
  }
  target[s.mesh.nVertices() - 1] -= eps * total;
  listed.back().second -= eps * total;
  const VertexData<double> linear = LinearScaleFactor(s.mesh, s.lengths).solve(listed);
  const ConeMetric flow = ricci_flow(s.mesh, s.lengths, target);
  double size = 0, difference = 0;
  for (int v = 0; v < s.mesh.nVertices(); ++v) {
    const double a = linear[v] - linear[0], b = flow.u[v] - flow.u[0];
    size = std::max(size, std::abs(a));
    difference = std::max(difference, std::abs(a - b));
  }
  EXPECT_GT(size, eps / 10);
  EXPECT_LT(difference, 100 * eps * eps);
}

TEST(LinearScaleFactor, APositiveConeHasTheLargestScale) {
  // On a flat square, a valence-3 cone in the middle (angle 3π/2 < 2π, balanced by the boundary
  // turning less): the flat cone metric is |z|^(2(α/2π − 1))|dz|², whose u = (α/2π − 1)·log|z|
  // grows toward the cone, so u is largest there (and the refinement puts a valence-3 cone where
  // u is smallest, to raise it).
  const Surface s(grid_rectangle(10, 10, 1, 1));
  const int centre = 5 * 11 + 5;
  std::vector<std::pair<int, double>> targets{{centre, 1.5 * M_PI}};
  for (int v = 0; v < s.mesh.nVertices(); ++v)
    if (s.mesh.isBoundary(Vertex{v})) targets.emplace_back(v, s.sums[v] + 0.5 * M_PI / 40);   // 40 boundary vertices
  const VertexData<double> u = LinearScaleFactor(s.mesh, s.lengths).solve(targets);
  for (int v = 0; v < s.mesh.nVertices(); ++v)
    if (v != centre) {
      EXPECT_LT(u[v], u[centre]) << v;
    }
}

}  // namespace
}  // namespace rq
