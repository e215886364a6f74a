// Bounding-volume hierarchy over triangles for closest-point queries.
#pragma once
#include <Eigen/Core>
#include <vector>

namespace rq {

/// The nearest point of a triangle mesh to a query point.
struct ClosestPoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double squared_distance = 0;
  int triangle = -1;   // row of F
};

/// Axis-aligned bounding-box tree of the triangles of a mesh: each node splits its triangles at
/// the median centroid along the longest axis of the centroids' box, down to leaves of at most
/// 4 triangles; queries traverse iteratively, nearer child first, pruning boxes farther than
/// the best distance found.
class TriangleTree {
 public:
  /// Builds the tree over the #F×3 triangles F of the #V×3 positions V (indices valid, as
  /// check_face_arrays ensures); throws InputError when F has no row. O(F log F).
  TriangleTree(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

  /// Exact nearest point of the mesh to p (closest_point_on_triangle on the candidates).
  /// `hint` (a row of F, or −1) seeds the search bound: the previous answer of a nearby query.
  ClosestPoint closest_point(const Eigen::Vector3d& p, int hint = -1) const;

 private:
  struct Node {
    Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
    int first = 0, count = 0;   // leaf: triangles order_[first, first+count); inner: count = 0
    int left = -1, right = -1;
  };
  void candidate(const Eigen::Vector3d& p, int triangle, ClosestPoint& best) const;
  std::vector<Eigen::Vector3d> corners_;   // 3 per triangle, triangle t at 3t..3t+2
  std::vector<int> order_;                 // triangles in leaf order
  std::vector<Node> nodes_;                // nodes_[0] is the root
};

}  // namespace rq
