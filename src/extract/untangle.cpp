// Smart Laplacian smoothing of the free vertices around folded quads.
#include "ricciquad/extract/untangle.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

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
  std::vector<char> fixed;                   // singular or on the quad mesh's boundary
};

QuadStar quad_star(const QuadMesh& m) {
  const int n = static_cast<int>(m.V.rows());
  QuadStar s{std::vector<std::vector<int>>(static_cast<std::size_t>(n)),
             std::vector<std::vector<int>>(static_cast<std::size_t>(n)), std::vector<char>(static_cast<std::size_t>(n), 0)};
  std::vector<std::set<int>> around(static_cast<std::size_t>(n));
  std::vector<std::vector<int>> edges(static_cast<std::size_t>(n));   // per lower end: the other end, once per quad
  for (int q = 0; q < m.Q.rows(); ++q)
    for (int k = 0; k < 4; ++k) {
      const int a = m.Q(q, k), b = m.Q(q, (k + 1) % 4);
      s.quads[static_cast<std::size_t>(a)].push_back(q);
      around[static_cast<std::size_t>(a)].insert(b);
      around[static_cast<std::size_t>(b)].insert(a);
      // A boundary edge has one quad: it appears once as (a, b) and never as (b, a).
      edges[static_cast<std::size_t>(std::min(a, b))].push_back(std::max(a, b));
    }
  for (int v = 0; v < n; ++v) {
    s.neighbours[static_cast<std::size_t>(v)].assign(around[static_cast<std::size_t>(v)].begin(),
                                                      around[static_cast<std::size_t>(v)].end());
    std::vector<int>& e = edges[static_cast<std::size_t>(v)];
    std::sort(e.begin(), e.end());
    for (std::size_t i = 0; i < e.size();) {
      std::size_t j = i;
      while (j < e.size() && e[j] == e[i]) ++j;
      if (j - i == 1) s.fixed[static_cast<std::size_t>(v)] = s.fixed[static_cast<std::size_t>(e[i])] = 1;
      i = j;
    }
  }
  for (int v : m.singular_vertices) s.fixed[static_cast<std::size_t>(v)] = 1;
  return s;
}

}  // namespace

Eigen::MatrixXd quad_surface_normals(const QuadMesh& quads, const Mesh& mesh, const Eigen::MatrixXd& V) {
  Eigen::MatrixXd normals(quads.Q.rows(), 3);
  for (int q = 0; q < quads.Q.rows(); ++q) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (int j = 0; j < 4; ++j) n += point_normal(mesh, V, quads.points[static_cast<std::size_t>(quads.Q(q, j))]);
    normals.row(q) = n.normalized().transpose();
  }
  return normals;
}

Untangling untangle_quads(QuadMesh& m, const Mesh& mesh, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                          const UntangleOptions& options) {
  Untangling result;
  auto jacobian = [&](int q) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (int j = 0; j < 4; ++j) n += point_normal(mesh, V, m.points[static_cast<std::size_t>(m.Q(q, j))]);
    return quad_scaled_jacobian(m.V.row(m.Q(q, 0)), m.V.row(m.Q(q, 1)), m.V.row(m.Q(q, 2)), m.V.row(m.Q(q, 3)),
                                n.normalized());
  };
  // The quads to improve (below the target), counting the inverted ones among them.
  std::vector<int> low;
  auto find_low = [&](int& inverted) {
    low.clear();
    inverted = 0;
    for (int q = 0; q < m.Q.rows(); ++q) {
      const double j = jacobian(q);
      inverted += !(j > 0);
      if (!(j > options.target_jacobian)) low.push_back(q);
    }
  };
  find_low(result.inverted_before);
  result.below_target_before = static_cast<int>(low.size());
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
        m.points[static_cast<std::size_t>(v)] =
            face_point(f, face_vertex_indices(mesh, f), barycentric_3d(c.point, V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2))));
        m.V.row(v) = surface_position(m.points[static_cast<std::size_t>(v)], V).transpose();
        const double worst = worst_at(v);
        if (worst > best) best = worst, best_point = m.points[static_cast<std::size_t>(v)];
      }
      m.points[static_cast<std::size_t>(v)] = best_point;
      m.V.row(v) = surface_position(best_point, V).transpose();
      if (best_point.face != old_point.face || best_point.vertex != old_point.vertex || best_point.bary != old_point.bary) {
        moved.insert(v);
        any = true;
      }
    }
    find_low(result.inverted_after);
    if (!any) break;
  }
  result.below_target_after = static_cast<int>(low.size());
  result.moved_vertices = static_cast<int>(moved.size());
  return result;
}

}  // namespace rq
