// Cotangent formulas for ∂θ/∂ log l, assembled per triangle.
#include "ricciquad/seamless/angle_jacobian.h"

#include <vector>

#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {

Eigen::SparseMatrix<double> corner_angle_jacobian(const Mesh& mesh, const EdgeData<double>& lengths) {
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(9 * static_cast<std::size_t>(mesh.nFaces()));
  for (int f = 0; f < mesh.nFaces(); ++f) {
    // Corner k of face f sits at tail(3f+k) and is opposite the edge of halfedge 3f+(k+1)%3.
    int opposite[3];
    double len[3], cot[3];
    for (int k = 0; k < 3; ++k) {
      opposite[k] = mesh.edge(Halfedge{3 * f + (k + 1) % 3}).idx;
      len[k] = lengths[opposite[k]];
    }
    for (int k = 0; k < 3; ++k) cot[k] = triangle_cotan(len[k], len[(k + 1) % 3], len[(k + 2) % 3]);
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3, k = (i + 2) % 3, c = 3 * f + i;
      entries.emplace_back(c, opposite[i], cot[j] + cot[k]);
      entries.emplace_back(c, opposite[j], -cot[k]);
      entries.emplace_back(c, opposite[k], -cot[j]);
    }
  }
  Eigen::SparseMatrix<double> jacobian(mesh.nCorners(), mesh.nEdges());
  jacobian.setFromTriplets(entries.begin(), entries.end());
  return jacobian;
}

}  // namespace rq
