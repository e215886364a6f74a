// T-junctions of a polygon mesh: a vertex lying inside an edge it is not an endpoint of.
#pragma once
#include <Eigen/Core>
#include <vector>

namespace rq {

/// Vertices (ascending, each once) lying within `tolerance` of the interior of an edge of the
/// faces F (#F×k, k ≥ 3, rows as closed polygons) they are not an endpoint of, farther than
/// `tolerance` from both endpoints; only vertices F references are considered. The referenced
/// vertices are bucketed in a uniform grid (spatial hash sorted by cell, cell ≈ mean edge
/// length) and each edge tests the vertices of the cells its bounding box overlaps.
std::vector<int> t_junction_vertices(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, double tolerance);

}  // namespace rq
