// Halfedge mesh with typed handles and per-element data (docs/design.md §3, after geometry-central).
//
// Layout: face f owns the interior halfedges 3f, 3f+1, 3f+2 in counter-clockwise order, so a
// corner is the same index as its halfedge (the corner of halfedge h sits at tail(h) in face(h)).
// Boundary halfedges follow at indices >= 3·#F and have face() == -1; their next() walks the
// boundary loop. Edge e has halfedge(e) interior, and twin() pairs the two halfedges of an edge.
#pragma once
#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace rq {

struct Vertex   { int idx = -1; };
struct Halfedge { int idx = -1; };
struct Edge     { int idx = -1; };
struct Face     { int idx = -1; };
struct Corner   { int idx = -1; };   // == index of the interior halfedge leaving the corner's vertex

inline bool operator==(Vertex a, Vertex b) { return a.idx == b.idx; }
inline bool operator==(Halfedge a, Halfedge b) { return a.idx == b.idx; }
inline bool operator==(Edge a, Edge b) { return a.idx == b.idx; }
inline bool operator==(Face a, Face b) { return a.idx == b.idx; }
inline bool operator!=(Vertex a, Vertex b) { return a.idx != b.idx; }
inline bool operator!=(Halfedge a, Halfedge b) { return a.idx != b.idx; }

/// Per-element data indexed by a typed handle: VertexData<double>, CornerData<Eigen::Vector2d>, ...
template <class Element, class T>
class MeshData {
 public:
  MeshData() = default;
  MeshData(std::size_t n, const T& value = T()) : values_(n, value) {}
  T& operator[](Element e) { return values_[static_cast<std::size_t>(e.idx)]; }
  const T& operator[](Element e) const { return values_[static_cast<std::size_t>(e.idx)]; }
  T& operator[](int i) { return values_[static_cast<std::size_t>(i)]; }
  const T& operator[](int i) const { return values_[static_cast<std::size_t>(i)]; }
  std::size_t size() const { return values_.size(); }
  std::vector<T>& raw() { return values_; }
  const std::vector<T>& raw() const { return values_; }

 private:
  std::vector<T> values_;
};
template <class T> using VertexData = MeshData<Vertex, T>;
template <class T> using HalfedgeData = MeshData<Halfedge, T>;
template <class T> using EdgeData = MeshData<Edge, T>;
template <class T> using FaceData = MeshData<Face, T>;
template <class T> using CornerData = MeshData<Corner, T>;

/// Connectivity of an oriented, manifold, triangle mesh (possibly with boundary).
class Mesh {
 public:
  Mesh() = default;
  /// Builds the halfedge structure from #F×3 vertex indices of a validated triangle mesh with
  /// n_vertices vertices; throws InputError when F is not an oriented 2-manifold (see validate.h).
  Mesh(int n_vertices, const Eigen::MatrixXi& F);

  int nVertices() const { return static_cast<int>(vertexHalfedge_.size()); }
  int nFaces() const { return nFaces_; }
  int nEdges() const { return static_cast<int>(edgeHalfedge_.size()); }
  int nHalfedges() const { return static_cast<int>(twin_.size()); }
  int nInteriorHalfedges() const { return 3 * nFaces_; }
  int nCorners() const { return 3 * nFaces_; }

  Halfedge twin(Halfedge h) const { return {twin_[h.idx]}; }
  Halfedge next(Halfedge h) const { return {next_[h.idx]}; }
  Halfedge prev(Halfedge h) const { return {prev_[h.idx]}; }
  Vertex tail(Halfedge h) const { return {tail_[h.idx]}; }
  Vertex head(Halfedge h) const { return {tail_[next_[h.idx]]}; }
  Edge edge(Halfedge h) const { return {edge_[h.idx]}; }
  Face face(Halfedge h) const { return {h.idx < 3 * nFaces_ ? h.idx / 3 : -1}; }
  bool isBoundary(Halfedge h) const { return h.idx >= 3 * nFaces_; }

  Halfedge halfedge(Edge e) const { return {edgeHalfedge_[e.idx]}; }   // always interior
  Halfedge halfedge(Face f) const { return {3 * f.idx}; }
  Halfedge halfedge(Corner c) const { return {c.idx}; }
  Corner corner(Halfedge h) const { return {h.idx}; }                 // h must be interior
  Vertex vertex(Corner c) const { return tail(Halfedge{c.idx}); }
  Face face(Corner c) const { return {c.idx / 3}; }
  Corner corner(Face f, int k) const { return {3 * f.idx + k}; }      // k in {0,1,2}
  Vertex vertex(Face f, int k) const { return {tail_[3 * f.idx + k]}; }
  bool isBoundary(Edge e) const { return isBoundary(twin(halfedge(e))); }

  /// Outgoing interior halfedge of v; for a boundary vertex, the one whose twin is a boundary
  /// halfedge, so that ccwOutgoing() from it sweeps every face around v once.
  Halfedge halfedge(Vertex v) const { return {vertexHalfedge_[v.idx]}; }
  bool isBoundary(Vertex v) const { return isBoundary(twin(halfedge(v))); }
  /// Next outgoing halfedge counter-clockwise around tail(h) (may be a boundary halfedge).
  Halfedge ccwOutgoing(Halfedge h) const { return twin(prev(h)); }
  /// Outgoing interior halfedges of v in counter-clockwise order (one per incident face).
  std::vector<Halfedge> outgoingHalfedges(Vertex v) const;
  int degree(Vertex v) const;   // number of incident edges

  /// One boundary halfedge per boundary loop, in a fixed order.
  const std::vector<Halfedge>& boundaryLoops() const { return boundaryLoops_; }
  /// The boundary halfedges of loop i in walking order.
  std::vector<Halfedge> boundaryLoop(int i) const;

  /// #F×3 vertex indices (counter-clockwise per face).
  Eigen::MatrixXi faces() const;

  /// Edge flip (docs/design.md §5, intrinsic Delaunay flips): interior edge e = (i, j) between
  /// faces (i, j, k) and (j, i, l) becomes (k, l), between faces (k, l, j) and (l, k, i). The two
  /// faces keep their indices, e keeps its index and halfedge(e) its slot, which now runs k → l;
  /// the four outer halfedges move to the slots of their new corners. Returns false (and changes
  /// nothing) for a boundary edge, for k = l (the new edge would be a loop) and when the two
  /// faces share another edge. The result may have several edges between two vertices: an
  /// intrinsic triangulation need not be simplicial.
  bool flip(Edge e);

 private:
  int nFaces_ = 0;
  std::vector<int> twin_, next_, prev_, tail_, edge_;
  std::vector<int> edgeHalfedge_, vertexHalfedge_;
  std::vector<Halfedge> boundaryLoops_;
};

}  // namespace rq
