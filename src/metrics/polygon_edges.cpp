// Grouping the halfedges of a polygon mesh by undirected edge by sorting endpoint keys.
#include "ricciquad/metrics/polygon_edges.h"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace rq {

EdgeGroups group_polygon_edges(const Eigen::MatrixXi& F) {
  const int nHalfedges = static_cast<int>(F.rows() * F.cols());
  std::vector<std::pair<std::uint64_t, int>> keyed;
  keyed.reserve(static_cast<std::size_t>(nHalfedges));
  for (int h = 0; h < nHalfedges; ++h) {
    const int a = polygon_halfedge_tail(F, h), b = polygon_halfedge_head(F, h);
    if (a == b) continue;
    const auto lo = static_cast<std::uint32_t>(std::min(a, b)), hi = static_cast<std::uint32_t>(std::max(a, b));
    keyed.emplace_back(static_cast<std::uint64_t>(lo) << 32 | hi, h);
  }
  std::sort(keyed.begin(), keyed.end());
  EdgeGroups groups;
  groups.halfedges.reserve(keyed.size());
  for (std::size_t i = 0; i < keyed.size(); ++i) {
    if (i == 0 || keyed[i].first != keyed[i - 1].first) groups.start.push_back(static_cast<int>(i));
    groups.halfedges.push_back(keyed[i].second);
  }
  groups.start.push_back(static_cast<int>(keyed.size()));
  return groups;
}

}  // namespace rq
