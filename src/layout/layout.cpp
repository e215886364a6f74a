// Isometric immersion of the cut surface, breadth-first over faces from a central face.
#include "ricciquad/layout/layout.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/layout/closure_least_squares.h"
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

/// The unit vector at angle `angle`.
Eigen::Vector2d unit(double angle) { return Eigen::Vector2d(std::cos(angle), std::sin(angle)); }

/// Rotates and translates `layout` so `points` (a polyline in it) starts at the origin along +u.
void align_to(Layout& layout, const std::vector<Eigen::Vector2d>& points) {
  const RigidMotion motion{-chord_direction(points), Eigen::Vector2d::Zero()};
  const Eigen::Vector2d origin = motion.apply(points.front());
  for (Eigen::Vector2d& p : layout.uv.raw()) p = motion.apply(p) - origin;
}

}  // namespace

Layout layout(const Mesh& mesh, const EdgeData<double>& lengths, const CutGraph& cut,
              const VertexData<char>& singular, Halfedge along) {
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

  // Every halfedge's direction angle is propagated through the face tree (turning by π minus
  // the interior angle at each corner) rather than re-measured from placed points, so rounding
  // adds up instead of being amplified along the search.
  const CornerData<double> angle = corner_angles(mesh, lengths);
  std::vector<double> direction(static_cast<std::size_t>(mesh.nInteriorHalfedges()), 0.0);
  auto turn_around_face = [&](Halfedge h) {
    const Halfedge n = mesh.next(h), p = mesh.prev(h);
    direction[n.idx] = std::remainder(direction[h.idx] + M_PI - angle[mesh.corner(n)], 2 * M_PI);
    direction[p.idx] = std::remainder(direction[n.idx] + M_PI - angle[mesh.corner(p)], 2 * M_PI);
  };
  const int root = search.order.front();
  const Halfedge r = mesh.halfedge(Face{root});
  turn_around_face(r);
  for (std::size_t i = 1; i < search.order.size(); ++i) {
    const Halfedge t{search.entry[search.order[i]]};
    direction[t.idx] = std::remainder(direction[mesh.twin(t).idx] + M_PI, 2 * M_PI);
    turn_around_face(t);
  }
  // A metric flat up to a residual ε does not close up exactly: spread that over all faces,
  // unless the misclosure is within the rounding bound of the propagation (a few ulp of 2π per
  // step along the two search paths that meet at an edge).
  const int depth = search.depth[search.order.back()];
  const double rounding_bound = 8 * std::numeric_limits<double>::epsilon() * 2 * M_PI * (1 + depth);
  const bool balance = max_direction_mismatch(mesh, cut, direction) > rounding_bound;
  if (balance) balance_face_rotations(mesh, cut, root, direction);

  // Each cut vertex is placed once, from the entry vertex of the first face reaching it.
  std::vector<Eigen::Vector2d> position(static_cast<std::size_t>(cut_vertex.count), Eigen::Vector2d::Zero());
  std::vector<char> placed(static_cast<std::size_t>(cut_vertex.count), 0);
  auto id = [&](Halfedge h) { return cut_vertex.id[mesh.corner(h)]; };
  auto place_head = [&](Halfedge h) {   // head(h) from tail(h) along h
    const int head = id(mesh.next(h));
    if (placed[head]) return;
    position[head] = position[id(h)] + lengths[mesh.edge(h)] * unit(direction[h.idx]);
    placed[head] = 1;
  };
  placed[id(r)] = 1;
  place_head(r);
  place_head(mesh.next(r));
  for (std::size_t i = 1; i < search.order.size(); ++i) place_head(mesh.next(Halfedge{search.entry[search.order[i]]}));
  if (balance) least_squares_positions(mesh, cut_vertex, lengths, direction, id(r), position);

  Layout out;
  out.uv = CornerData<Eigen::Vector2d>(static_cast<std::size_t>(mesh.nCorners()), Eigen::Vector2d::Zero());
  for (int c = 0; c < mesh.nCorners(); ++c) out.uv[c] = position[cut_vertex.id[c]];

  const std::vector<BoundaryChain> chains = boundary_chains(mesh, cut, singular);
  if (!chains.empty()) {
    align_to(out, path_uv(mesh, out, chains.front().halfedges));
  } else if (along.idx >= 0) {
    align_to(out, path_uv(mesh, out, {along}));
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
