// Points of a flipped triangulation mapped back through its flips (docs/design.md §5).
#include "ricciquad/conformal/flip_correspondence.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

/// A point as the weights of its ray on the quadrilateral's vertices i, j, k, l.
struct QuadWeights {
  double i = 0, j = 0, k = 0, l = 0;
};

}  // namespace

std::vector<FacePoint> map_through_flips(const Mesh& flipped, const FlipHistory& history, const Eigen::VectorXd& u,
                                         const std::vector<FacePoint>& points) {
  // Ray coordinates over the scale-free vectors p: w_a = bary_a·e^{u_a}.
  std::vector<FacePoint> out = points;
  std::vector<std::vector<int>> in_face(static_cast<std::size_t>(flipped.nFaces()));
  for (std::size_t p = 0; p < out.size(); ++p) {
    FacePoint& x = out[p];
    if (x.face < 0 || x.face >= flipped.nFaces()) throw std::logic_error("map_through_flips: point outside the mesh");
    double top = -INFINITY;
    for (int k = 0; k < 3; ++k) top = std::max(top, u[flipped.vertex(Face{x.face}, k).idx]);
    x.bary = x.bary.cwiseMax(0.0);   // round-off of a point on an edge
    for (int k = 0; k < 3; ++k) x.bary[k] *= std::exp(u[flipped.vertex(Face{x.face}, k).idx] - top);
    x.bary = normalized(x.bary);
    in_face[static_cast<std::size_t>(x.face)].push_back(static_cast<int>(p));
  }
  for (auto r = history.flips.rbegin(); r != history.flips.rend(); ++r) {
    const int a = r->face_a, b = r->face_b, sa = r->slot_a, sb = r->slot_b;
    std::vector<int> moving = std::move(in_face[static_cast<std::size_t>(a)]);
    moving.insert(moving.end(), in_face[static_cast<std::size_t>(b)].begin(), in_face[static_cast<std::size_t>(b)].end());
    in_face[static_cast<std::size_t>(a)].clear();
    in_face[static_cast<std::size_t>(b)].clear();
    const Eigen::Vector3d coefficients = fourth_vertex(*r);
    const double alpha = coefficients[0], beta = coefficients[1], gamma = coefficients[2];
    for (int p : moving) {
      FacePoint& x = out[static_cast<std::size_t>(p)];
      // After the flip face a is (k, l, j) from slot sa on, face b is (l, k, i) from slot sb on.
      QuadWeights w;
      if (x.face == a) {
        w.k = x.bary[sa], w.l = x.bary[(sa + 1) % 3], w.j = x.bary[(sa + 2) % 3];
      } else {
        w.l = x.bary[sb], w.k = x.bary[(sb + 1) % 3], w.i = x.bary[(sb + 2) % 3];
      }
      // Before it face a was (i, j, k) from slot sa on, face b (j, i, l) from slot sb on.
      const Eigen::Vector3d over_a(w.i + w.l * alpha, w.j + w.l * beta, w.k + w.l * gamma);   // p_l eliminated
      const Eigen::Vector3d over_b(w.i - w.k * alpha / gamma, w.j - w.k * beta / gamma, w.l + w.k / gamma);   // p_k
      if (over_a.minCoeff() >= over_b.minCoeff()) {
        x.face = a;
        x.bary[sa] = over_a[0], x.bary[(sa + 1) % 3] = over_a[1], x.bary[(sa + 2) % 3] = over_a[2];
      } else {
        x.face = b;
        x.bary[sb] = over_b[1], x.bary[(sb + 1) % 3] = over_b[0], x.bary[(sb + 2) % 3] = over_b[2];
      }
      x.bary = normalized(x.bary.cwiseMax(0.0));
      in_face[static_cast<std::size_t>(x.face)].push_back(p);
    }
  }
  return out;
}

}  // namespace rq
