// Topology and conformity of a quad mesh: edge groups, fans and boundary loops by union–find,
// duplicated vertices by welding, T-junctions by a spatial hash.
#include "ricciquad/metrics/quad_topology.h"

#include <vector>

#include "ricciquad/mesh/disjoint_sets.h"
#include "ricciquad/mesh/weld_vertices.h"
#include "ricciquad/metrics/face_arrays.h"
#include "ricciquad/metrics/polygon_edges.h"
#include "ricciquad/metrics/t_junctions.h"

namespace rq {

namespace {

constexpr double kCoincidenceFactor = 1e-12;   // duplicate / T-junction distance: factor · bbox diagonal

// Halfedge after h in its quad.
int next_halfedge(int h) { return 4 * (h / 4) + (h % 4 + 1) % 4; }

// Whether quad q names one vertex twice.
bool repeats_vertex(const Eigen::MatrixXi& Q, int q) {
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (Q(q, i) == Q(q, j)) return true;
  return false;
}

// Number of distinct sets among `members` (indices into `sets`).
int distinct_roots(DisjointSets& sets, const std::vector<int>& members, std::vector<char>& seen) {
  int count = 0;
  for (int m : members) {
    const int root = sets.find(m);
    if (!seen[root]) {
      seen[root] = 1;
      ++count;
    }
  }
  for (int m : members) seen[sets.find(m)] = 0;
  return count;
}

// Referenced vertices within `tolerance` of a lower-index referenced vertex.
int duplicated_vertices(const Eigen::MatrixXd& V, const std::vector<int>& referenced, double tolerance) {
  Eigen::MatrixXd used(static_cast<Eigen::Index>(referenced.size()), 3);
  for (std::size_t i = 0; i < referenced.size(); ++i) used.row(static_cast<Eigen::Index>(i)) = V.row(referenced[i]);
  const std::vector<int> representative = weld_coincident_vertices(used, tolerance);
  int count = 0;
  for (std::size_t i = 0; i < representative.size(); ++i) count += representative[i] != static_cast<int>(i);
  return count;
}

}  // namespace

QuadTopology quad_topology(const Eigen::MatrixXd& V, const Eigen::MatrixXi& Q) {
  check_face_arrays(V, Q, 4, "quad topology");
  QuadTopology out;
  const int nVertices = static_cast<int>(V.rows()), nQuads = static_cast<int>(Q.rows());
  std::vector<char> isReferenced(static_cast<std::size_t>(nVertices), 0);
  for (Eigen::Index i = 0; i < Q.size(); ++i) isReferenced[Q.data()[i]] = 1;
  std::vector<int> referenced;
  for (int v = 0; v < nVertices; ++v)
    if (isReferenced[v]) referenced.push_back(v);
  for (int q = 0; q < nQuads; ++q) out.degenerate_quads += repeats_vertex(Q, q);

  const EdgeGroups edges = group_polygon_edges(Q);
  out.vertices = static_cast<int>(referenced.size());
  out.edges = edges.size();
  out.faces = nQuads;
  out.euler = out.vertices - out.edges + out.faces;
  out.unreferenced_vertices = nVertices - out.vertices;

  DisjointSets corners(4 * nQuads), components(nVertices), boundary(nVertices);
  std::vector<char> onBoundary(static_cast<std::size_t>(nVertices), 0);
  for (int g = 0; g < edges.size(); ++g) {
    const int h = edges.halfedge(g, 0);
    const int a = polygon_halfedge_tail(Q, h), b = polygon_halfedge_head(Q, h);
    components.unite(a, b);
    if (edges.count(g) == 1) {
      boundary.unite(a, b);
      onBoundary[a] = onBoundary[b] = 1;
    } else if (edges.count(g) > 2) {
      ++out.non_manifold_edges;
    } else {
      const int k = edges.halfedge(g, 1);
      if (polygon_halfedge_tail(Q, k) == a) {
        ++out.inconsistent_edges;
      } else {   // the corners at a (and at b) on both sides of the edge belong to one fan
        corners.unite(h, next_halfedge(k));
        corners.unite(k, next_halfedge(h));
      }
    }
  }
  std::vector<std::vector<int>> cornersAt(static_cast<std::size_t>(nVertices));
  for (int c = 0; c < 4 * nQuads; ++c) cornersAt[Q(c / 4, c % 4)].push_back(c);
  std::vector<char> seenCorner(static_cast<std::size_t>(4 * nQuads), 0), seenVertex(isReferenced.size(), 0);
  for (int v : referenced) out.non_manifold_vertices += distinct_roots(corners, cornersAt[v], seenCorner) > 1;
  out.components = distinct_roots(components, referenced, seenVertex);
  std::vector<int> boundaryVertices;
  for (int v : referenced)
    if (onBoundary[v]) boundaryVertices.push_back(v);
  out.boundary_loops = distinct_roots(boundary, boundaryVertices, seenVertex);

  const double tolerance = kCoincidenceFactor * referenced_bbox_diagonal(V, Q);
  out.duplicated_vertices = duplicated_vertices(V, referenced, tolerance);
  out.t_junctions = static_cast<int>(t_junction_vertices(V, Q, tolerance).size());
  out.manifold = out.degenerate_quads == 0 && out.non_manifold_edges == 0 && out.inconsistent_edges == 0 &&
                 out.non_manifold_vertices == 0;
  out.conforming = out.manifold && out.duplicated_vertices == 0 && out.t_junctions == 0;
  return out;
}

}  // namespace rq
