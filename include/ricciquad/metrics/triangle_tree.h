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
/// 4 triangles. A query searches subtrees iteratively, nearer child first, pruning boxes farther
/// than the best distance found; given a hint triangle it starts at the hint's leaf and climbs to
/// the root, searching the sibling subtree at each level (nearby triangles first).
class TriangleTree {
 public:
  /// Builds the tree over the #F×3 triangles F of the #V×3 positions V (indices valid and
  /// positions finite, as check_face_arrays ensures); throws InputError when F has no row.
  /// O(F log F).
  TriangleTree(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

  /// Exact nearest point of the mesh to p (closest_point_on_triangle on the candidates).
  /// `hint` (a row of F, or −1; typically the previous answer of a nearby query): the search
  /// starts there and widens (see the class comment).
  /// With `good_enough` > 0 the search stops at the first candidate whose squared distance is
  /// ≤ good_enough, which is then returned instead of the nearest (a max-of-min computation such
  /// as the Hausdorff distance passes its running maximum: such a sample cannot raise it).
  ClosestPoint closest_point(const Eigen::Vector3d& p, int hint = -1, double good_enough = 0) const;

  /// Squared distance from p to triangle `triangle` (a row of F).
  double squared_distance(const Eigen::Vector3d& p, int triangle) const;

 private:
  struct Node {
    Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
    int first = 0, count = 0;   // the node's triangles are order_[first, first+count)
    int left = -1, right = -1;  // children (−1 at a leaf)
    int parent = -1;            // −1 at the root
  };
  void candidate(const Eigen::Vector3d& p, int triangle, ClosestPoint& best) const;
  // Searches the subtree rooted at node `subtree`, improving best; true once best ≤ good_enough.
  bool search(const Eigen::Vector3d& p, int subtree, double good_enough, ClosestPoint& best) const;
  std::vector<Eigen::Vector3d> corners_;   // 3 per triangle, triangle t at 3t..3t+2
  std::vector<int> order_;                 // triangles in leaf order
  std::vector<Node> nodes_;                // nodes_[0] is the root
  std::vector<int> leafOf_;                // leaf node of each triangle
};

}  // namespace rq
