// Welding of coincident vertices (STL files store every triangle's corners separately).
#pragma once
#include <Eigen/Core>
#include <vector>

namespace rq {

/// For every row of the #V×3 positions V, the smallest index of the vertex cluster it belongs
/// to, where vertices closer than `tolerance` (Euclidean, ≥ 0; 0 = exact duplicates) are
/// clustered transitively. Spatial hashing on a sorted cell grid: O(V log V). Rows with a
/// non-finite coordinate are never welded.
std::vector<int> weld_coincident_vertices(const Eigen::MatrixXd& V, double tolerance);

}  // namespace rq
