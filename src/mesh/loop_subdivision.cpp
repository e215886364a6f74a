// Loop subdivision (Loop 1987; Warren's weights) with B-spline boundary and fixed corners.
#include "ricciquad/mesh/loop_subdivision.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/mesh.h"

namespace rq {

namespace {

// A boundary vertex is a corner when its boundary edges bend by more than this.
constexpr double kCornerBendRadians = 30.0 * M_PI / 180.0;

// The two boundary neighbours of every boundary vertex (−1 for interior vertices).
struct BoundaryNeighbours {
  std::vector<int> previous, next;
};

BoundaryNeighbours boundary_neighbours(const Mesh& mesh) {
  BoundaryNeighbours nb;
  nb.previous.assign(static_cast<std::size_t>(mesh.nVertices()), -1);
  nb.next.assign(static_cast<std::size_t>(mesh.nVertices()), -1);
  for (int h = mesh.nInteriorHalfedges(); h < mesh.nHalfedges(); ++h) {
    const int a = mesh.tail(Halfedge{h}).idx, b = mesh.head(Halfedge{h}).idx;
    nb.next[a] = b;
    nb.previous[b] = a;
  }
  return nb;
}

// Input boundary vertices whose boundary polyline bends by more than kCornerBendRadians.
std::vector<char> boundary_corners(const Mesh& mesh, const Eigen::MatrixXd& V) {
  const BoundaryNeighbours nb = boundary_neighbours(mesh);
  std::vector<char> corner(static_cast<std::size_t>(mesh.nVertices()), 0);
  for (int v = 0; v < mesh.nVertices(); ++v) {
    if (nb.next[v] < 0) continue;
    const Eigen::RowVector3d in = V.row(v) - V.row(nb.previous[v]), out = V.row(nb.next[v]) - V.row(v);
    const double bend = std::atan2(in.cross(out).norm(), in.dot(out));
    corner[v] = bend > kCornerBendRadians;
  }
  return corner;
}

// Warren's simplification of Loop's vertex weight for an interior vertex of valence n.
double warren_beta(int n) { return n == 3 ? 3.0 / 16.0 : 3.0 / (8.0 * n); }

// One round: even (old) vertices keep their indices, odd (edge) vertex of edge e is #V + e.
TriangleArrays subdivide_once(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const std::vector<char>& corner) {
  const Mesh mesh(static_cast<int>(V.rows()), F);
  const int nV = mesh.nVertices(), nE = mesh.nEdges(), nF = mesh.nFaces();
  TriangleArrays out;
  out.V.resize(nV + nE, 3);

  const BoundaryNeighbours nb = boundary_neighbours(mesh);
  for (int v = 0; v < nV; ++v) {
    if (corner[v]) {
      out.V.row(v) = V.row(v);
    } else if (nb.next[v] >= 0) {
      out.V.row(v) = 0.75 * V.row(v) + 0.125 * (V.row(nb.previous[v]) + V.row(nb.next[v]));
    } else {
      const std::vector<Halfedge> ring = mesh.outgoingHalfedges(Vertex{v});
      const int n = static_cast<int>(ring.size());
      const double beta = warren_beta(n);
      Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
      for (Halfedge h : ring) sum += V.row(mesh.head(h).idx);
      out.V.row(v) = (1.0 - n * beta) * V.row(v) + beta * sum;
    }
  }
  for (int e = 0; e < nE; ++e) {
    const Halfedge h = mesh.halfedge(Edge{e});
    const int a = mesh.tail(h).idx, b = mesh.head(h).idx;
    if (mesh.isBoundary(Edge{e})) {
      out.V.row(nV + e) = 0.5 * (V.row(a) + V.row(b));
    } else {
      const int c = mesh.tail(mesh.prev(h)).idx, d = mesh.tail(mesh.prev(mesh.twin(h))).idx;
      out.V.row(nV + e) = 0.375 * (V.row(a) + V.row(b)) + 0.125 * (V.row(c) + V.row(d));
    }
  }

  out.F.resize(4 * nF, 3);
  for (int f = 0; f < nF; ++f) {
    int corners[3], mids[3];   // mids[k]: vertex on the edge from corner k to corner k+1
    for (int k = 0; k < 3; ++k) {
      corners[k] = mesh.vertex(Face{f}, k).idx;
      mids[k] = nV + mesh.edge(Halfedge{3 * f + k}).idx;
    }
    out.F.row(4 * f + 0) << corners[0], mids[0], mids[2];
    out.F.row(4 * f + 1) << mids[0], corners[1], mids[1];
    out.F.row(4 * f + 2) << mids[2], mids[1], corners[2];
    out.F.row(4 * f + 3) << mids[0], mids[1], mids[2];
  }
  return out;
}

}  // namespace

TriangleArrays loop_subdivision(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, int times) {
  if (times < 0) throw InputError("refine: --times must be 0 or more, got " + std::to_string(times));
  if (V.cols() != 3) throw InputError("refine: vertex positions must have 3 coordinates, got " + std::to_string(V.cols()));
  const double faces = static_cast<double>(F.rows()) * std::pow(4.0, times);
  if (3.0 * faces > static_cast<double>(std::numeric_limits<int>::max()))
    throw InputError("refine: " + std::to_string(times) + " subdivisions of " + std::to_string(F.rows()) +
                     " faces would exceed 2^31 corner indices; use fewer --times");
  TriangleArrays current{V, F};
  if (times == 0) return current;
  // Corners are decided on the input and stay the same vertex indices in every round.
  std::vector<char> corner = boundary_corners(Mesh(static_cast<int>(V.rows()), F), V);
  for (int round = 0; round < times; ++round) {
    current = subdivide_once(current.V, current.F, corner);
    corner.resize(static_cast<std::size_t>(current.V.rows()), 0);
  }
  return current;
}

}  // namespace rq
