// Undirected edges of a mesh of k-gons (quad meshes), before any halfedge structure exists.
#pragma once
#include <Eigen/Core>

#include "ricciquad/mesh/edge_groups.h"

namespace rq {

/// The halfedges k·f+i (from F(f,i) to F(f,(i+1)%k)) of the #F×k polygons F grouped by
/// undirected edge, in rq::EdgeGroups form (within a group, increasing halfedge order), by
/// sorting 64-bit (smaller, larger endpoint) keys: O(F log F). Halfedges whose two endpoints
/// coincide (a degenerate face) are left out.
EdgeGroups group_polygon_edges(const Eigen::MatrixXi& F);

/// Tail vertex of halfedge h of the #F×k polygons F.
inline int polygon_halfedge_tail(const Eigen::MatrixXi& F, int h) {
  const int k = static_cast<int>(F.cols());
  return F(h / k, h % k);
}
/// Head vertex of halfedge h of the #F×k polygons F.
inline int polygon_halfedge_head(const Eigen::MatrixXi& F, int h) {
  const int k = static_cast<int>(F.cols());
  return F(h / k, (h % k + 1) % k);
}

}  // namespace rq
