// Fixed-pattern assembly of the cotan Laplacian (docs/design.md §5).
#include "ricciquad/conformal/cotan_laplacian.h"

#include <algorithm>
#include <utility>

#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {

LaplacianPattern laplacian_pattern(const Mesh& mesh, const std::vector<int>& pinned_vertices) {
  LaplacianPattern p;
  const int n = mesh.nVertices();
  p.size = n;
  p.pinned.assign(static_cast<std::size_t>(n), 0);
  for (int v : pinned_vertices) p.pinned[static_cast<std::size_t>(v)] = 1;

  // Column lo(e) holds row hi(e) for every edge e between two free vertices.
  std::vector<int> count(static_cast<std::size_t>(n), 1);   // the diagonal
  auto free_edge = [&](int e, int& lo, int& hi) {
    const Halfedge h = mesh.halfedge(Edge{e});
    lo = std::min(mesh.tail(h).idx, mesh.head(h).idx);
    hi = std::max(mesh.tail(h).idx, mesh.head(h).idx);
    return !p.pinned[lo] && !p.pinned[hi];
  };
  for (int e = 0; e < mesh.nEdges(); ++e) {
    int lo, hi;
    if (free_edge(e, lo, hi)) ++count[lo];
  }
  p.column_start.assign(static_cast<std::size_t>(n) + 1, 0);
  for (int j = 0; j < n; ++j) p.column_start[j + 1] = p.column_start[j] + count[j];

  // Entries as (row, edge) per column, the diagonal tagged with edge −1; then sorted by row.
  std::vector<std::pair<int, int>> entries(static_cast<std::size_t>(p.column_start[n]));
  std::vector<int> fill(p.column_start.begin(), p.column_start.end() - 1);
  for (int j = 0; j < n; ++j) entries[fill[j]++] = {j, -1};
  for (int e = 0; e < mesh.nEdges(); ++e) {
    int lo, hi;
    if (free_edge(e, lo, hi)) entries[fill[lo]++] = {hi, e};
  }
  // Sorted by row, and compacted: the edges of an intrinsic triangulation with several edges
  // between two vertices (Ptolemy flips) share one slot.
  p.row_index.clear();
  p.row_index.reserve(entries.size());
  p.diagonal_slot.assign(static_cast<std::size_t>(n), -1);
  p.edge_slot.assign(static_cast<std::size_t>(mesh.nEdges()), -1);
  std::vector<int> compact_start(static_cast<std::size_t>(n) + 1, 0);
  for (int j = 0; j < n; ++j) {
    std::sort(entries.begin() + p.column_start[j], entries.begin() + p.column_start[j + 1]);
    for (int s = p.column_start[j]; s < p.column_start[j + 1]; ++s) {
      if (s == p.column_start[j] || entries[s].first != entries[s - 1].first)
        p.row_index.push_back(entries[s].first);
      const int slot = static_cast<int>(p.row_index.size()) - 1;
      if (entries[s].second < 0) p.diagonal_slot[j] = slot;
      else p.edge_slot[entries[s].second] = slot;
    }
    compact_start[j + 1] = static_cast<int>(p.row_index.size());
  }
  p.column_start = std::move(compact_start);
  return p;
}

CornerData<double> corner_cotans(const Mesh& mesh, const EdgeData<double>& lengths) {
  return corner_values(mesh, lengths, triangle_cotan);
}

void assemble_cotan_laplacian(const Mesh& mesh, const LaplacianPattern& pattern, const CornerData<double>& cotans,
                              std::vector<double>& values) {
  values.assign(static_cast<std::size_t>(pattern.nonzeros()), 0.0);
  for (int c = 0; c < mesh.nCorners(); ++c) {
    const Halfedge opposite = mesh.next(mesh.halfedge(Corner{c}));
    const double w = 0.5 * cotans[c];
    const int i = mesh.tail(opposite).idx, j = mesh.head(opposite).idx;
    const int slot = pattern.edge_slot[mesh.edge(opposite).idx];
    if (slot >= 0) values[slot] -= w;
    if (!pattern.pinned[i]) values[pattern.diagonal_slot[i]] += w;
    if (!pattern.pinned[j]) values[pattern.diagonal_slot[j]] += w;
  }
  for (int v = 0; v < pattern.size; ++v)
    if (pattern.pinned[v]) values[pattern.diagonal_slot[v]] = 1.0;
}

}  // namespace rq
