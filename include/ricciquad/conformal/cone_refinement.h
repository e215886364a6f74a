// Refinement that makes prescribed cone angles reachable on a fixed triangulation (docs/design.md §5).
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
/// the cone has at least faces_needed_at_cone(Θ) incident faces: each round splits every edge
/// opposite the cone, with the two triangles beside it (one on the boundary), which doubles the
/// cone's faces and halves each of its corners, so the fan stays as regular as it was. (Splitting
/// an edge *incident* to the cone would not add a face there.) Around a cone with Θ > 2π each
/// link vertex then gets 2 + faces_needed_at_cone(π + Θ/n) faces (n = the cone's faces), by
/// splitting the edge opposite its widest corner outside the fan: in the flat metric the link is
/// a polygon with interior angles about π − Θ/n. This is not enough for Θ = 6π on a coarse mesh
/// (the rings beyond degenerate too; see bench/RESULTS.md): adaptive_ricci_flow then splits
/// where the metric degenerates, until Ptolemy flips replace that. Input
/// vertices keep their indices; new vertices are appended. Throws InputError for a cone index
/// out of range, a non-positive target, or a non-manifold F.
TriangleArrays refine_around_cones(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                   const std::vector<std::pair<int, double>>& cone_targets);

/// Splits, for every (face, vertex of that face), the face's edge opposite the vertex at its
/// midpoint together with the face across it; pairs whose face no longer holds the vertex
/// (an earlier split of the list changed it) are skipped. New vertices are appended.
TriangleArrays split_opposite_edges(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                    const std::vector<std::pair<int, int>>& face_vertices);

}  // namespace rq
