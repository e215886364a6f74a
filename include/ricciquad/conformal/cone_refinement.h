// Refinement that makes prescribed cone angles reachable on a fixed triangulation (issue 3 §1).
#pragma once
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "ricciquad/mesh/generators.h"

namespace rq {

/// Faces a cone of target angle Θ needs so that its mean corner angle is below π/2:
/// ceil(Θ/(π/2)) + 1.
int faces_needed_at_cone(double target_angle);

/// Splits edges of the faces around every cone (vertex, target angle Θ) at their midpoints until
/// the cone has faces_needed_at_cone(Θ) incident faces: each split takes the edge opposite the
/// cone's widest corner and splits the two triangles beside it (one on the boundary), so the cone
/// gains one face and that corner is halved. Splitting an edge *incident* to the cone would not
/// add a face there. Input vertices keep their indices; new vertices are appended. Throws
/// InputError for a cone index out of range, a non-positive target, or a non-manifold F.
TriangleArrays refine_around_cones(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                   const std::vector<std::pair<int, double>>& cone_targets);

}  // namespace rq
