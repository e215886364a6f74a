// Spreading a nearly flat metric's closure error over its layout by two linear least-squares solves.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "ricciquad/cut/cut_graph.h"
#include "ricciquad/mesh/mesh.h"

namespace rq {

/// Largest mismatch, over the non-cut interior edges, between the directions (one angle per
/// interior halfedge) that the edge's two halfedges get: |direction(twin) − direction(h) − π|
/// wrapped to [0, π]; 0 for a layout that closes up exactly.
double max_direction_mismatch(const Mesh& mesh, const CutGraph& cut, const std::vector<double>& direction);

/// Adds to every face a rotation offset (the same for its three halfedges in `direction`, one
/// angle per interior halfedge) minimising, over the non-cut interior edges, the squared
/// mismatch of the two directions an edge gets (they should differ by π); face `root` stays.
/// The mismatches around a vertex sum to its curvature residual, so a metric flat up to ε is
/// laid out with rotation errors of order ε per face instead of the residual summed over a
/// whole region (dual-graph Laplacian, sparse LDLᵀ).
void balance_face_rotations(const Mesh& mesh, const CutGraph& cut, int root, std::vector<double>& direction);

/// Cut-surface vertex positions minimising Σ over interior halfedges h of
/// |x(head h) − x(tail h) − length(h)·(cos, sin)(direction h)|², solved as a correction of
/// `positions` (so its rounding stays relative to the correction), with vertex `pinned` fixed
/// (cut-mesh graph Laplacian, sparse LDLᵀ). Throws NumericalError when the solve fails.
void least_squares_positions(const Mesh& mesh, const CutVertices& cut_vertex, const EdgeData<double>& lengths,
                             const std::vector<double>& direction, int pinned, std::vector<Eigen::Vector2d>& positions);

}  // namespace rq
