// Halfedge pairing by two stable counting sorts (upper endpoint, then lower): O(F + V), no map.
#include "ricciquad/mesh/edge_groups.h"

#include <algorithm>

namespace rq {

namespace {

// Stable counting sort of `items` by key[item] ∈ [0, n_keys).
std::vector<int> counting_sort(const std::vector<int>& items, const std::vector<int>& key, int n_keys) {
  std::vector<int> start(static_cast<std::size_t>(n_keys) + 1, 0);
  for (int item : items) ++start[key[item] + 1];
  for (int k = 0; k < n_keys; ++k) start[k + 1] += start[k];
  std::vector<int> sorted(items.size());
  for (int item : items) sorted[start[key[item]]++] = item;
  return sorted;
}

}  // namespace

EdgeGroups group_halfedges_by_edge(const Eigen::MatrixXi& F, int n_vertices) {
  const int nHalfedges = 3 * static_cast<int>(F.rows());
  std::vector<int> lower(static_cast<std::size_t>(nHalfedges)), upper(static_cast<std::size_t>(nHalfedges)),
      halfedges(static_cast<std::size_t>(nHalfedges));
  for (int h = 0; h < nHalfedges; ++h) {
    const int a = halfedge_tail(F, h), b = halfedge_head(F, h);
    lower[h] = std::min(a, b);
    upper[h] = std::max(a, b);
    halfedges[h] = h;
  }
  EdgeGroups groups;
  groups.halfedges = counting_sort(counting_sort(halfedges, upper, n_vertices), lower, n_vertices);
  for (int i = 0; i < nHalfedges; ++i) {
    const int h = groups.halfedges[i], p = i ? groups.halfedges[i - 1] : -1;
    if (i == 0 || lower[h] != lower[p] || upper[h] != upper[p]) groups.start.push_back(i);
  }
  groups.start.push_back(nHalfedges);
  return groups;
}

}  // namespace rq
