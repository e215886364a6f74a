// Points of a flipped triangulation mapped back through its flips (docs/design.md §5).
#include "ricciquad/conformal/flip_correspondence.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace rq {

namespace {

/// Coefficients (α, β, γ) of p_l = α p_i + β p_j + γ p_k for the light-cone vectors of a flip's
/// quadrilateral: the Gram matrix of (p_i, p_j, p_k) is −½[[0, a, b], [a, 0, c], [b, c, 0]] with
/// a = l_ij², b = l_ki², c = l_jk², and ⟨p_l, p_·⟩ = −½(l_il², l_lj², l_kl²).
Eigen::Vector3d fourth_vertex(const FlipRecord& r) {
  const double a = r.ij * r.ij, b = r.ki * r.ki, c = r.jk * r.jk;
  const Eigen::Vector3d s(r.il * r.il, r.lj * r.lj, r.kl * r.kl);
  Eigen::Matrix3d inverse;   // of [[0, a, b], [a, 0, c], [b, c, 0]], times 2abc
  inverse << -c * c, b * c, a * c, b * c, -b * b, a * b, a * c, a * b, -a * a;
  return inverse * s / (2 * a * b * c);
}

/// w scaled to sum 1 (a ray's coordinates are defined up to a positive factor).
Eigen::Vector3d normalized(const Eigen::Vector3d& w) { return w / w.sum(); }

/// A point as its weights on the quadrilateral's vertices i, j, k, l.
struct QuadWeights {
  double i = 0, j = 0, k = 0, l = 0;
};

/// Undoes the flips of `history` in reverse order on points grouped by face; `reexpress(record,
/// weights on i, j, k, l)` gives a point of the flipped quadrilateral as weights over the old
/// face (i, j, k) or (j, i, l) in the order (i, j, k) or (j, i, l), and which face.
template <class Reexpress>
void undo_flips(int faces, const FlipHistory& history, std::vector<FacePoint>& points, const Reexpress& reexpress) {
  std::vector<std::vector<int>> in_face(static_cast<std::size_t>(faces));
  for (std::size_t p = 0; p < points.size(); ++p) {
    if (points[p].face < 0 || points[p].face >= faces) throw std::logic_error("map_through_flips: point outside the mesh");
    in_face[static_cast<std::size_t>(points[p].face)].push_back(static_cast<int>(p));
  }
  for (auto r = history.flips.rbegin(); r != history.flips.rend(); ++r) {
    const int a = r->face_a, b = r->face_b, sa = r->slot_a, sb = r->slot_b;
    std::vector<int> moving = std::move(in_face[static_cast<std::size_t>(a)]);
    moving.insert(moving.end(), in_face[static_cast<std::size_t>(b)].begin(), in_face[static_cast<std::size_t>(b)].end());
    in_face[static_cast<std::size_t>(a)].clear();
    in_face[static_cast<std::size_t>(b)].clear();
    for (int p : moving) {
      FacePoint& x = points[static_cast<std::size_t>(p)];
      // After the flip face a is (k, l, j) from slot sa on, face b is (l, k, i) from slot sb on.
      QuadWeights w;
      if (x.face == a) {
        w.k = x.bary[sa], w.l = x.bary[(sa + 1) % 3], w.j = x.bary[(sa + 2) % 3];
      } else {
        w.l = x.bary[sb], w.k = x.bary[(sb + 1) % 3], w.i = x.bary[(sb + 2) % 3];
      }
      // Before it face a was (i, j, k) from slot sa on, face b (j, i, l) from slot sb on.
      const auto [in_a, old] = reexpress(*r, w);
      const int slot = in_a ? sa : sb;
      x.face = in_a ? a : b;
      for (int k = 0; k < 3; ++k) x.bary[(slot + k) % 3] = old[k];
      x.bary = normalized(x.bary.cwiseMax(0.0));
      in_face[static_cast<std::size_t>(x.face)].push_back(p);
    }
  }
}

/// Barycentric coordinates of p in the triangle (a, b, c) of the plane.
Eigen::Vector3d planar_barycentric(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                                   const Eigen::Vector2d& p) {
  auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double area = cross(b - a, c - a);
  return Eigen::Vector3d(cross(b - p, c - p), cross(c - p, a - p), cross(a - p, b - p)) / area;
}

}  // namespace

std::vector<FacePoint> map_through_flips(const Mesh& flipped, const FlipHistory& history, const Eigen::VectorXd& u,
                                         const std::vector<FacePoint>& points) {
  // Ray coordinates over the scale-free vectors p: w_a = bary_a·e^{u_a}.
  std::vector<FacePoint> out = points;
  for (FacePoint& x : out) {
    if (x.face < 0 || x.face >= flipped.nFaces()) throw std::logic_error("map_through_flips: point outside the mesh");
    double top = -INFINITY;
    for (int k = 0; k < 3; ++k) top = std::max(top, u[flipped.vertex(Face{x.face}, k).idx]);
    x.bary = x.bary.cwiseMax(0.0);   // round-off of a point on an edge
    for (int k = 0; k < 3; ++k) x.bary[k] *= std::exp(u[flipped.vertex(Face{x.face}, k).idx] - top);
    x.bary = normalized(x.bary);
  }
  undo_flips(flipped.nFaces(), history, out, [](const FlipRecord& r, const QuadWeights& w) {
    const Eigen::Vector3d coefficients = fourth_vertex(r);
    const double alpha = coefficients[0], beta = coefficients[1], gamma = coefficients[2];
    const Eigen::Vector3d over_a(w.i + w.l * alpha, w.j + w.l * beta, w.k + w.l * gamma);   // p_l eliminated
    const Eigen::Vector3d over_b(w.j - w.k * beta / gamma, w.i - w.k * alpha / gamma, w.l + w.k / gamma);   // p_k
    const bool in_a = over_a.minCoeff() >= over_b.minCoeff();
    return std::pair<bool, Eigen::Vector3d>(in_a, in_a ? over_a : over_b);
  });
  return out;
}

std::vector<FacePoint> map_through_metric_flips(int faces, const FlipHistory& history, const std::vector<FacePoint>& points) {
  std::vector<FacePoint> out = points;
  for (FacePoint& x : out) x.bary = normalized(x.bary.cwiseMax(0.0));
  undo_flips(faces, history, out, [](const FlipRecord& r, const QuadWeights& w) {
    const PlanarQuad q = planar_quad(r.ij, r.jk, r.ki, r.il, r.lj);
    const Eigen::Vector2d x = w.i * q.i + w.j * q.j + w.k * q.k + w.l * q.l;
    const Eigen::Vector3d over_a = planar_barycentric(q.i, q.j, q.k, x), over_b = planar_barycentric(q.j, q.i, q.l, x);
    const bool in_a = over_a.minCoeff() >= over_b.minCoeff();
    return std::pair<bool, Eigen::Vector3d>(in_a, in_a ? over_a : over_b);
  });
  return out;
}

}  // namespace rq
