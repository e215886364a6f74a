// Fans around each vertex: union of the two corners at each endpoint of a two-face edge.
#include "ricciquad/mesh/vertex_fans.h"

#include "ricciquad/mesh/disjoint_sets.h"

namespace rq {

std::vector<int> vertex_fan_counts(const Eigen::MatrixXi& F, const EdgeGroups& groups, int n_vertices) {
  const int nCorners = 3 * static_cast<int>(F.rows());
  // Corner 3t+k sits at F(t,k); halfedge 3t+k starts there and its next corner is its head.
  auto cornerAt = [&](int h, int v) { return halfedge_tail(F, h) == v ? h : 3 * (h / 3) + (h % 3 + 1) % 3; };
  DisjointSets fans(nCorners);
  for (int g = 0; g < groups.size(); ++g) {
    if (groups.count(g) != 2) continue;
    const int h0 = groups.halfedge(g, 0), h1 = groups.halfedge(g, 1);
    for (int v : {halfedge_tail(F, h0), halfedge_head(F, h0)}) fans.unite(cornerAt(h0, v), cornerAt(h1, v));
  }
  std::vector<int> count(static_cast<std::size_t>(n_vertices), 0);
  for (int c = 0; c < nCorners; ++c)
    if (fans.find(c) == c) ++count[F(c / 3, c % 3)];
  return count;
}

}  // namespace rq
