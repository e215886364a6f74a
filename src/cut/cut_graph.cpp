// Tree–cotree cut graph (Eppstein 2003; Erickson–Whittlesey 2005) with shortest paths to cones.
#include "ricciquad/cut/cut_graph.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <string>
#include <utility>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/topology.h"

namespace rq {

namespace {

void require_valid_input(const Mesh& mesh, const EdgeData<double>& lengths, const std::vector<int>& cones) {
  require_edge_lengths(mesh, lengths, "cut");
  for (int c : cones)
    if (c < 0 || c >= mesh.nVertices())
      throw InputError("cut: cone vertex " + std::to_string(c) + " is outside 0.." +
                       std::to_string(mesh.nVertices() - 1) + "; give cone vertices of this mesh");
  const std::vector<int> component = vertex_components(mesh);
  if (std::any_of(component.begin(), component.end(), [](int c) { return c != 0; }))
    throw InputError("cut: the mesh has several connected components; cut each component separately");
}

/// (neighbour vertex, edge) pairs around v: the heads of its outgoing interior halfedges and,
/// at a boundary vertex, the tail of the last incoming one.
std::vector<std::pair<int, int>> neighbours(const Mesh& mesh, Vertex v) {
  std::vector<std::pair<int, int>> out;
  const std::vector<Halfedge> fan = mesh.outgoingHalfedges(v);
  for (Halfedge h : fan) out.push_back({mesh.head(h).idx, mesh.edge(h).idx});
  if (mesh.isBoundary(v)) {
    const Halfedge incoming = mesh.prev(fan.back());
    out.push_back({mesh.tail(incoming).idx, mesh.edge(incoming).idx});
  }
  return out;
}

/// Dijkstra distances from the sources along edges; parent_edge[v] is the tree edge towards them.
struct ShortestPathTree {
  VertexData<double> distance;
  VertexData<int> parent_edge;
};

ShortestPathTree shortest_path_tree(const Mesh& mesh, const EdgeData<double>& lengths,
                                    const std::vector<int>& sources) {
  ShortestPathTree tree;
  tree.distance = VertexData<double>(static_cast<std::size_t>(mesh.nVertices()),
                                     std::numeric_limits<double>::infinity());
  tree.parent_edge = VertexData<int>(static_cast<std::size_t>(mesh.nVertices()), -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int s : sources) {
    tree.distance[s] = 0;
    queue.push({0.0, s});
  }
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > tree.distance[v]) continue;
    for (const auto& [w, e] : neighbours(mesh, Vertex{v})) {
      const double dw = d + lengths[e];
      if (dw < tree.distance[w]) {
        tree.distance[w] = dw;
        tree.parent_edge[w] = e;
        queue.push({dw, w});
      }
    }
  }
  return tree;
}

int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

/// Interior edges crossed by a maximum spanning tree of the dual graph that avoids the primal
/// tree, weighted by the length of the loop each edge closes (greedy shortest generators).
EdgeData<char> dual_cotree(const Mesh& mesh, const EdgeData<double>& lengths, const ShortestPathTree& tree) {
  EdgeData<char> in_primal_tree(static_cast<std::size_t>(mesh.nEdges()), 0);
  for (int v = 0; v < mesh.nVertices(); ++v)
    if (tree.parent_edge[v] >= 0) in_primal_tree[tree.parent_edge[v]] = 1;
  std::vector<std::pair<double, int>> candidates;
  for (int e = 0; e < mesh.nEdges(); ++e) {
    if (mesh.isBoundary(Edge{e}) || in_primal_tree[e]) continue;
    const Halfedge h = mesh.halfedge(Edge{e});
    candidates.push_back({tree.distance[mesh.tail(h)] + tree.distance[mesh.head(h)] + lengths[e], e});
  }
  std::sort(candidates.begin(), candidates.end(), std::greater<>());
  std::vector<int> parent(static_cast<std::size_t>(mesh.nFaces()));
  std::iota(parent.begin(), parent.end(), 0);
  EdgeData<char> crossed(static_cast<std::size_t>(mesh.nEdges()), 0);
  int joins = 0;
  for (const auto& [weight, e] : candidates) {
    const Halfedge h = mesh.halfedge(Edge{e});
    const int a = find_root(parent, mesh.face(h).idx), b = find_root(parent, mesh.face(mesh.twin(h)).idx);
    if (a == b) continue;
    parent[a] = b;
    crossed[e] = 1;
    ++joins;
  }
  if (joins != mesh.nFaces() - 1)
    throw NumericalError("cut: the faces are not connected across edges off the shortest-path tree "
                         "(internal error in the tree–cotree construction)");
  return crossed;
}

/// Repeatedly removes dangling cut edges whose free end is neither kept nor on the boundary.
void prune_dangling_edges(const Mesh& mesh, const VertexData<char>& keep, CutGraph& cut) {
  VertexData<int> degree = cut_degree(mesh, cut);
  std::vector<int> leaves;
  auto prunable = [&](int v) { return degree[v] == 1 && !keep[v] && !mesh.isBoundary(Vertex{v}); };
  for (int v = 0; v < mesh.nVertices(); ++v)
    if (prunable(v)) leaves.push_back(v);
  while (!leaves.empty()) {
    const int v = leaves.back();
    leaves.pop_back();
    if (!prunable(v)) continue;
    for (Halfedge h : mesh.outgoingHalfedges(Vertex{v})) {
      if (!cut.is_cut[mesh.edge(h)]) continue;
      cut.is_cut[mesh.edge(h)] = 0;
      --degree[v];
      const int w = mesh.head(h).idx;
      if (--degree[w] == 1 && prunable(w)) leaves.push_back(w);
      break;
    }
  }
}

}  // namespace

CutGraph cut_graph(const Mesh& mesh, const EdgeData<double>& lengths, const std::vector<int>& cone_vertices) {
  require_valid_input(mesh, lengths, cone_vertices);
  VertexData<char> is_cone(static_cast<std::size_t>(mesh.nVertices()), 0);
  int distinct_cones = 0;
  for (int c : cone_vertices)
    if (!is_cone[c]) {
      is_cone[c] = 1;
      ++distinct_cones;
    }
  const bool closed = mesh.boundaryLoops().empty();
  const int euler = mesh.nVertices() - mesh.nEdges() + mesh.nFaces();
  if (closed && euler == 2 && distinct_cones < 2)
    throw InputError("cut: a closed genus-0 surface needs at least 2 cones to be cut into a disk (Gauss–Bonnet "
                     "asks for total curvature 4π there); got " + std::to_string(distinct_cones) + "; add cones");

  // Primal tree: shortest paths from the boundary (all loops at once) or, on a closed surface,
  // from the first cone (vertex 0 without cones), so cone paths and generators stay short.
  std::vector<int> sources;
  for (int v = 0; v < mesh.nVertices(); ++v)
    if (mesh.isBoundary(Vertex{v})) sources.push_back(v);
  if (sources.empty()) sources.push_back(cone_vertices.empty() ? 0 : cone_vertices.front());
  const ShortestPathTree tree = shortest_path_tree(mesh, lengths, sources);

  const EdgeData<char> crossed = dual_cotree(mesh, lengths, tree);
  CutGraph cut;
  cut.is_cut = EdgeData<char>(static_cast<std::size_t>(mesh.nEdges()), 0);
  for (int e = 0; e < mesh.nEdges(); ++e) cut.is_cut[e] = !mesh.isBoundary(Edge{e}) && !crossed[e];
  prune_dangling_edges(mesh, is_cone, cut);
  return cut;
}

}  // namespace rq
