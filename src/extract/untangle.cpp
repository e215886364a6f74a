// Smart Laplacian smoothing of the free vertices around folded quads.
#include "ricciquad/extract/untangle.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "ricciquad/metrics/polygon_edges.h"
#include "ricciquad/metrics/quad_quality.h"
#include "ricciquad/metrics/triangle_tree.h"

namespace rq {
namespace {

Eigen::Vector3d face_normal(const Mesh& mesh, const Eigen::MatrixXd& V, int f) {
  const Eigen::Vector3d a = V.row(mesh.vertex(Face{f}, 0).idx), b = V.row(mesh.vertex(Face{f}, 1).idx),
                        c = V.row(mesh.vertex(Face{f}, 2).idx);
  return (b - a).cross(c - a);
}

/// Unit normal of the surface at a point: its face's, or the area-weighted one around a vertex.
Eigen::Vector3d point_normal(const Mesh& mesh, const Eigen::MatrixXd& V, const SurfacePoint& p) {
  if (p.vertex < 0) return face_normal(mesh, V, p.face).normalized();
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (Halfedge h : mesh.outgoingHalfedges(Vertex{p.vertex}))
    if (!mesh.isBoundary(h)) n += face_normal(mesh, V, mesh.face(h).idx);
  return n.normalized();
}

/// Barycentric coordinates of the point x of triangle (a, b, c) in 3D (clamped to the triangle).
Eigen::Vector3d barycentric_3d(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double area = n.squaredNorm();
  if (!(area > 0)) return Eigen::Vector3d(1, 0, 0);
  Eigen::Vector3d w((c - b).cross(x - b).dot(n), (a - c).cross(x - c).dot(n), (b - a).cross(x - a).dot(n));
  w = w.cwiseMax(0.0);
  return w / w.sum();
}

/// The quad mesh's vertex adjacency and the state the smoothing reads.
struct QuadStar {
  std::vector<std::vector<int>> quads;       // per vertex: its quads
  std::vector<std::vector<int>> neighbours;  // per vertex: its edge neighbours
  std::vector<char> fixed;                   // singular, on a feature arc, or on the quad mesh's boundary (an edge of one quad)
};

QuadStar quad_star(const QuadMesh& m) {
  const std::size_t n = static_cast<std::size_t>(m.V.rows());
  QuadStar s{std::vector<std::vector<int>>(n), std::vector<std::vector<int>>(n), std::vector<char>(n, 0)};
  for (int q = 0; q < m.Q.rows(); ++q)
    for (int k = 0; k < 4; ++k) s.quads[static_cast<std::size_t>(m.Q(q, k))].push_back(q);
  const EdgeGroups edges = group_polygon_edges(m.Q);
  for (int g = 0; g < edges.size(); ++g) {
    const int h = edges.halfedge(g, 0);
    const int a = polygon_halfedge_tail(m.Q, h), b = polygon_halfedge_head(m.Q, h);
    s.neighbours[static_cast<std::size_t>(a)].push_back(b);
    s.neighbours[static_cast<std::size_t>(b)].push_back(a);
    if (edges.count(g) == 1) s.fixed[static_cast<std::size_t>(a)] = s.fixed[static_cast<std::size_t>(b)] = 1;
  }
  for (int v : m.singular_vertices) s.fixed[static_cast<std::size_t>(v)] = 1;
  for (int v : m.feature_vertices) s.fixed[static_cast<std::size_t>(v)] = 1;
  return s;
}

/// The unit surface normal at quad q: the normalized sum of the normals at its four points; where
/// they cancel (a quad folded over a sharp edge or corner of the surface), its own (Newell) normal,
/// else the first point's, so the quality measure always has a direction.
Eigen::Vector3d quad_surface_normal(const QuadMesh& quads, const Mesh& mesh, const Eigen::MatrixXd& V, int q) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero(), own = Eigen::Vector3d::Zero();
  for (int j = 0; j < 4; ++j) {
    n += point_normal(mesh, V, quads.points[static_cast<std::size_t>(quads.Q(q, j))]);
    const Eigen::Vector3d a = quads.V.row(quads.Q(q, j)), b = quads.V.row(quads.Q(q, (j + 1) % 4));
    own += a.cross(b);
  }
  if (n.norm() > 1e-9) return n.normalized();
  if (own.norm() > 0) return own.normalized();
  return point_normal(mesh, V, quads.points[static_cast<std::size_t>(quads.Q(q, 0))]);
}

}  // namespace

Eigen::MatrixXd quad_surface_normals(const QuadMesh& quads, const Mesh& mesh, const Eigen::MatrixXd& V) {
  Eigen::MatrixXd normals(quads.Q.rows(), 3);
  for (int q = 0; q < quads.Q.rows(); ++q) normals.row(q) = quad_surface_normal(quads, mesh, V, q).transpose();
  return normals;
}

Untangling untangle_quads(QuadMesh& m, const Mesh& mesh, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                          const UntangleOptions& options) {
  Untangling result;
  auto jacobian = [&](int q) {
    return quad_scaled_jacobian(m.V.row(m.Q(q, 0)), m.V.row(m.Q(q, 1)), m.V.row(m.Q(q, 2)), m.V.row(m.Q(q, 3)),
                                quad_surface_normal(m, mesh, V, q));
  };
  // Every quad's scaled Jacobian, kept up to date as vertices move; `low` are the quads at or
  // below the target.
  std::vector<double> sj(static_cast<std::size_t>(m.Q.rows()));
  for (int q = 0; q < m.Q.rows(); ++q) sj[static_cast<std::size_t>(q)] = jacobian(q);
  std::vector<int> low;
  auto count = [&](int& inverted, int& below) {
    low.clear();
    inverted = 0;
    for (int q = 0; q < m.Q.rows(); ++q) {
      inverted += !(sj[static_cast<std::size_t>(q)] > 0);
      if (!(sj[static_cast<std::size_t>(q)] > options.target_jacobian)) low.push_back(q);
    }
    below = static_cast<int>(low.size());
  };
  count(result.inverted_before, result.below_target_before);
  result.inverted_after = result.inverted_before;
  result.below_target_after = result.below_target_before;
  if (low.empty()) return result;
  const QuadStar star = quad_star(m);
  const TriangleTree tree(V, F);
  std::set<int> moved;
  auto worst_at = [&](int v) {
    double worst = 1;
    for (int q : star.quads[static_cast<std::size_t>(v)]) worst = std::min(worst, jacobian(q));
    return worst;
  };
  for (int sweep = 0; sweep < options.sweeps && !low.empty(); ++sweep) {
    // The free vertices of the quads below the target and of the quads around them.
    std::set<int> active;
    for (int q : low)
      for (int k = 0; k < 4; ++k) {
        const int v = m.Q(q, k);
        active.insert(v);
        for (int w : star.neighbours[static_cast<std::size_t>(v)]) active.insert(w);
      }
    bool any = false;
    for (int v : active) {
      if (star.fixed[static_cast<std::size_t>(v)]) continue;
      const std::vector<int>& around = star.neighbours[static_cast<std::size_t>(v)];
      const Eigen::Vector3d x = m.V.row(v).transpose();
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      double reach = 0;   // mean distance to the neighbours
      for (int w : around) {
        mean += m.V.row(w).transpose();
        reach += (m.V.row(w).transpose() - x).norm();
      }
      mean /= static_cast<double>(around.size());
      reach /= static_cast<double>(around.size());
      const SurfacePoint old_point = m.points[static_cast<std::size_t>(v)];
      // Candidates: toward the neighbours' mean (smart Laplacian), then a compass search in the
      // tangent plane (8 directions, 3 radii) for the vertices the mean cannot unfold (a
      // reflex corner at a fixed cone needs the points beside it turned around the cone).
      const Eigen::Vector3d n = point_normal(mesh, V, old_point);
      const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
      std::vector<Eigen::Vector3d> candidates;
      for (double t : {1.0, 0.5, 0.25}) candidates.push_back(x + t * (mean - x));
      for (double r : {0.5, 0.25, 0.1})
        for (int k = 0; k < 8; ++k)
          candidates.push_back(x + r * reach * (std::cos(k * M_PI / 4) * e1 + std::sin(k * M_PI / 4) * e2));
      double best = worst_at(v);
      SurfacePoint best_point = old_point;
      for (const Eigen::Vector3d& target : candidates) {
        const ClosestPoint c = tree.closest_point(target, old_point.face);
        // Off the surface by more than half the step: another sheet; not taken.
        if (c.squared_distance > 0.25 * (target - x).squaredNorm()) continue;
        const int f = c.triangle;
        const SurfacePoint p =
            face_point(f, face_vertex_indices(mesh, f), barycentric_3d(c.point, V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2))));
        // Projected onto the boundary (barycentric_3d clamps to exact zeros): the target lies off
        // a planar or open surface, and an inner vertex there would touch the quad mesh's boundary.
        if (on_mesh_boundary(mesh, p)) continue;
        m.points[static_cast<std::size_t>(v)] = p;
        m.V.row(v) = surface_position(m.points[static_cast<std::size_t>(v)], V).transpose();
        const double worst = worst_at(v);
        if (worst > best) best = worst, best_point = m.points[static_cast<std::size_t>(v)];
      }
      m.points[static_cast<std::size_t>(v)] = best_point;
      m.V.row(v) = surface_position(best_point, V).transpose();
      if (best_point.face != old_point.face || best_point.vertex != old_point.vertex || best_point.bary != old_point.bary) {
        for (int q : star.quads[static_cast<std::size_t>(v)]) sj[static_cast<std::size_t>(q)] = jacobian(q);
        moved.insert(v);
        any = true;
      }
    }
    count(result.inverted_after, result.below_target_after);
    if (!any) break;
  }
  result.moved_vertices = static_cast<int>(moved.size());
  return result;
}

}  // namespace rq
