// Consistent orientation of a triangle soup by breadth-first search over faces.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "ricciquad/mesh/edge_groups.h"

namespace rq {

/// Which triangles to reverse so that every manifold edge is traversed in opposite directions
/// by its two faces.
struct FaceOrientation {
  std::vector<char> flip;                 // #F: 1 = reverse this triangle
  std::vector<int> conflict_halfedges;    // one per non-orientable component: a halfedge whose
                                          // edge cannot be oriented consistently (e.g. Möbius)
};

/// Orients each component (faces joined by edges with exactly two faces) by BFS from its
/// lowest-numbered face, then reverses the whole component when that flips fewer faces, so the
/// majority keeps its input orientation. O(F).
FaceOrientation orient_faces(const Eigen::MatrixXi& F, const EdgeGroups& groups);

}  // namespace rq
