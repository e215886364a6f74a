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

/// The jump from face(h) into a "face" aligned with the edge of h (a boundary or feature edge).
double aligned_jump(const Mesh& mesh, const CrossField& field, const HalfedgeData<double>& frame, Halfedge h) {
  return wrap_angle(0.0 - relative_angle4(field, frame, mesh, h));
}

/// Every edge's jump once, in the orientation of halfedge(e), so the two ends see exact negatives.
class EdgeJumps {
 public:
  EdgeJumps(const Mesh& mesh, const CrossField& field, const HalfedgeData<double>& frame)
      : mesh_(mesh), jump_(static_cast<std::size_t>(mesh.nEdges())) {
    for (int e = 0; e < mesh.nEdges(); ++e) jump_[e] = field_jump(mesh, field, frame, mesh.halfedge(Edge{e}));
  }
  /// The jump across the edge of h from face(h): +jump when h is the edge's own halfedge.
  double from_face_of(Halfedge h) const {
    return mesh_.halfedge(mesh_.edge(h)) == h ? jump_[mesh_.edge(h)] : -jump_[mesh_.edge(h)];
  }

 private:
  const Mesh& mesh_;
  EdgeData<double> jump_;
};

/// (4·angle sum − Σ jumps)/2π at vertex v, checked to be an integer.
int integer_valence(double total, int v) {
  const double k = total / (2 * M_PI);
  const int rounded = static_cast<int>(std::lround(k));
  if (!(std::abs(k - rounded) < 1e-6))
    throw std::logic_error("internal error: cross field valence at vertex " + std::to_string(v) + " is " +
                           std::to_string(k) + ", not an integer (inconsistent field jumps)");
  return rounded;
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
  if (mesh.isBoundary(o)) return aligned_jump(mesh, field, frame, h);
  return wrap_angle(relative_angle4(field, frame, mesh, o) - relative_angle4(field, frame, mesh, h));
}

Halfedge constraint_halfedge(const Mesh& mesh, const CornerData<double>& corner_angles, const EdgeData<char>& feature,
                             Face f) {
  for (int k = 0; k < 3; ++k)
    if (mesh.isBoundary(mesh.twin(Halfedge{3 * f.idx + k}))) return Halfedge{3 * f.idx + k};
  Halfedge best{-1};
  if (feature.raw().empty()) return best;
  double largest_opposite = -1;
  for (int k = 0; k < 3; ++k) {
    const Halfedge h{3 * f.idx + k};
    const double opposite = corner_angles[3 * f.idx + (k + 2) % 3];   // the corner at head(next(h))
    if (feature[mesh.edge(h)] && opposite > largest_opposite) largest_opposite = opposite, best = h;
  }
  return best;
}

VertexData<int> field_valences(const Mesh& mesh, const CrossField& field) {
  const HalfedgeData<double> frame = halfedge_frame_angles(mesh, field.corner_angles);
  const EdgeJumps jumps(mesh, field, frame);
  VertexData<double> total(static_cast<std::size_t>(mesh.nVertices()), 0.0);
  for (int c = 0; c < mesh.nCorners(); ++c) total[mesh.vertex(Corner{c})] += 4 * field.corner_angles[c];
  for (int c = 0; c < mesh.nCorners(); ++c) {
    // The incoming halfedge prev(h) of the corner at tail(h) is crossed counter-clockwise
    // around tail(h); h itself is an outgoing edge there, crossed from the other side.
    const Halfedge h{c};
    const Halfedge incoming = mesh.prev(h);
    total[mesh.head(incoming)] -= jumps.from_face_of(incoming);
    if (mesh.isBoundary(mesh.twin(h))) total[mesh.tail(h)] -= -jumps.from_face_of(h);   // the boundary edge h, from outside
  }
  VertexData<int> valence(static_cast<std::size_t>(mesh.nVertices()), 4);
  for (int v = 0; v < mesh.nVertices(); ++v) valence[v] = integer_valence(total[v], v);
  return valence;
}

VertexData<std::vector<int>> field_sector_valences(const Mesh& mesh, const CrossField& field,
                                                   const EdgeData<char>& feature) {
  VertexData<std::vector<int>> valence(static_cast<std::size_t>(mesh.nVertices()));
  if (feature.raw().empty() || !any_feature(feature)) return valence;
  const HalfedgeData<double> frame = halfedge_frame_angles(mesh, field.corner_angles);
  const EdgeJumps jumps(mesh, field, frame);
  for (int v = 0; v < mesh.nVertices(); ++v) {
    for (const Sector& s : feature_sectors(mesh, feature, Vertex{v})) {
      // From the "face" aligned with the sector's first wall, counter-clockwise through its
      // corners (crossing the edge between consecutive ones), into the one aligned with its last.
      double total = aligned_jump(mesh, field, frame, mesh.halfedge(s.corners.front()));
      for (std::size_t i = 0; i < s.corners.size(); ++i) {
        const Halfedge incoming = mesh.prev(mesh.halfedge(s.corners[i]));
        total += 4 * field.corner_angles[s.corners[i]];
        total -= i + 1 < s.corners.size() ? jumps.from_face_of(incoming) : aligned_jump(mesh, field, frame, incoming);
      }
      valence[v].push_back(integer_valence(total, v));
    }
  }
  return valence;
}

}  // namespace rq
