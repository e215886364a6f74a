// Orientation propagation across manifold edges, majority kept per component.
#include "ricciquad/mesh/face_orientation.h"

#include <cstddef>

namespace rq {

FaceOrientation orient_faces(const Eigen::MatrixXi& F, const EdgeGroups& groups) {
  const int nFaces = static_cast<int>(F.rows());
  std::vector<int> partner(static_cast<std::size_t>(3 * nFaces), -1);
  for (int g = 0; g < groups.size(); ++g)
    if (groups.count(g) == 2) {
      partner[groups.halfedge(g, 0)] = groups.halfedge(g, 1);
      partner[groups.halfedge(g, 1)] = groups.halfedge(g, 0);
    }

  FaceOrientation result;
  result.flip.assign(static_cast<std::size_t>(nFaces), 0);
  std::vector<char> visited(static_cast<std::size_t>(nFaces), 0);
  std::vector<int> component;   // faces of the current component, in BFS order (used as queue)
  for (int root = 0; root < nFaces; ++root) {
    if (visited[root]) continue;
    component.assign(1, root);
    visited[root] = 1;
    int conflict = -1, flipped = 0;
    for (std::size_t i = 0; i < component.size(); ++i) {
      const int t = component[i];
      for (int k = 0; k < 3; ++k) {
        const int h = 3 * t + k, p = partner[h];
        if (p < 0) continue;
        const int u = p / 3;
        // Opposite directions are consistent; equal directions need one face reversed.
        const bool sameDirection = halfedge_tail(F, h) == halfedge_tail(F, p);
        const char wanted = static_cast<char>(result.flip[t] ^ static_cast<char>(sameDirection));
        if (!visited[u]) {
          visited[u] = 1;
          result.flip[u] = wanted;
          flipped += wanted;
          component.push_back(u);
        } else if (result.flip[u] != wanted && conflict < 0) {
          conflict = h;
        }
      }
    }
    if (conflict >= 0) result.conflict_halfedges.push_back(conflict);
    if (2 * flipped > static_cast<int>(component.size()))
      for (int t : component) result.flip[t] ^= 1;
  }
  return result;
}

}  // namespace rq
