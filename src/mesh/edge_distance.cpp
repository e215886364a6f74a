// Dijkstra on the edge graph.
#include "ricciquad/mesh/edge_distance.h"

#include <functional>
#include <queue>
#include <utility>

namespace rq {
namespace {

using Item = std::pair<double, int>;

/// Dijkstra from the queued sources, relaxing only improvements of `distance` below `radius`.
void run(const Mesh& mesh, const EdgeData<double>& lengths, double radius,
         std::priority_queue<Item, std::vector<Item>, std::greater<Item>>& queue, VertexData<double>& distance) {
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[v]) continue;
    Halfedge h = mesh.halfedge(Vertex{v});
    const Halfedge first = h;
    do {
      const int w = mesh.head(h).idx;
      const double dw = d + lengths[mesh.edge(h)];
      if (dw < distance[w] && dw <= radius) {
        distance[w] = dw;
        queue.push({dw, w});
      }
      h = mesh.ccwOutgoing(h);
    } while (h != first);
  }
}

}  // namespace

VertexData<double> edge_distance(const Mesh& mesh, const EdgeData<double>& lengths, const std::vector<int>& sources,
                                 double radius) {
  VertexData<double> distance(static_cast<std::size_t>(mesh.nVertices()), std::numeric_limits<double>::infinity());
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int s : sources) {
    distance[s] = 0;
    queue.push({0.0, s});
  }
  run(mesh, lengths, radius, queue, distance);
  return distance;
}

void lower_edge_distance(const Mesh& mesh, const EdgeData<double>& lengths, int source, double radius,
                         VertexData<double>& distance) {
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  distance[source] = 0;
  queue.push({0.0, source});
  run(mesh, lengths, radius, queue, distance);
}

}  // namespace rq
