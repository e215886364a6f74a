// Halfedge pairing by counting sort on the smaller endpoint (no map per edge).
#include "ricciquad/mesh/edge_groups.h"

#include <algorithm>

namespace rq {

EdgeGroups group_halfedges_by_edge(const Eigen::MatrixXi& F, int n_vertices) {
  const int nHalfedges = 3 * static_cast<int>(F.rows());
  auto lower = [&](int h) { return std::min(halfedge_tail(F, h), halfedge_head(F, h)); };
  auto upper = [&](int h) { return std::max(halfedge_tail(F, h), halfedge_head(F, h)); };

  std::vector<int> bucketStart(static_cast<std::size_t>(n_vertices) + 1, 0);
  for (int h = 0; h < nHalfedges; ++h) ++bucketStart[lower(h) + 1];
  for (int v = 0; v < n_vertices; ++v) bucketStart[v + 1] += bucketStart[v];
  EdgeGroups groups;
  groups.halfedges.resize(static_cast<std::size_t>(nHalfedges));
  std::vector<int> fill(bucketStart.begin(), bucketStart.end() - 1);
  for (int h = 0; h < nHalfedges; ++h) groups.halfedges[fill[lower(h)]++] = h;

  for (int v = 0; v < n_vertices; ++v) {
    const auto first = groups.halfedges.begin() + bucketStart[v], last = groups.halfedges.begin() + bucketStart[v + 1];
    std::sort(first, last, [&](int a, int b) { return upper(a) != upper(b) ? upper(a) < upper(b) : a < b; });
    for (auto it = first; it != last; ++it)
      if (it == first || upper(*it) != upper(*(it - 1)))
        groups.start.push_back(static_cast<int>(it - groups.halfedges.begin()));
  }
  groups.start.push_back(nHalfedges);
  return groups;
}

}  // namespace rq
