// Intrinsic Delaunay flips of a discrete conformal metric with Ptolemy length updates
// (docs/design.md §5; Springborn 2020; Gillespie, Springborn, Crane 2021).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "ricciquad/mesh/mesh.h"

namespace rq {

/// One flip as Mesh::flip made it: edge (i, j) between face_a = (i, j, k), whose corner at i sat
/// at position slot_a (0..2) of the face, and face_b = (j, i, l), corner j at slot_b, became
/// (k, l); the six lengths of the quadrilateral at that moment (base lengths for a Ptolemy flip,
/// the metric's own for a Euclidean one).
struct FlipRecord {
  int face_a = -1, slot_a = 0, face_b = -1, slot_b = 0;
  double ij = 0, jk = 0, ki = 0, il = 0, lj = 0, kl = 0;
};

/// Every flip in the order made, all of one kind: Ptolemy flips of a discrete conformal metric
/// (the metric changes, the decorated hyperbolic surface does not) or Euclidean flips that keep a
/// flat metric (the new diagonal is the straight segment across the planar quadrilateral). With
/// the final scale factors (Ptolemy) this is the whole correspondence between the flipped
/// triangulation and the one it started from (flip_correspondence.h).
struct FlipHistory {
  std::vector<FlipRecord> flips;
};

/// Cosine of the angle opposite side a of a triangle with sides a, b, c by the law of cosines,
/// scale-free and defined also when the sides break the triangle inequality (then < −1 or > 1).
double law_of_cosines(double a, double b, double c);

/// True when interior edge e is Delaunay in the metric `lengths`: the cosines of its two
/// opposite angles sum to at least −tolerance (α + β ≤ π), evaluated by law_of_cosines so that
/// sides breaking the triangle inequality are judged too (Springborn 2020). Boundary edges are
/// Delaunay.
bool is_delaunay_edge(const Mesh& mesh, const EdgeData<double>& lengths, Edge e, double tolerance = 1e-12);

/// The Ptolemy length of the new diagonal: l_kl = (l_il·l_jk + l_lj·l_ki) / l_ij. It is the same
/// function for every conformal scaling (both sides scale by e^((u_i+u_j+u_k+u_l)/2)), which is
/// why flips commute with the scale factors.
double ptolemy_length(double ij, double jk, double ki, double il, double lj);

/// Flips edge e of `mesh` (Mesh::flip) and sets base_lengths[e] to the Ptolemy length of the
/// new diagonal, appending the flip to `history`. Returns false, changing nothing, when
/// Mesh::flip refuses the edge.
bool ptolemy_flip(Mesh& mesh, EdgeData<double>& base_lengths, Edge e, FlipHistory& history);

/// Flips interior edges until every flippable one is Delaunay in the metric
/// l_ij = e^((u_i+u_j)/2)·base_ij (edge-flip algorithm with a queue), with Ptolemy updates of the
/// base lengths. Edges flagged in `keep` (feature curves; empty: none) are never flipped, so the
/// result is Delaunay up to them (constrained). Returns the flips made; throws NumericalError when
/// more than 50·#E flips do not reach a Delaunay triangulation.
int flip_to_delaunay(Mesh& mesh, EdgeData<double>& base_lengths, const Eigen::VectorXd& u, FlipHistory& history,
                     const EdgeData<char>& keep = {});

/// The triangles (i, j, k) and (j, i, l) with these side lengths laid out in the plane:
/// i = (0, 0), j = (l_ij, 0), k above and l below the x axis.
struct PlanarQuad {
  Eigen::Vector2d i, j, k, l;
};
PlanarQuad planar_quad(double ij, double jk, double ki, double il, double lj);

/// The Euclidean length of the diagonal (k, l) of planar_quad.
double euclidean_diagonal(double ij, double jk, double ki, double il, double lj);

/// flip_to_delaunay for a flat metric kept as it is: every flip is Euclidean (the new edge gets
/// euclidean_diagonal; the flipped edge of a non-Delaunay edge's quadrilateral is always inside
/// it), so the angle sums and the surface's geometry do not change (Bobenko–Springborn 2007,
/// the intrinsic Delaunay triangulation). Edges flagged in `keep` are never flipped.
int flip_to_delaunay(Mesh& mesh, EdgeData<double>& lengths, FlipHistory& history, const EdgeData<char>& keep = {});

}  // namespace rq
