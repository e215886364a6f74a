// Conformal scaling of lengths: l_ij = exp((u_i+u_j)/2)·l⁰_ij.
#include "ricciquad/conformal/conformal_lengths.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {
namespace {

TEST(ConformalLengths, ConstantScaleMultipliesEveryLength) {
  const TriangleArrays g = torus(6, 4, 2.0, 0.5);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  const EdgeData<double> l0 = edge_lengths(m, g.V);
  const EdgeData<double> l = conformal_lengths(m, l0, Eigen::VectorXd::Constant(m.nVertices(), std::log(3.0)));
  for (int e = 0; e < m.nEdges(); ++e) EXPECT_NEAR(l[e], 3.0 * l0[e], 1e-14 * l0[e]);
}

TEST(ConformalLengths, OneVertexScalesItsEdgesByTheSquareRoot) {
  const TriangleArrays g = grid_rectangle(2, 2, 1.0, 1.0);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  const EdgeData<double> l0 = edge_lengths(m, g.V);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(m.nVertices());
  u[4] = std::log(4.0);
  const EdgeData<double> l = conformal_lengths(m, l0, u);
  for (int e = 0; e < m.nEdges(); ++e) {
    const Halfedge h = m.halfedge(Edge{e});
    const bool touches = m.tail(h).idx == 4 || m.head(h).idx == 4;
    EXPECT_NEAR(l[e], (touches ? 2.0 : 1.0) * l0[e], 1e-14);
  }
}

}  // namespace
}  // namespace rq
