// Edge-based shape operator per face, as a 4-fold field (Cohen-Steiner, Morvan 2003).
#include "ricciquad/field/principal_curvature.h"

#include <Eigen/Geometry>
#include <cmath>

namespace rq {
namespace {

Eigen::Vector3d position(const Eigen::MatrixXd& V, Vertex v) { return V.row(v.idx).transpose(); }

Eigen::Vector3d face_normal(const Mesh& mesh, const Eigen::MatrixXd& V, Face f) {
  const Eigen::Vector3d a = position(V, mesh.vertex(f, 0)), b = position(V, mesh.vertex(f, 1)),
                        c = position(V, mesh.vertex(f, 2));
  return (b - a).cross(c - a);
}

}  // namespace

std::vector<std::complex<double>> principal_curvature_field(const Mesh& mesh, const Eigen::MatrixXd& V,
                                                            const HalfedgeData<double>& frame) {
  const int nf = mesh.nFaces();
  std::vector<Eigen::Vector3d> normal(static_cast<std::size_t>(nf));
  std::vector<double> area(static_cast<std::size_t>(nf));
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector3d n = face_normal(mesh, V, Face{f});
    area[f] = 0.5 * n.norm();
    normal[f] = n.normalized();
  }
  // Per face the tensor's deviatoric part as a complex number (A − C) + 2iB, then its square root
  // direction doubled: (A − C + 2iB) has angle 2ψ; the 4-fold field wants 4ψ.
  std::vector<std::complex<double>> q(static_cast<std::size_t>(nf), {0.0, 0.0});
  std::vector<Eigen::Matrix2d> tensor(static_cast<std::size_t>(nf), Eigen::Matrix2d::Zero());
  for (int e = 0; e < mesh.nEdges(); ++e) {
    const Halfedge h = mesh.halfedge(Edge{e}), o = mesh.twin(h);
    if (mesh.isBoundary(o)) continue;
    const int f = mesh.face(h).idx, g = mesh.face(o).idx;
    const Eigen::Vector3d d = position(V, mesh.head(h)) - position(V, mesh.tail(h));
    const double length = d.norm();
    if (!(length > 0)) continue;
    const double beta = std::atan2(normal[f].cross(normal[g]).dot(d / length), normal[f].dot(normal[g]));
    for (const Halfedge side : {h, o}) {
      const double a = frame[side];
      const Eigen::Vector2d t(std::cos(a), std::sin(a));
      tensor[mesh.face(side).idx] += 0.5 * beta * length * t * t.transpose();
    }
  }
  double weighted = 0, total_area = 0;
  for (int f = 0; f < nf; ++f) {
    if (!(area[f] > 0)) continue;
    const Eigen::Matrix2d S = tensor[f] / area[f];
    const std::complex<double> z(S(0, 0) - S(1, 1), 2 * S(0, 1));
    const double anisotropy = std::abs(z);
    q[f] = anisotropy > 0 ? z * z / anisotropy : std::complex<double>(0, 0);
    weighted += area[f] * anisotropy * anisotropy;
    total_area += area[f];
  }
  const double rms = total_area > 0 ? std::sqrt(weighted / total_area) : 0.0;
  if (rms > 0)
    for (auto& z : q) z /= rms;
  return q;
}

}  // namespace rq
