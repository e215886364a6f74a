// Halfedge construction and traversal (docs/design.md §3).
#include "ricciquad/mesh/mesh.h"

#include <algorithm>
#include <array>
#include <string>

#include "ricciquad/core/error.h"

namespace rq {

namespace {

struct DirectedEdge {
  int lo, hi, h;
};

}  // namespace

Mesh::Mesh(int n_vertices, const Eigen::MatrixXi& F) {
  if (F.cols() != 3) throw InputError("mesh: faces must be triangles (#F×3 indices)");
  if (F.rows() == 0) throw InputError("mesh: the mesh has no faces");
  nFaces_ = static_cast<int>(F.rows());
  const int nInterior = 3 * nFaces_;
  tail_.resize(nInterior);
  next_.resize(nInterior);
  prev_.resize(nInterior);
  for (int f = 0; f < nFaces_; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = F(f, k);
      if (v < 0 || v >= n_vertices)
        throw InputError("mesh: face " + std::to_string(f) + " references vertex " + std::to_string(v) +
                         ", outside 0.." + std::to_string(n_vertices - 1));
      tail_[3 * f + k] = v;
      next_[3 * f + k] = 3 * f + (k + 1) % 3;
      prev_[3 * f + k] = 3 * f + (k + 2) % 3;
    }
  }

  // Pair halfedges by sorting their undirected keys.
  std::vector<DirectedEdge> keys(nInterior);
  for (int h = 0; h < nInterior; ++h) {
    const int a = tail_[h], b = tail_[next_[h]];
    keys[h] = {std::min(a, b), std::max(a, b), h};
  }
  std::sort(keys.begin(), keys.end(), [](const DirectedEdge& x, const DirectedEdge& y) {
    return x.lo != y.lo ? x.lo < y.lo : (x.hi != y.hi ? x.hi < y.hi : x.h < y.h);
  });
  twin_.assign(nInterior, -1);
  edge_.assign(nInterior, -1);
  std::vector<int> lonely;   // interior halfedges without a partner: they get boundary twins
  for (std::size_t i = 0; i < keys.size();) {
    std::size_t j = i;
    while (j < keys.size() && keys[j].lo == keys[i].lo && keys[j].hi == keys[i].hi) ++j;
    const std::string name = "edge (" + std::to_string(keys[i].lo) + ", " + std::to_string(keys[i].hi) + ")";
    if (j - i > 2)
      throw InputError("mesh: non-manifold " + name + " is shared by " + std::to_string(j - i) +
                       " faces; split the mesh there or remove the extra faces");
    const int e = static_cast<int>(edgeHalfedge_.size());
    const int h0 = keys[i].h;
    edgeHalfedge_.push_back(h0);
    edge_[h0] = e;
    if (j - i == 2) {
      const int h1 = keys[i + 1].h;
      if (tail_[h0] == tail_[h1])
        throw InputError("mesh: faces " + std::to_string(h0 / 3) + " and " + std::to_string(h1 / 3) +
                         " are inconsistently oriented across " + name + "; re-orient them");
      twin_[h0] = h1;
      twin_[h1] = h0;
      edge_[h1] = e;
    } else {
      lonely.push_back(h0);
    }
    i = j;
  }

  // Boundary halfedges, linked along their loops.
  const int nTotal = nInterior + static_cast<int>(lonely.size());
  twin_.resize(nTotal);
  edge_.resize(nTotal);
  tail_.resize(nTotal);
  next_.resize(nTotal, -1);
  prev_.resize(nTotal, -1);
  std::vector<int> boundaryOut(n_vertices, -1);
  for (std::size_t k = 0; k < lonely.size(); ++k) {
    const int h = lonely[k], b = nInterior + static_cast<int>(k);
    twin_[h] = b;
    twin_[b] = h;
    edge_[b] = edge_[h];
    tail_[b] = tail_[next_[h]];
    if (boundaryOut[tail_[b]] != -1)
      throw InputError("mesh: non-manifold vertex " + std::to_string(tail_[b]) +
                       " (several boundary fans meet there, a bow-tie); duplicate the vertex per fan");
    boundaryOut[tail_[b]] = b;
  }
  for (int b = nInterior; b < nTotal; ++b) {
    next_[b] = boundaryOut[tail_[twin_[b]]];
    prev_[next_[b]] = b;
  }

  // Vertex halfedges: prefer the outgoing interior halfedge that starts the boundary fan.
  vertexHalfedge_.assign(n_vertices, -1);
  std::vector<int> faceCount(n_vertices, 0);
  for (int h = 0; h < nInterior; ++h) {
    const int v = tail_[h];
    ++faceCount[v];
    if (vertexHalfedge_[v] == -1 || twin_[h] >= nInterior) vertexHalfedge_[v] = h;
  }
  for (int v = 0; v < n_vertices; ++v) {
    if (vertexHalfedge_[v] == -1)
      throw InputError("mesh: vertex " + std::to_string(v) + " belongs to no face; drop unreferenced vertices");
    int swept = 0;
    Halfedge h{vertexHalfedge_[v]};
    do {
      ++swept;
      h = ccwOutgoing(h);
    } while (!isBoundary(h) && h.idx != vertexHalfedge_[v] && swept <= faceCount[v]);
    if (swept != faceCount[v])
      throw InputError("mesh: non-manifold vertex " + std::to_string(v) +
                       " (its faces form several fans, a bow-tie); duplicate the vertex per fan");
  }

  std::vector<char> seen(nTotal, 0);
  for (int b = nInterior; b < nTotal; ++b) {
    if (seen[b]) continue;
    boundaryLoops_.push_back({b});
    for (int x = b; !seen[x]; x = next_[x]) seen[x] = 1;
  }
}

std::vector<Halfedge> Mesh::outgoingHalfedges(Vertex v) const {
  std::vector<Halfedge> out;
  const Halfedge start = halfedge(v);
  Halfedge h = start;
  do {
    out.push_back(h);
    h = ccwOutgoing(h);
  } while (!isBoundary(h) && h != start);
  return out;
}

int Mesh::degree(Vertex v) const {
  const int faces = static_cast<int>(outgoingHalfedges(v).size());
  return isBoundary(v) ? faces + 1 : faces;
}

std::vector<Halfedge> Mesh::boundaryLoop(int i) const {
  std::vector<Halfedge> loop;
  const Halfedge start = boundaryLoops_[static_cast<std::size_t>(i)];
  Halfedge h = start;
  do {
    loop.push_back(h);
    h = next(h);
  } while (h != start);
  return loop;
}

bool Mesh::flip(Edge e) {
  const int h = edgeHalfedge_[e.idx], t = twin_[h];
  if (t >= 3 * nFaces_ || h / 3 == t / 3) return false;
  const int h1 = next_[h], h2 = next_[h1], t1 = next_[t], t2 = next_[t1];
  const int i = tail_[h], j = tail_[t], k = tail_[h2], l = tail_[t2];
  // Flips that would make a loop edge or whose faces share another edge are not supported.
  if (k == l) return false;
  for (int x : {h1, h2, t1, t2})
    if (twin_[x] / 3 == h / 3 || twin_[x] / 3 == t / 3) return false;
  // Slot contents before the flip: (tail, twin, edge) of the four outer halfedges.
  struct Content { int tail, twin, edge; };
  const Content jk{j, twin_[h1], edge_[h1]}, ki{k, twin_[h2], edge_[h2]}, il{i, twin_[t1], edge_[t1]},
      lj{l, twin_[t2], edge_[t2]};
  // Face of h: k → l (slot h), l → j (h1), j → k (h2); face of t: l → k (t), k → i (t1), i → l (t2).
  auto place = [&](int slot, const Content& c, int old_slot) {
    tail_[slot] = c.tail;
    twin_[slot] = c.twin;
    edge_[slot] = c.edge;
    twin_[c.twin] = slot;
    if (edgeHalfedge_[c.edge] == old_slot) edgeHalfedge_[c.edge] = slot;
    if (vertexHalfedge_[c.tail] == old_slot) vertexHalfedge_[c.tail] = slot;
  };
  place(h1, lj, t2);
  place(h2, jk, h1);
  place(t1, ki, h2);
  place(t2, il, t1);
  tail_[h] = k;
  tail_[t] = l;
  // i and j lose their halfedge along e: any other outgoing one will do (an interior vertex),
  // and a boundary vertex never kept an interior-twinned halfedge such as this one.
  if (vertexHalfedge_[i] == h) vertexHalfedge_[i] = t2;
  if (vertexHalfedge_[j] == t) vertexHalfedge_[j] = h2;
  return true;
}

Eigen::MatrixXi Mesh::faces() const {
  Eigen::MatrixXi F(nFaces_, 3);
  for (int f = 0; f < nFaces_; ++f)
    for (int k = 0; k < 3; ++k) F(f, k) = tail_[3 * f + k];
  return F;
}

}  // namespace rq
