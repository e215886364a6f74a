// Isotropic remeshing of a triangle mesh that keeps its boundary, sharp edges and cone vertices
// (`--remesh`, docs/design.md §2).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "ricciquad/mesh/generators.h"

namespace rq {

/// Choices of isotropic_remesh.
struct RemeshOptions {
  double target_length = 0;          // L, in input units; must be finite and > 0
  int rounds = 5;                    // split / collapse / flip / smooth rounds, ≥ 1
  double sharp_angle_degrees = 35;   // an interior edge whose face normals differ by more is sharp
  std::vector<int> kept_vertices;    // input vertices fixed in place and never collapsed (cones)
};

/// The remeshed surface and where the kept vertices went.
struct RemeshedMesh {
  TriangleArrays mesh;
  /// Per input vertex: its index in `mesh` when it stayed fixed in place (every kept vertex,
  /// boundary corners, ends and corners of sharp edges), else −1.
  std::vector<int> new_index;
  int sharp_edges = 0;      // input edges taken as sharp (boundary edges not counted)
  int fixed_vertices = 0;   // input vertices fixed in place
};

/// Remeshes the validated #V×3 / #F×3 oriented manifold mesh V, F towards edge length L after
/// Botsch & Kobbelt 2004 ("A remeshing approach to multiresolution modeling"): `rounds` times,
/// split edges longer than 4/3·L at their midpoints, collapse edges shorter than 4/5·L when no
/// edge longer than 4/3·L results, the link condition holds and no face normal turns over, flip
/// edges that bring the valences closer to 6 (4 on the boundary), and move every vertex to the
/// centroid of its neighbours within its tangent plane, projected back onto the nearest point of
/// the input triangles. Boundary edges and sharp edges (dihedral angle above
/// sharp_angle_degrees) are features: they stay edges (split along themselves, never flipped),
/// their vertices slide along them and are projected onto the input's feature edges, and
/// feature vertices that are not on exactly two feature edges turning by at most the same angle
/// (corners, ends and junctions) are fixed, as are the kept vertices. Euler characteristic,
/// boundary loops and orientation are those of the input (checked; a difference is a bug,
/// std::logic_error). Throws InputError for a target length that is not finite and positive, a
/// round count < 1, a sharp angle outside (0, 180) or a kept vertex out of range.
RemeshedMesh isotropic_remesh(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const RemeshOptions& options);

/// Mean edge length of the oriented manifold mesh V, F (#V×3, #F×3): flatten's default --remesh length.
double mean_edge_length(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

}  // namespace rq
