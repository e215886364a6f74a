// Geometry of a triangulation given only by edge lengths (a discrete metric).
#pragma once
#include <Eigen/Core>

#include "ricciquad/mesh/mesh.h"

namespace rq {

/// Euclidean length of every edge of `mesh` with #V×3 (or #V×2) positions V.
EdgeData<double> edge_lengths(const Mesh& mesh, const Eigen::MatrixXd& V);

/// Angle opposite side a in a triangle with sides a, b, c: half-angle formula, numerically
/// stable; triangles breaking the triangle inequality get the extended angles 0 or π
/// (Bobenko–Pinkall–Springborn 2015), never NaN.
double triangle_angle(double a, double b, double c);

/// Area of the triangle with sides a, b, c (Heron, with every factor free of cancellation); 0
/// for a triangle breaking the triangle inequality.
double triangle_area(double a, double b, double c);

/// Cotangent of the angle opposite a; 0 for a degenerate triangle (extended energy, BPS 2015).
double triangle_cotan(double a, double b, double c);

/// `formula(opposite side, other side, other side)` evaluated at every corner from per-edge lengths.
CornerData<double> corner_values(const Mesh& mesh, const EdgeData<double>& lengths,
                                 double (*formula)(double opposite, double b, double c));

/// Interior angle at every corner from per-edge lengths.
CornerData<double> corner_angles(const Mesh& mesh, const EdgeData<double>& lengths);

/// Sum of the corner angles around every vertex (the discrete cone angle Θ_i).
VertexData<double> angle_sums(const Mesh& mesh, const CornerData<double>& angles);

/// Length of the edge opposite corner c (the edge from next to prev vertex of c's face).
inline Edge opposite_edge(const Mesh& mesh, Corner c) { return mesh.edge(mesh.next(mesh.halfedge(c))); }

}  // namespace rq
