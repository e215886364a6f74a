// Angles and cotangents from edge lengths (extended to degenerate triangles).
#include "ricciquad/mesh/intrinsic_geometry.h"

#include <cmath>

namespace rq {

EdgeData<double> edge_lengths(const Mesh& mesh, const Eigen::MatrixXd& V) {
  EdgeData<double> l(static_cast<std::size_t>(mesh.nEdges()));
  for (int e = 0; e < mesh.nEdges(); ++e) {
    const Halfedge h = mesh.halfedge(Edge{e});
    l[e] = (V.row(mesh.head(h).idx) - V.row(mesh.tail(h).idx)).norm();
  }
  return l;
}

double triangle_angle(double a, double b, double c) {
  if (a >= b + c) return M_PI;
  if (b >= a + c || c >= a + b) return 0.0;
  const double sa = (b + c - a), sb = (a + c - b), sc = (a + b - c), s = a + b + c;
  // tan(α/2) = sqrt((s−b)(s−c) / (s(s−a))) with every factor computed without cancellation.
  return 2.0 * std::atan2(std::sqrt(sb * sc), std::sqrt(s * sa));
}

double triangle_area(double a, double b, double c) {
  if (a >= b + c || b >= a + c || c >= a + b) return 0.0;
  const double sa = (b + c - a), sb = (a + c - b), sc = (a + b - c), s = a + b + c;
  return 0.25 * std::sqrt(s * sa * sb * sc);
}

double triangle_cotan(double a, double b, double c) {
  const double area4 = 4 * triangle_area(a, b, c);
  if (!(area4 > 0)) return 0.0;
  return (b * b + c * c - a * a) / area4;
}

CornerData<double> corner_values(const Mesh& mesh, const EdgeData<double>& lengths,
                                 double (*formula)(double opposite, double b, double c)) {
  CornerData<double> values(static_cast<std::size_t>(mesh.nCorners()));
  for (int f = 0; f < mesh.nFaces(); ++f) {
    const Halfedge h0 = mesh.halfedge(Face{f});
    const Halfedge h1 = mesh.next(h0), h2 = mesh.next(h1);
    const double l0 = lengths[mesh.edge(h0)], l1 = lengths[mesh.edge(h1)], l2 = lengths[mesh.edge(h2)];
    // The corner at tail(h0) is opposite h1, at tail(h1) opposite h2, at tail(h2) opposite h0.
    values[mesh.corner(h0)] = formula(l1, l2, l0);
    values[mesh.corner(h1)] = formula(l2, l0, l1);
    values[mesh.corner(h2)] = formula(l0, l1, l2);
  }
  return values;
}

CornerData<double> corner_angles(const Mesh& mesh, const EdgeData<double>& lengths) {
  return corner_values(mesh, lengths, triangle_angle);
}

VertexData<double> angle_sums(const Mesh& mesh, const CornerData<double>& angles) {
  VertexData<double> sums(static_cast<std::size_t>(mesh.nVertices()), 0.0);
  for (int c = 0; c < mesh.nCorners(); ++c) sums[mesh.vertex(Corner{c})] += angles[c];
  return sums;
}

}  // namespace rq
