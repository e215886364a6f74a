// Detection of degenerate triangles in a converged discrete metric.
#include "ricciquad/conformal/degenerate_triangles.h"

#include <cmath>
#include <sstream>

#include "ricciquad/core/error.h"

namespace rq {

void require_nondegenerate_triangles(const Mesh& mesh, const CornerData<double>& angles,
                                     const VertexData<double>& target_angles) {
  int worst_face = -1;
  double worst_angle = min_nondegenerate_angle;
  for (int c = 0; c < mesh.nCorners(); ++c)
    if (angles[c] < worst_angle) {
      worst_angle = angles[c];
      worst_face = mesh.face(Corner{c}).idx;
    }
  if (worst_face < 0) return;

  // Name the face's cone (largest |Θ̂ − regular|), or else its widest corner, where it collapsed.
  int cone = -1, widest = -1;
  double deviation = 0, widest_angle = -1;
  for (int k = 0; k < 3; ++k) {
    const Corner c = mesh.corner(Face{worst_face}, k);
    const Vertex v = mesh.vertex(c);
    const double regular = mesh.isBoundary(v) ? M_PI : 2 * M_PI;
    if (std::abs(target_angles[v] - regular) > deviation) {
      deviation = std::abs(target_angles[v] - regular);
      cone = v.idx;
    }
    if (angles[c] > widest_angle) {
      widest_angle = angles[c];
      widest = v.idx;
    }
  }
  int degenerate = 0;
  for (int c = 0; c < mesh.nCorners(); ++c) degenerate += angles[c] < min_nondegenerate_angle;
  std::ostringstream msg;
  msg << "conformal: the flat metric degenerates face " << worst_face << " (vertices "
      << mesh.vertex(Face{worst_face}, 0).idx << ", " << mesh.vertex(Face{worst_face}, 1).idx << ", "
      << mesh.vertex(Face{worst_face}, 2).idx << "; angle " << widest_angle << " at vertex " << widest << "; "
      << degenerate << " degenerate corners in all): the fixed triangulation cannot carry ";
  if (cone >= 0) msg << "the prescribed angle " << target_angles[cone] << " at vertex " << cone;
  else msg << "the prescribed cone angles there";
  const int where = cone >= 0 ? cone : widest;
  msg << "; refine the mesh near vertex " << where
      << " (refine_around_cones, or a finer input mesh) or move the cones away from it";
  throw NumericalError(msg.str());
}

std::vector<Corner> flattened_corners(const Mesh& mesh, const CornerData<double>& angles) {
  std::vector<Corner> out;
  for (int f = 0; f < mesh.nFaces(); ++f) {
    Corner widest = mesh.corner(Face{f}, 0);
    bool degenerate = false;
    for (int k = 0; k < 3; ++k) {
      const Corner c = mesh.corner(Face{f}, k);
      degenerate |= angles[c] < min_nondegenerate_angle;
      if (angles[c] > angles[widest]) widest = c;
    }
    if (degenerate) out.push_back(widest);
  }
  return out;
}

}  // namespace rq
