// Euler characteristic, genus, components, boundary loops.
#include "ricciquad/mesh/topology.h"

#include <algorithm>
#include <numeric>
#include <utility>

namespace rq {

std::vector<int> vertex_components(const Mesh& mesh) {
  std::vector<int> parent(static_cast<std::size_t>(mesh.nVertices()));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (int e = 0; e < mesh.nEdges(); ++e) {
    const Halfedge h = mesh.halfedge(Edge{e});
    const int a = find(mesh.tail(h).idx), b = find(mesh.head(h).idx);
    if (a != b) parent[a] = b;
  }
  std::vector<int> id(parent.size(), -1), out(parent.size());
  int next = 0;
  for (std::size_t v = 0; v < parent.size(); ++v) {
    const int r = find(static_cast<int>(v));
    if (id[r] < 0) id[r] = next++;
    out[v] = id[r];
  }
  return out;
}

Topology topology(const Mesh& mesh, const Eigen::MatrixXd& V) {
  Topology t;
  t.vertices = mesh.nVertices();
  t.edges = mesh.nEdges();
  t.faces = mesh.nFaces();
  t.euler = t.vertices - t.edges + t.faces;
  const std::vector<int> comp = vertex_components(mesh);
  t.components = comp.empty() ? 0 : 1 + *std::max_element(comp.begin(), comp.end());
  for (int i = 0; i < static_cast<int>(mesh.boundaryLoops().size()); ++i) {
    double length = 0;
    const std::vector<Halfedge> loop = mesh.boundaryLoop(i);
    for (Halfedge h : loop) length += (V.row(mesh.head(h).idx) - V.row(mesh.tail(h).idx)).norm();
    t.boundary_loop_sizes.push_back(static_cast<int>(loop.size()));
    t.boundary_loop_lengths.push_back(length);
  }
  const int b = static_cast<int>(t.boundary_loop_sizes.size());
  t.genus = (2 * t.components - t.euler - b) / 2;
  return t;
}

bool is_simplicial(const Mesh& mesh) {
  std::vector<std::pair<int, int>> ends;
  ends.reserve(static_cast<std::size_t>(mesh.nEdges()));
  for (int e = 0; e < mesh.nEdges(); ++e) {
    const Halfedge h = mesh.halfedge(Edge{e});
    const int a = mesh.tail(h).idx, b = mesh.head(h).idx;
    if (a == b) return false;
    ends.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(ends.begin(), ends.end());
  return std::adjacent_find(ends.begin(), ends.end()) == ends.end();
}

}  // namespace rq
