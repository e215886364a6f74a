// Straight pieces of surface-point polylines and their uv lengths.
#include "ricciquad/trace/polyline_pieces.h"

#include <string>

#include "ricciquad/core/error.h"

namespace rq {

std::optional<Eigen::Vector3d> bary_in_face(const Mesh& mesh, const SurfacePoint& point, int f) {
  Eigen::Vector3d bary = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    if (point.bary[i] == 0) continue;
    int k = 0;
    while (k < 3 && mesh.vertex(Face{f}, k).idx != point.corners[i]) ++k;
    if (k == 3) return std::nullopt;
    bary[k] += point.bary[i];
  }
  return bary;
}

int common_face(const Mesh& mesh, const SurfacePoint& p, const SurfacePoint& q) {
  if (p.face >= 0 && bary_in_face(mesh, q, p.face)) return p.face;
  for (int i = 0; i < 3; ++i) {
    if (p.bary[i] == 0) continue;
    for (Halfedge h : mesh.outgoingHalfedges(Vertex{p.corners[i]})) {
      const int f = mesh.face(h).idx;
      if (bary_in_face(mesh, p, f) && bary_in_face(mesh, q, f)) return f;
    }
  }
  return -1;
}

Eigen::Vector2d chart_uv(const CornerData<Eigen::Vector2d>& uv, int f, const Eigen::Vector3d& bary) {
  return bary[0] * uv[3 * f] + bary[1] * uv[3 * f + 1] + bary[2] * uv[3 * f + 2];
}

std::vector<ArcPiece> arc_pieces(const Mesh& mesh, const CornerData<Eigen::Vector2d>& uv,
                                 const std::vector<SurfacePoint>& points, int arc) {
  std::vector<ArcPiece> pieces;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const int f = common_face(mesh, points[i], points[i + 1]);
    if (f < 0)
      throw NumericalError("extract: points " + std::to_string(i) + " and " + std::to_string(i + 1) +
                           " of skeleton arc " + std::to_string(arc) + " share no mesh face");
    ArcPiece piece{f, *bary_in_face(mesh, points[i], f), *bary_in_face(mesh, points[i + 1], f), 0};
    piece.length = (chart_uv(uv, f, piece.to) - chart_uv(uv, f, piece.from)).norm();
    pieces.push_back(piece);
  }
  return pieces;
}

}  // namespace rq
