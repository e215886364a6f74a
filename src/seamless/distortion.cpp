// Per-triangle singular-value ratio of the map from the input surface to the uv plane.
#include "ricciquad/seamless/distortion.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace rq {
namespace {

/// σ1/σ2 and the sign of det of a 2×2 matrix [[a, b], [c, d]] via its conformal and
/// anticonformal parts: σ1 = |z| + |w|, σ2 = ||z| − |w||.
struct SingularRatio {
  double ratio;
  double det;
};
SingularRatio singular_ratio(const Eigen::Matrix2d& J) {
  const double z = std::hypot(0.5 * (J(0, 0) + J(1, 1)), 0.5 * (J(1, 0) - J(0, 1)));
  const double w = std::hypot(0.5 * (J(0, 0) - J(1, 1)), 0.5 * (J(1, 0) + J(0, 1)));
  const double s2 = std::abs(z - w);
  return {s2 > 0 ? (z + w) / s2 : HUGE_VAL, J.determinant()};
}

}  // namespace

std::vector<FaceDistortion> face_distortion(const Mesh& mesh, const Eigen::MatrixXd& V, const Layout& layout) {
  std::vector<FaceDistortion> faces(static_cast<std::size_t>(mesh.nFaces()));
  for (int f = 0; f < mesh.nFaces(); ++f) {
    const Eigen::VectorXd p0 = V.row(mesh.vertex(Face{f}, 0).idx), p1 = V.row(mesh.vertex(Face{f}, 1).idx),
                          p2 = V.row(mesh.vertex(Face{f}, 2).idx);
    // The input triangle in an orthonormal frame of its plane, first edge along x.
    const Eigen::VectorXd e1 = p1 - p0, e2 = p2 - p0;
    const double len1 = e1.norm();
    const double x2 = len1 > 0 ? e1.dot(e2) / len1 : 0.0;
    const double y2 = std::sqrt(std::max(0.0, e2.squaredNorm() - x2 * x2));
    FaceDistortion& d = faces[static_cast<std::size_t>(f)];
    d.area = 0.5 * len1 * y2;
    if (!(d.area > 0)) {
      d.area = 0;
      continue;
    }
    Eigen::Matrix2d P, U;
    P << len1, x2, 0, y2;
    const Eigen::Vector2d u0 = layout.uv[mesh.corner(Face{f}, 0)], u1 = layout.uv[mesh.corner(Face{f}, 1)],
                          u2 = layout.uv[mesh.corner(Face{f}, 2)];
    U.col(0) = u1 - u0;
    U.col(1) = u2 - u0;
    const SingularRatio r = singular_ratio(U * P.inverse());
    d.inverted = !(r.det > 0);
    d.ratio = d.inverted ? HUGE_VAL : r.ratio;
  }
  return faces;
}

Distortion conformal_distortion(const Mesh& mesh, const Eigen::MatrixXd& V, const Layout& layout) {
  Distortion d;
  double weighted = 0, area_total = 0, worst = 1;
  for (const FaceDistortion& f : face_distortion(mesh, V, layout)) {
    if (!(f.area > 0)) {
      ++d.degenerate;
      continue;
    }
    if (f.inverted) {
      ++d.inverted;
      continue;
    }
    weighted += f.area * f.ratio;
    area_total += f.area;
    worst = std::max(worst, f.ratio);
  }
  if (area_total > 0) d.mean = weighted / area_total;
  d.max = worst;
  return d;
}

}  // namespace rq
