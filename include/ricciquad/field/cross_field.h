// Face-based cross (4-direction) fields and the integers they define (docs/design.md §4a).
#pragma once
#include <Eigen/Core>

#include "ricciquad/mesh/mesh.h"

namespace rq {

/// A cross field on the faces of a mesh, with the metric it is expressed in: in face f one of
/// the four directions makes the angle `angle[f]` (radians, counter-clockwise) with halfedge 3f.
/// Angles are measured with `corner_angles`, so the field is intrinsic (it needs no positions).
struct CrossField {
  FaceData<double> angle;
  CornerData<double> corner_angles;
};

/// Direction of every interior halfedge in its face's frame (halfedge 3f at angle 0), from the
/// corner angles: a(3f+1) = π − θ(3f+1), a(3f+2) = a(3f+1) + π − θ(3f+2).
HalfedgeData<double> halfedge_frame_angles(const Mesh& mesh, const CornerData<double>& corner_angles);

/// The field's jump across the edge of interior halfedge h, from face(h) into the face across
/// (or, when twin(h) is a boundary halfedge, into the boundary edge itself, which counts as a
/// "face" whose field is aligned with it): the change of 4·(field angle relative to the edge),
/// wrapped to (−π, π]. Antisymmetric: the jump from the other side is its negative. Zero
/// everywhere for a field that is parallel and aligned with the boundary.
double field_jump(const Mesh& mesh, const CrossField& field, const HalfedgeData<double>& frame, Halfedge h);

/// The valence k of the field at every vertex (cone angle k·π/2 of the flat metric the field is
/// parallel in): k_v = (4·Θ_v − Σ jumps around v) / 2π, Θ_v the angle sum, the jumps taken
/// counter-clockwise around v over its edges (for a boundary vertex, from its outgoing boundary
/// edge to its incoming one). An integer by construction (the jumps telescope); interior index
/// (4 − k)/4 (Ray, Li, Lévy, Sheffer, Alliez 2008, "Periodic global parameterization" §4;
/// Knöppel et al. 2013). Σ_inside (4 − k) + Σ_boundary (2 − k) = 4χ holds exactly because every
/// jump appears twice with opposite signs. Throws std::logic_error when a value is not within
/// 1e-6 of an integer (an inconsistent field: a bug).
VertexData<int> field_valences(const Mesh& mesh, const CrossField& field);

}  // namespace rq
