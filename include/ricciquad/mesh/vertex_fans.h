// Manifoldness of vertices in a triangle soup: how many fans of faces meet at each vertex.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "ricciquad/mesh/edge_groups.h"

namespace rq {

/// Number of fans at every vertex: the faces around v split into maximal groups connected
/// through edges at v that have exactly two faces. 1 at a manifold vertex, ≥ 2 at a bow-tie
/// (pinched) vertex, 0 at an unreferenced one. Union–find over corners: O(F).
std::vector<int> vertex_fan_counts(const Eigen::MatrixXi& F, const EdgeGroups& groups, int n_vertices);

}  // namespace rq
