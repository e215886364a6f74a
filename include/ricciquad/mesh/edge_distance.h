// Shortest edge-path distances (Dijkstra on the edge graph with Euclidean edge lengths).
#pragma once
#include <limits>
#include <vector>

#include "ricciquad/mesh/mesh.h"

namespace rq {

/// Distance along edges from the nearest of `sources` to every vertex, not searched beyond
/// `radius` (vertices farther away keep +∞). `lengths` per edge.
VertexData<double> edge_distance(const Mesh& mesh, const EdgeData<double>& lengths, const std::vector<int>& sources,
                                 double radius = std::numeric_limits<double>::infinity());

/// Lowers `distance` to the distance from `source` wherever that is smaller and below `radius`
/// (adds one source to an existing distance field without starting over).
void lower_edge_distance(const Mesh& mesh, const EdgeData<double>& lengths, int source, double radius,
                         VertexData<double>& distance);

}  // namespace rq
