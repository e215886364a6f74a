// Splitting the cut graph into segments between its nodes (docs/design.md §6).
#include "ricciquad/cut/cut_graph.h"
#include "ricciquad/layout/layout.h"

namespace rq {

namespace {

/// The interior outgoing halfedge of v along an unvisited cut edge, or none (idx −1).
Halfedge unvisited_cut_halfedge(const Mesh& mesh, const CutGraph& cut, const EdgeData<char>& visited, Vertex v) {
  for (Halfedge h : mesh.outgoingHalfedges(v))
    if (cut.is_cut[mesh.edge(h)] && !visited[mesh.edge(h)]) return h;
  return Halfedge{};
}

}  // namespace

std::vector<CutSegment> cut_segments(const Mesh& mesh, const CutGraph& cut, const VertexData<char>& singular) {
  const VertexData<int> degree = cut_degree(mesh, cut);
  require_vertex_flags(mesh, singular);
  auto is_node = [&](Vertex v) {
    return singular[v] || degree[v] != 2 || mesh.isBoundary(v);
  };
  EdgeData<char> visited(static_cast<std::size_t>(mesh.nEdges()), 0);
  std::vector<CutSegment> segments;
  auto walk = [&](Halfedge first, bool closed) {
    CutSegment segment;
    segment.closed = closed;
    const Vertex start = mesh.tail(first);
    for (Halfedge h = first; h.idx >= 0;) {
      visited[mesh.edge(h)] = 1;
      segment.halfedges.push_back(h);
      const Vertex w = mesh.head(h);
      if (is_node(w) || w == start) break;
      h = unvisited_cut_halfedge(mesh, cut, visited, w);
    }
    segments.push_back(std::move(segment));
  };
  for (int v = 0; v < mesh.nVertices(); ++v) {
    if (!is_node(Vertex{v})) continue;
    for (Halfedge h = unvisited_cut_halfedge(mesh, cut, visited, Vertex{v}); h.idx >= 0;
         h = unvisited_cut_halfedge(mesh, cut, visited, Vertex{v}))
      walk(h, false);
  }
  // Whatever is left are cycles through regular vertices only.
  for (int e = 0; e < mesh.nEdges(); ++e)
    if (cut.is_cut[e] && !visited[e]) walk(mesh.halfedge(Edge{e}), true);
  return segments;
}

}  // namespace rq
