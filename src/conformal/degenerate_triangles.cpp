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

  int cone = -1;
  double deviation = -1;
  for (int k = 0; k < 3; ++k) {
    const Vertex v = mesh.vertex(Face{worst_face}, k);
    const double regular = mesh.isBoundary(v) ? M_PI : 2 * M_PI;
    if (std::abs(target_angles[v] - regular) > deviation) {
      deviation = std::abs(target_angles[v] - regular);
      cone = v.idx;
    }
  }
  int degenerate = 0;
  for (int c = 0; c < mesh.nCorners(); ++c) degenerate += angles[c] < min_nondegenerate_angle;
  std::ostringstream msg;
  msg << "conformal: the flat metric degenerates face " << worst_face << " (vertices "
      << mesh.vertex(Face{worst_face}, 0).idx << ", " << mesh.vertex(Face{worst_face}, 1).idx << ", "
      << mesh.vertex(Face{worst_face}, 2).idx << "; smallest angle " << worst_angle << " rad; " << degenerate
      << " degenerate corners in all): the fixed triangulation cannot carry the prescribed angle "
      << target_angles[cone] << " at vertex " << cone
      << "; refine the mesh near vertex " << cone << " (refine_around_cones, or a finer input mesh) or move the cone";
  throw NumericalError(msg.str());
}

}  // namespace rq
