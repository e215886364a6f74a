// Detection of degenerate triangles in a converged discrete metric (docs/design.md §5).
#pragma once
#include <vector>

#include "ricciquad/mesh/mesh.h"

namespace rq {

/// Smallest corner angle a converged metric may have before its triangle counts as degenerate.
constexpr double min_nondegenerate_angle = 1e-8;

/// Smallest relative triangle-inequality margin min(a + b − c, …) / (a + b + c) a converged
/// metric may have: the seamless deformation keeps every step above it, so a metric the Ricci
/// flow hands on must start above it too (a nearly flat triangle with angles 1e-5, 1e-5 and
/// about π has margin 2.5e-11 although no angle is below min_nondegenerate_angle).
constexpr double min_triangle_margin = 1e-8;

/// The relative triangle-inequality margin of a Euclidean triangle with these corner angles
/// (sides proportional to the sines of the opposite angles).
double triangle_margin(double alpha, double beta, double gamma);

/// True when face f has a corner below min_nondegenerate_angle or a triangle_margin below
/// min_triangle_margin: the one test of degeneracy of the Ricci flow and the seamless stage.
bool is_degenerate_face(const Mesh& mesh, const CornerData<double>& angles, Face f);

/// Throws NumericalError when some triangle is degenerate (is_degenerate_face; this covers a
/// broken triangle inequality, whose extended angles are 0, 0, π, and zero area),
/// naming the face, its vertices and the nearby cone (largest |target − 2π|, or π on the
/// boundary), and advising to refine the mesh near it or move the cone.
void require_nondegenerate_triangles(const Mesh& mesh, const CornerData<double>& angles,
                                     const VertexData<double>& target_angles);

/// The widest corner of every degenerate face (is_degenerate_face): the corner where
/// the triangle has flattened (angle ≈ π), whose opposite edge a refinement should split.
std::vector<Corner> flattened_corners(const Mesh& mesh, const CornerData<double>& angles);

}  // namespace rq
