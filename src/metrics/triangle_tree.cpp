// Axis-aligned bounding-box tree over triangles: median split build, iterative nearest-point query.
#include "ricciquad/metrics/triangle_tree.h"

#include <algorithm>
#include <array>
#include <limits>

#include "ricciquad/core/error.h"
#include "ricciquad/metrics/point_triangle_distance.h"

namespace rq {

namespace {

constexpr int kLeafSize = 4;

// Squared distance from p to the box [lo, hi] (0 inside).
double squared_distance_to_box(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).squaredNorm();
}

}  // namespace

TriangleTree::TriangleTree(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  const int n = static_cast<int>(F.rows());
  if (n == 0) throw InputError("triangle tree: the mesh has no triangles; pass at least one face");
  corners_.resize(3 * static_cast<std::size_t>(n));
  std::vector<Eigen::Vector3d> centroid(static_cast<std::size_t>(n));
  for (int t = 0; t < n; ++t) {
    for (int k = 0; k < 3; ++k) corners_[3 * t + k] = V.row(F(t, k)).transpose();
    centroid[t] = (corners_[3 * t] + corners_[3 * t + 1] + corners_[3 * t + 2]) / 3.0;
  }
  order_.resize(static_cast<std::size_t>(n));
  leafOf_.resize(static_cast<std::size_t>(n));
  for (int t = 0; t < n; ++t) order_[t] = t;
  nodes_.reserve(2 * static_cast<std::size_t>(n / kLeafSize + 1));
  nodes_.push_back(Node{});
  nodes_[0].first = 0;
  nodes_[0].count = n;
  std::vector<int> pending{0};   // nodes whose box and children are still to be made
  while (!pending.empty()) {
    const int id = pending.back();
    pending.pop_back();
    const int first = nodes_[id].first, count = nodes_[id].count;
    Eigen::Vector3d lo = corners_[3 * order_[first]], hi = lo;
    Eigen::Vector3d clo = centroid[order_[first]], chi = clo;
    for (int i = first; i < first + count; ++i) {
      const int t = order_[i];
      for (int k = 0; k < 3; ++k) {
        lo = lo.cwiseMin(corners_[3 * t + k]);
        hi = hi.cwiseMax(corners_[3 * t + k]);
      }
      clo = clo.cwiseMin(centroid[t]);
      chi = chi.cwiseMax(centroid[t]);
    }
    nodes_[id].lo = lo;
    nodes_[id].hi = hi;
    if (count <= kLeafSize) {
      for (int i = first; i < first + count; ++i) leafOf_[order_[i]] = id;
      continue;
    }
    int axis = 0;
    (chi - clo).maxCoeff(&axis);
    const int half = count / 2;
    std::nth_element(order_.begin() + first, order_.begin() + first + half, order_.begin() + first + count,
                     [&](int s, int t) { return centroid[s][axis] < centroid[t][axis]; });
    const int left = static_cast<int>(nodes_.size());
    nodes_.push_back(Node{});
    nodes_.push_back(Node{});
    nodes_[left].first = first;
    nodes_[left].count = half;
    nodes_[left + 1].first = first + half;
    nodes_[left + 1].count = count - half;
    nodes_[left].parent = nodes_[left + 1].parent = id;
    nodes_[id].left = left;
    nodes_[id].right = left + 1;
    pending.push_back(left);
    pending.push_back(left + 1);
  }
}

void TriangleTree::candidate(const Eigen::Vector3d& p, int triangle, ClosestPoint& best) const {
  const Eigen::Vector3d q = closest_point_on_triangle(p, corners_[3 * triangle], corners_[3 * triangle + 1],
                                                      corners_[3 * triangle + 2]);
  const double d2 = (q - p).squaredNorm();
  if (d2 < best.squared_distance) {
    best.squared_distance = d2;
    best.point = q;
    best.triangle = triangle;
  }
}

double TriangleTree::squared_distance(const Eigen::Vector3d& p, int triangle) const {
  ClosestPoint c;
  c.squared_distance = std::numeric_limits<double>::infinity();
  candidate(p, triangle, c);
  return c.squared_distance;
}

bool TriangleTree::search(const Eigen::Vector3d& p, int subtree, double good_enough, ClosestPoint& best) const {
  // Pending nodes with the squared distance of their box, re-checked when popped since the best
  // distance may have shrunk meanwhile. Depth ≤ log2(#F) + 1 and one sibling waits per level.
  struct Pending {
    int node;
    double box_distance;
  };
  std::array<Pending, 128> stack;
  int top = 0;
  stack[top++] = {subtree, squared_distance_to_box(p, nodes_[subtree].lo, nodes_[subtree].hi)};
  while (top > 0) {
    const Pending pending = stack[--top];
    if (pending.box_distance >= best.squared_distance) continue;
    const Node& node = nodes_[pending.node];
    if (node.left < 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        candidate(p, order_[i], best);
        if (best.squared_distance <= good_enough) return true;
      }
      continue;
    }
    const Pending left{node.left, squared_distance_to_box(p, nodes_[node.left].lo, nodes_[node.left].hi)};
    const Pending right{node.right, squared_distance_to_box(p, nodes_[node.right].lo, nodes_[node.right].hi)};
    // Push the farther child first so the nearer one is visited next.
    const Pending& nearer = left.box_distance <= right.box_distance ? left : right;
    const Pending& farther = left.box_distance <= right.box_distance ? right : left;
    if (farther.box_distance < best.squared_distance) stack[top++] = farther;
    if (nearer.box_distance < best.squared_distance) stack[top++] = nearer;
  }
  return false;
}

ClosestPoint TriangleTree::closest_point(const Eigen::Vector3d& p, int hint, double good_enough) const {
  ClosestPoint best;
  best.squared_distance = std::numeric_limits<double>::infinity();
  if (hint < 0 || hint >= static_cast<int>(order_.size())) {
    search(p, 0, good_enough, best);
    return best;
  }
  // From the hint's leaf up to the root, searching at each level the sibling subtree not yet
  // searched: nearby triangles come first, and the leaf plus these siblings cover the tree.
  candidate(p, hint, best);
  if (best.squared_distance <= good_enough) return best;
  int node = leafOf_[hint];
  for (int i = nodes_[node].first; i < nodes_[node].first + nodes_[node].count; ++i) {
    if (order_[i] == hint) continue;
    candidate(p, order_[i], best);
    if (best.squared_distance <= good_enough) return best;
  }
  while (nodes_[node].parent >= 0) {
    const Node& parent = nodes_[nodes_[node].parent];
    if (search(p, parent.left == node ? parent.right : parent.left, good_enough, best)) return best;
    node = nodes_[node].parent;
  }
  return best;
}

}  // namespace rq
