// Pairing of triangle halfedges into undirected edges, before any halfedge structure exists.
#pragma once
#include <Eigen/Core>
#include <vector>

namespace rq {

/// The halfedges 3t+k (from F(t,k) to F(t,(k+1)%3)) of a triangle soup grouped by undirected
/// edge: group g holds halfedges[start[g] .. start[g+1]). One group per edge; a manifold edge
/// has 1 (boundary) or 2 halfedges, a non-manifold edge more.
struct EdgeGroups {
  std::vector<int> halfedges;
  std::vector<int> start;   // #groups + 1
  int size() const { return static_cast<int>(start.size()) - 1; }
  int count(int g) const { return start[g + 1] - start[g]; }
  int halfedge(int g, int i) const { return halfedges[start[g] + i]; }
};

/// Groups the halfedges of the #F×3 triangles F (indices in 0..n_vertices−1) by undirected edge,
/// by two stable counting sorts (larger endpoint, then smaller): O(F + V). Within a group the
/// halfedges are in increasing order.
EdgeGroups group_halfedges_by_edge(const Eigen::MatrixXi& F, int n_vertices);

/// Tail vertex of triangle halfedge h = 3t+k.
inline int halfedge_tail(const Eigen::MatrixXi& F, int h) { return F(h / 3, h % 3); }
/// Head vertex of triangle halfedge h = 3t+k.
inline int halfedge_head(const Eigen::MatrixXi& F, int h) { return F(h / 3, (h % 3 + 1) % 3); }

}  // namespace rq
