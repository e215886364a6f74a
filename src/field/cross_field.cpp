// Jumps and valences of a face-based cross field (docs/design.md §4a).
#include "ricciquad/field/cross_field.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {
namespace {

/// x wrapped to (−π, π].
double wrap_angle(double x) {
  const double w = x - 2 * M_PI * std::floor((x + M_PI) / (2 * M_PI));
  return w == -M_PI ? M_PI : w;
}

/// 4·(field angle − edge direction) in the frame of face(h).
double relative_angle4(const CrossField& field, const HalfedgeData<double>& frame, const Mesh& mesh, Halfedge h) {
  return 4 * (field.angle[mesh.face(h)] - frame[h]);
}

}  // namespace

HalfedgeData<double> halfedge_frame_angles(const Mesh& mesh, const CornerData<double>& corner_angles) {
  HalfedgeData<double> a(static_cast<std::size_t>(mesh.nHalfedges()), 0.0);
  for (int f = 0; f < mesh.nFaces(); ++f) {
    a[3 * f] = 0;
    a[3 * f + 1] = M_PI - corner_angles[3 * f + 1];
    a[3 * f + 2] = a[3 * f + 1] + M_PI - corner_angles[3 * f + 2];
  }
  return a;
}

double field_jump(const Mesh& mesh, const CrossField& field, const HalfedgeData<double>& frame, Halfedge h) {
  const Halfedge o = mesh.twin(h);
  const double here = relative_angle4(field, frame, mesh, h);
  const double there = mesh.isBoundary(o) ? 0.0 : relative_angle4(field, frame, mesh, o);
  return wrap_angle(there - here);
}

VertexData<int> field_valences(const Mesh& mesh, const CrossField& field) {
  const HalfedgeData<double> frame = halfedge_frame_angles(mesh, field.corner_angles);
  // Each edge's jump once, in the orientation of halfedge(e), so the two ends see exact negatives.
  EdgeData<double> jump(static_cast<std::size_t>(mesh.nEdges()));
  for (int e = 0; e < mesh.nEdges(); ++e) jump[e] = field_jump(mesh, field, frame, mesh.halfedge(Edge{e}));
  // Jump across the edge of h as seen walking counter-clockwise around head(h): from face(h)
  // outwards, i.e. +jump when h is the edge's own halfedge.
  auto jump_into_next = [&](Halfedge h) {
    return mesh.halfedge(mesh.edge(h)) == h ? jump[mesh.edge(h)] : -jump[mesh.edge(h)];
  };
  VertexData<double> total(static_cast<std::size_t>(mesh.nVertices()), 0.0);
  for (int c = 0; c < mesh.nCorners(); ++c) total[mesh.vertex(Corner{c})] += 4 * field.corner_angles[c];
  for (int c = 0; c < mesh.nCorners(); ++c) {
    // The incoming halfedge prev(h) of the corner at tail(h) is crossed counter-clockwise
    // around tail(h); h itself is an outgoing edge there, crossed from the other side.
    const Halfedge h{c};
    const Halfedge incoming = mesh.prev(h);
    total[mesh.head(incoming)] -= jump_into_next(incoming);
    if (mesh.isBoundary(mesh.twin(h))) total[mesh.tail(h)] -= -jump_into_next(h);   // the boundary edge h, from outside
  }
  VertexData<int> valence(static_cast<std::size_t>(mesh.nVertices()), 4);
  for (int v = 0; v < mesh.nVertices(); ++v) {
    const double k = total[v] / (2 * M_PI);
    valence[v] = static_cast<int>(std::lround(k));
    if (!(std::abs(k - valence[v]) < 1e-6))
      throw std::logic_error("internal error: cross field valence at vertex " + std::to_string(v) + " is " +
                             std::to_string(k) + ", not an integer (inconsistent field jumps)");
  }
  return valence;
}

}  // namespace rq
