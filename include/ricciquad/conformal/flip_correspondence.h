// The map from a triangulation reached by Ptolemy flips back to the one it started from
// (docs/design.md §5; Gillespie, Springborn, Crane 2021, layout in the light cone).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "ricciquad/conformal/delaunay_flips.h"

namespace rq {

/// A point of a face given by barycentric coordinates in the face's corner order.
struct FacePoint {
  int face = -1;
  Eigen::Vector3d bary = Eigen::Vector3d::Zero();
};

/// Maps points of the flipped triangulation, with barycentric coordinates in its triangles as
/// laid out in the metric e^((u_i+u_j)/2)·base (corner order of `flipped`), to points of the
/// triangulation the flips started from, with Euclidean barycentric coordinates in its
/// triangles (base lengths, u = 0). Both metrics are realizations of one decorated hyperbolic
/// surface; lifted to the light cone of R^{2,1} (vertex vectors p with ⟨p_a, p_b⟩ = −l_ab²/2),
/// a point is a ray Σ w_a p_a, the scaled metric's vectors are e^{u_a}·p_a, and each flip,
/// undone in reverse order, re-expresses the ray in the quadrilateral's other two triangles
/// (p_l = α p_i + β p_j + γ p_k from the Gram matrix of i, j, k). The map is projective on each
/// piece of the two triangulations' common subdivision, hence continuous and bijective.
std::vector<FacePoint> map_through_flips(const Mesh& flipped, const FlipHistory& history, const Eigen::VectorXd& u,
                                         const std::vector<FacePoint>& points);

/// Maps points of a triangulation reached by Euclidean flips of a flat metric (the
/// flip_to_delaunay that keeps the metric) to the triangulation it started from: each undone flip
/// lays its quadrilateral out in the plane with the lengths it had then and re-expresses the point
/// in the old triangle holding it. Barycentric coordinates in and out; `faces` is the face count.
/// The map is affine on each piece of the two triangulations' common subdivision and continuous.
std::vector<FacePoint> map_through_metric_flips(int faces, const FlipHistory& history,
                                                const std::vector<FacePoint>& points);

}  // namespace rq
