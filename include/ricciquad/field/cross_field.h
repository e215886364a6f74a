// Face-based cross (4-direction) fields and the integers they define (docs/design.md §4a).
#pragma once
#include <Eigen/Core>

#include <vector>

#include "ricciquad/mesh/feature_edges.h"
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

/// The interior halfedge of face f whose edge the field is fixed to (hard constraint, §4a): the
/// face's first boundary edge (in the order 3f, 3f+1, 3f+2), else its longest feature edge
/// (`feature`, per edge, empty for none; the one opposite the largest corner angle, the first on
/// a tie), else none (idx −1). A face with two such edges (a feature corner, a feature meeting the
/// boundary) is aligned with that one only; across the other the field jumps by the corner's
/// deviation from a multiple of π/2.
Halfedge constraint_halfedge(const Mesh& mesh, const CornerData<double>& corner_angles, const EdgeData<char>& feature,
                             Face f);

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
/// At a vertex on a feature curve the sum runs over the feature edges too; for a field aligned on
/// both sides of them (smoothest_cross_field with features) their jumps vanish and k_v is the sum
/// of field_sector_valences.
VertexData<int> field_valences(const Mesh& mesh, const CrossField& field);

/// Per vertex, the field's valence on each of its sectors (feature_sectors(mesh, feature, v),
/// same order; empty where no feature edge meets v): field_valences on the surface cut open along
/// the feature curves, where each side of a feature edge counts as a boundary edge (a "face"
/// aligned with it). Integers by construction, and on every region between feature curves
/// Σ_inner (4 − k) + Σ_border vertices and sectors (2 − k) = 4χ(region) holds exactly (the
/// discrete Poincaré–Hopf of field_valences, region by region). Throws std::logic_error as
/// field_valences does.
VertexData<std::vector<int>> field_sector_valences(const Mesh& mesh, const CrossField& field,
                                                   const EdgeData<char>& feature);

}  // namespace rq
