// Splitting the boundary into chains between corners and cut points (docs/design.md §6).
#include "ricciquad/cut/cut_graph.h"
#include "ricciquad/layout/layout.h"

namespace rq {

std::vector<BoundaryChain> boundary_chains(const Mesh& mesh, const CutGraph& cut, const VertexData<char>& singular) {
  const VertexData<int> degree = cut_degree(mesh, cut);
  require_vertex_flags(mesh, singular);
  std::vector<BoundaryChain> chains;
  for (int i = 0; i < static_cast<int>(mesh.boundaryLoops().size()); ++i) {
    const std::vector<Halfedge> loop = mesh.boundaryLoop(i);
    const int n = static_cast<int>(loop.size());
    auto starts_chain = [&](int j) {
      const Vertex v = mesh.tail(loop[j]);
      return singular[v] || degree[v] > 0;
    };
    int first = 0;
    while (first < n && !starts_chain(first)) ++first;
    if (first == n) {
      BoundaryChain whole;
      whole.halfedges = loop;
      whole.closed = true;
      chains.push_back(std::move(whole));
      continue;
    }
    for (int step = 0; step < n; ++step) {
      const int j = (first + step) % n;
      if (starts_chain(j)) chains.emplace_back();
      chains.back().halfedges.push_back(loop[j]);
    }
  }
  return chains;
}

}  // namespace rq
