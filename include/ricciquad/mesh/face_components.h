// Connected components of a triangle soup through shared edges.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "ricciquad/mesh/edge_groups.h"

namespace rq {

/// Component id of every face (0..k−1, numbered by their lowest face) where faces sharing
/// an edge (of any multiplicity) are connected, and the number of faces per component.
struct FaceComponents {
  std::vector<int> component;   // #F
  std::vector<int> sizes;       // #components
};

/// Edge-connected components of the #F×3 triangles F by union–find: O(F).
FaceComponents face_components(const Eigen::MatrixXi& F, const EdgeGroups& groups);

}  // namespace rq
