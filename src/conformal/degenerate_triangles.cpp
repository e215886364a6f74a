// Detection of degenerate triangles in a converged discrete metric.
#include "ricciquad/conformal/degenerate_triangles.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ricciquad/core/error.h"

namespace rq {

double triangle_margin(double alpha, double beta, double gamma) {
  // Sides are proportional to the sines of the opposite angles (law of sines).
  const double a = std::sin(alpha), b = std::sin(beta), c = std::sin(gamma);
  return std::min({b + c - a, a + c - b, a + b - c}) / (a + b + c);
}

bool is_degenerate_face(const Mesh& mesh, const CornerData<double>& angles, Face f) {
  const double alpha = angles[mesh.corner(f, 0)], beta = angles[mesh.corner(f, 1)], gamma = angles[mesh.corner(f, 2)];
  return std::min({alpha, beta, gamma}) < min_nondegenerate_angle ||
         !(triangle_margin(alpha, beta, gamma) >= min_triangle_margin);
}

void require_nondegenerate_triangles(const Mesh& mesh, const CornerData<double>& angles,
                                     const VertexData<double>& target_angles) {
  // The degenerate face with the smallest corner.
  int worst_face = -1;
  double worst_angle = INFINITY;
  for (int f = 0; f < mesh.nFaces(); ++f) {
    if (!is_degenerate_face(mesh, angles, Face{f})) continue;
    for (int k = 0; k < 3; ++k)
      if (angles[mesh.corner(Face{f}, k)] < worst_angle) {
        worst_angle = angles[mesh.corner(Face{f}, k)];
        worst_face = f;
      }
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
  for (int f = 0; f < mesh.nFaces(); ++f) degenerate += is_degenerate_face(mesh, angles, Face{f});
  std::ostringstream msg;
  msg << "conformal: the flat metric degenerates face " << worst_face << " (vertices "
      << mesh.vertex(Face{worst_face}, 0).idx << ", " << mesh.vertex(Face{worst_face}, 1).idx << ", "
      << mesh.vertex(Face{worst_face}, 2).idx << "; angle " << widest_angle << " at vertex " << widest << "; "
      << degenerate << " degenerate faces in all): the fixed triangulation cannot carry ";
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
    if (!is_degenerate_face(mesh, angles, Face{f})) continue;
    Corner widest = mesh.corner(Face{f}, 0);
    for (int k = 1; k < 3; ++k)
      if (angles[mesh.corner(Face{f}, k)] > angles[widest]) widest = mesh.corner(Face{f}, k);
    out.push_back(widest);
  }
  return out;
}

}  // namespace rq
