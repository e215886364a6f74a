// Input checks of the Ricci flow: sizes, lengths, targets, Gauss–Bonnet per component, gauge.
#include "ricciquad/conformal/flow_input.h"

#include <gtest/gtest.h>

#include "test_support.h"

#include <cmath>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {
namespace {

/// Two disjoint tori (vertices 0..n−1 and n..2n−1).
TriangleArrays two_tori() {
  const TriangleArrays a = torus(6, 4, 2.0, 0.7);
  TriangleArrays out;
  out.V.resize(2 * a.V.rows(), 3);
  out.V << a.V, a.V.array() + 10.0;
  out.F.resize(2 * a.F.rows(), 3);
  out.F << a.F, a.F.array() + static_cast<int>(a.V.rows());
  return out;
}

std::string message_of(const Mesh& m, const EdgeData<double>& l, const VertexData<double>& t) { return test::input_error_message([&] { checked_gauge_vertices(m, l, t); }); }

TEST(FlowInput, OneGaugeVertexPerComponent) {
  const TriangleArrays g = two_tori();
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  const VertexData<double> targets(static_cast<std::size_t>(m.nVertices()), 2 * M_PI);
  EXPECT_EQ(checked_gauge_vertices(m, edge_lengths(m, g.V), targets), (std::vector<int>{0, 24}));
}

TEST(FlowInput, GaussBonnetIsCheckedPerComponent) {
  const TriangleArrays g = two_tori();
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  VertexData<double> targets(static_cast<std::size_t>(m.nVertices()), 2 * M_PI);
  targets[3] = 3 * M_PI / 2;    // +π/2 on the first torus ...
  targets[30] = 5 * M_PI / 2;   // ... −π/2 on the second: the total is right, each part is not
  const std::string msg = message_of(m, edge_lengths(m, g.V), targets);
  EXPECT_NE(msg.find("Gauss–Bonnet"), std::string::npos) << msg;
  EXPECT_NE(msg.find("vertex 0"), std::string::npos) << msg;
}

TEST(FlowInput, BoundaryTargetsCountAgainstPi) {
  const TriangleArrays g = grid_rectangle(3, 2, 3.0, 2.0);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  VertexData<double> targets = angle_sums(m, corner_angles(m, edge_lengths(m, g.V)));
  EXPECT_NO_THROW(checked_gauge_vertices(m, edge_lengths(m, g.V), targets));
  targets[1] += 1e-6;
  EXPECT_THROW(checked_gauge_vertices(m, edge_lengths(m, g.V), targets), InputError);
}

TEST(FlowInput, BadValuesNameTheElement) {
  const TriangleArrays g = torus(6, 4, 2.0, 0.7);
  const Mesh m(static_cast<int>(g.V.rows()), g.F);
  EdgeData<double> l = edge_lengths(m, g.V);
  VertexData<double> t(static_cast<std::size_t>(m.nVertices()), 2 * M_PI);
  t[5] = std::nan("");
  EXPECT_NE(message_of(m, l, t).find("vertex 5"), std::string::npos);
  t[5] = 2 * M_PI;
  l[9] = 0;
  EXPECT_NE(message_of(m, l, t).find("edge 9"), std::string::npos);
  EXPECT_NE(message_of(m, EdgeData<double>(2, 1.0), t).find("edges"), std::string::npos);
}

}  // namespace
}  // namespace rq
