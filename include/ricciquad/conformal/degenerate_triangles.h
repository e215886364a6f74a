// Detection of degenerate triangles in a converged discrete metric (docs/design.md §5).
#pragma once
#include <vector>

#include "ricciquad/mesh/mesh.h"

namespace rq {

/// Smallest corner angle a converged metric may have before its triangle counts as degenerate.
constexpr double min_nondegenerate_angle = 1e-8;

/// Throws NumericalError when some triangle has a corner angle below min_nondegenerate_angle
/// (this covers a broken triangle inequality, whose extended angles are 0, 0, π, and zero area),
/// naming the face, its vertices and the nearby cone (largest |target − 2π|, or π on the
/// boundary), and advising to refine the mesh near it or move the cone.
void require_nondegenerate_triangles(const Mesh& mesh, const CornerData<double>& angles,
                                     const VertexData<double>& target_angles);

/// The widest corner of every face with a corner below min_nondegenerate_angle: the corner where
/// the triangle has flattened (angle ≈ π), whose opposite edge a refinement should split.
std::vector<Corner> flattened_corners(const Mesh& mesh, const CornerData<double>& angles);

}  // namespace rq
