// Hausdorff distance between two surface meshes (docs/design.md §11: quad mesh vs. input surface).
#pragma once
#include <Eigen/Core>

namespace rq {

/// One-sided and symmetric Hausdorff distances, absolute and in % of B's bounding-box diagonal.
struct Hausdorff {
  double a_to_b = 0, b_to_a = 0, symmetric = 0;   // max over samples of A of the distance to B, ...
  double a_to_b_percent = 0, b_to_a_percent = 0, symmetric_percent = 0;
  double diagonal_b = 0;                          // bounding-box diagonal of B's referenced vertices
};

/// Sample points of the #F×3 triangles F (valid indices into V, see check_face_arrays): every
/// vertex F references, then per triangle the midpoints of its three edges, its centroid and
/// three interior points at barycentric coordinates (2/3, 1/6, 1/6) and permutations. #S×3.
Eigen::MatrixXd surface_samples(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

/// Hausdorff distance between meshes A (VA, FA) and B (VB, FB), faces #F×3 triangles or #F×4
/// quads (split by triangles_of_faces). One-sided A→B is the largest exact distance to B
/// (Ericson's closest point on B's triangles, found through a TriangleTree) over the
/// surface_samples of A. Only samples are measured, so it approximates the true Hausdorff
/// distance from below (exact when the farthest point of A is a sample, e.g. a vertex).
/// Samples that provably cannot raise the running maximum are not queried (see hausdorff.cpp),
/// which leaves the result unchanged. Symmetric = max of both directions. Throws InputError
/// for malformed arrays and when B's diagonal is zero (percentages undefined).
Hausdorff hausdorff_distance(const Eigen::MatrixXd& VA, const Eigen::MatrixXi& FA, const Eigen::MatrixXd& VB,
                             const Eigen::MatrixXi& FB);

}  // namespace rq
