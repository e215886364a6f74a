// The surface cut open along a cut graph: cut degrees, cut-surface vertices, Euler characteristic.
#include "ricciquad/cut/cut_graph.h"

namespace rq {

VertexData<int> cut_degree(const Mesh& mesh, const CutGraph& cut) {
  require_cut_matches(mesh, cut);
  VertexData<int> degree(static_cast<std::size_t>(mesh.nVertices()), 0);
  for (int e = 0; e < mesh.nEdges(); ++e) {
    if (!cut.is_cut[e]) continue;
    const Halfedge h = mesh.halfedge(Edge{e});
    ++degree[mesh.tail(h)];
    ++degree[mesh.head(h)];
  }
  return degree;
}

CutVertices cut_vertices(const Mesh& mesh, const CutGraph& cut) {
  require_cut_matches(mesh, cut);
  CutVertices out;
  out.id = CornerData<int>(static_cast<std::size_t>(mesh.nCorners()), -1);
  for (int v = 0; v < mesh.nVertices(); ++v) {
    // Corner j and corner j+1 of the counter-clockwise fan share edge(fan[j+1]).
    const std::vector<Halfedge> fan = mesh.outgoingHalfedges(Vertex{v});
    const int n = static_cast<int>(fan.size());
    int start = 0;
    if (!mesh.isBoundary(Vertex{v}))
      for (int j = 0; j < n; ++j)
        if (cut.is_cut[mesh.edge(fan[j])]) {
          start = j;
          break;
        }
    for (int step = 0; step < n; ++step) {
      const Halfedge h = fan[(start + step) % n];
      if (step == 0 || cut.is_cut[mesh.edge(h)]) ++out.count;
      out.id[mesh.corner(h)] = out.count - 1;
    }
  }
  return out;
}

int cut_surface_euler(const Mesh& mesh, const CutGraph& cut) {
  const int vertices = cut_vertices(mesh, cut).count;
  int edges = 0;
  for (int e = 0; e < mesh.nEdges(); ++e) edges += cut.is_cut[e] ? 2 : 1;
  return vertices - edges + mesh.nFaces();
}

}  // namespace rq
