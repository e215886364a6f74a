// Isometric immersion of the cut surface, breadth-first over faces from a central face.
#include "ricciquad/layout/layout.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {

namespace {

/// Breadth-first search over faces across non-cut interior edges.
struct FaceSearch {
  std::vector<int> order;        // faces in visiting order
  std::vector<int> entry;        // per face: the halfedge in it through which it was entered (−1 at the root)
  std::vector<int> depth;        // per face: dual distance to the root (−1 when unreached)
};

FaceSearch face_search(const Mesh& mesh, const CutGraph& cut, int root) {
  FaceSearch s;
  s.entry.assign(static_cast<std::size_t>(mesh.nFaces()), -1);
  s.depth.assign(static_cast<std::size_t>(mesh.nFaces()), -1);
  s.depth[root] = 0;
  s.order.push_back(root);
  for (std::size_t i = 0; i < s.order.size(); ++i) {
    const int f = s.order[i];
    for (int k = 0; k < 3; ++k) {
      const Halfedge t = mesh.twin(Halfedge{3 * f + k});
      if (mesh.isBoundary(t) || cut.is_cut[mesh.edge(t)]) continue;
      const int g = mesh.face(t).idx;
      if (s.depth[g] >= 0) continue;
      s.depth[g] = s.depth[f] + 1;
      s.entry[g] = t.idx;
      s.order.push_back(g);
    }
  }
  return s;
}

int deepest(const FaceSearch& s) { return s.order.back(); }

/// A face near the dual centre (double sweep: the face minimising the larger distance to the
/// two ends of an approximate diameter), so the layout's error accumulates over few steps.
int central_face(const Mesh& mesh, const CutGraph& cut) {
  const FaceSearch from_a = face_search(mesh, cut, deepest(face_search(mesh, cut, 0)));
  const FaceSearch from_b = face_search(mesh, cut, deepest(from_a));
  int best = 0;
  for (int f = 1; f < mesh.nFaces(); ++f)
    if (std::max(from_a.depth[f], from_b.depth[f]) < std::max(from_a.depth[best], from_b.depth[best])) best = f;
  return best;
}

/// The point c with |ac| = length at the angle ∠bac = angle, counter-clockwise from a→b.
Eigen::Vector2d place_by_angle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double angle, double length,
                               int face) {
  const Eigen::Vector2d ab = b - a;
  const double norm = ab.norm();
  if (!(norm > 0 && std::isfinite(norm)))
    throw NumericalError("layout: face " + std::to_string(face) +
                         " has a collapsed edge in the plane; the metric is degenerate there (refine the mesh)");
  const Eigen::Vector2d u = ab / norm;
  const double c = std::cos(angle), s = std::sin(angle);
  return a + length * Eigen::Vector2d(c * u.x() - s * u.y(), s * u.x() + c * u.y());
}

/// Angle at corner(h) of its face from the lengths (opposite edge(next(h))).
double corner_angle(const Mesh& mesh, const EdgeData<double>& lengths, Halfedge h) {
  return triangle_angle(lengths[mesh.edge(mesh.next(h))], lengths[mesh.edge(h)], lengths[mesh.edge(mesh.prev(h))]);
}

/// Rotates and translates `layout` so `points` (a polyline in it) starts at the origin along +u.
void align_to(Layout& layout, const std::vector<Eigen::Vector2d>& points) {
  const RigidMotion motion{-chord_direction(points), Eigen::Vector2d::Zero()};
  const Eigen::Vector2d origin = motion.apply(points.front());
  for (Eigen::Vector2d& p : layout.uv.raw()) p = motion.apply(p) - origin;
}

}  // namespace

Layout layout(const Mesh& mesh, const EdgeData<double>& lengths, const CutGraph& cut,
              const VertexData<char>& singular) {
  require_edge_lengths(mesh, lengths, "layout");
  require_vertex_flags(mesh, singular);
  const int euler = cut_surface_euler(mesh, cut);
  if (euler != 1)
    throw InputError("layout: the cut surface has Euler characteristic " + std::to_string(euler) +
                     " instead of 1 (a disk); cut the mesh with cut_graph() first");
  const CutVertices cut_vertex = cut_vertices(mesh, cut);
  const FaceSearch search = face_search(mesh, cut, central_face(mesh, cut));
  if (static_cast<int>(search.order.size()) != mesh.nFaces())
    throw InputError("layout: the cut splits the surface into several pieces; cut it with cut_graph()");

  std::vector<Eigen::Vector2d> position(static_cast<std::size_t>(cut_vertex.count));
  std::vector<char> placed(static_cast<std::size_t>(cut_vertex.count), 0);
  auto place = [&](Halfedge h, const Eigen::Vector2d& p) {
    const int id = cut_vertex.id[mesh.corner(h)];
    if (placed[id]) return;
    position[id] = p;
    placed[id] = 1;
  };
  auto at = [&](Halfedge h) { return position[cut_vertex.id[mesh.corner(h)]]; };

  const int root = search.order.front();
  const Halfedge r = mesh.halfedge(Face{root});
  place(r, Eigen::Vector2d::Zero());
  place(mesh.next(r), Eigen::Vector2d(lengths[mesh.edge(r)], 0.0));
  place(mesh.prev(r), place_by_angle(at(r), at(mesh.next(r)), corner_angle(mesh, lengths, r),
                                     lengths[mesh.edge(mesh.prev(r))], root));
  for (std::size_t i = 1; i < search.order.size(); ++i) {
    // Entered through t: its two endpoints are placed; the third vertex follows from the angle at tail(t).
    const Halfedge t{search.entry[search.order[i]]};
    place(mesh.prev(t), place_by_angle(at(t), at(mesh.next(t)), corner_angle(mesh, lengths, t),
                                       lengths[mesh.edge(mesh.prev(t))], search.order[i]));
  }

  Layout out;
  out.uv = CornerData<Eigen::Vector2d>(static_cast<std::size_t>(mesh.nCorners()), Eigen::Vector2d::Zero());
  for (int c = 0; c < mesh.nCorners(); ++c) out.uv[c] = position[cut_vertex.id[c]];

  const std::vector<BoundaryChain> chains = boundary_chains(mesh, cut, singular);
  if (!chains.empty()) {
    align_to(out, path_uv(mesh, out, chains.front().halfedges));
  } else {
    const std::vector<CutSegment> segments = cut_segments(mesh, cut, singular);
    if (!segments.empty()) align_to(out, path_uv(mesh, out, segments.front().halfedges));
  }
  return out;
}

Layout layout(const Mesh& mesh, const EdgeData<double>& lengths, const CutGraph& cut) {
  return layout(mesh, lengths, cut, singular_vertices(mesh, lengths));
}

}  // namespace rq
