// Checks and conversions of the face arrays the metrics read (quad meshes, triangle meshes).
#pragma once
#include <Eigen/Core>
#include <string>

namespace rq {

/// Throws InputError naming `what`, the element and the fix unless V is #V×3 and every vertex a
/// face of F references is finite, F has `corners` columns (0 = 3 or 4 accepted) and at least
/// one row, and every index of F lies in 0..#V−1.
void check_face_arrays(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, int corners, const std::string& what);

/// The #F×3 triangles of F: triangles as they are, each quad (a,b,c,d) split along its first
/// diagonal into (a,b,c) and (a,c,d), so quad q becomes triangles 2q and 2q+1.
Eigen::MatrixXi triangles_of_faces(const Eigen::MatrixXi& F);

/// Total area of the triangles F (#F×3) on V (#V×3).
double surface_area(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

/// Length of the diagonal of the axis-aligned bounding box of the vertices F references.
double referenced_bbox_diagonal(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

}  // namespace rq
