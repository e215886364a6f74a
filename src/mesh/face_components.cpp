// Edge-connected face components by union–find over edge groups.
#include "ricciquad/mesh/face_components.h"

#include "ricciquad/mesh/disjoint_sets.h"

namespace rq {

FaceComponents face_components(const Eigen::MatrixXi& F, const EdgeGroups& groups) {
  const int nFaces = static_cast<int>(F.rows());
  DisjointSets sets(nFaces);
  for (int g = 0; g < groups.size(); ++g)
    for (int i = 1; i < groups.count(g); ++i) sets.unite(groups.halfedge(g, 0) / 3, groups.halfedge(g, i) / 3);
  FaceComponents result;
  result.component.assign(static_cast<std::size_t>(nFaces), -1);
  std::vector<int> idOfRoot(static_cast<std::size_t>(nFaces), -1);
  for (int t = 0; t < nFaces; ++t) {
    int& id = idOfRoot[sets.find(t)];
    if (id < 0) {
      id = static_cast<int>(result.sizes.size());
      result.sizes.push_back(0);
    }
    result.component[t] = id;
    ++result.sizes[id];
  }
  return result;
}

}  // namespace rq
