// Topological invariants of a halfedge mesh: Euler characteristic, genus, boundary loops.
#pragma once
#include <vector>

#include <Eigen/Core>

#include "ricciquad/mesh/mesh.h"

namespace rq {

/// Topology summary (`ricciquad info`, report key `input`).
struct Topology {
  int vertices = 0, edges = 0, faces = 0;
  int euler = 0;           // χ = V − E + F
  int genus = 0;           // (2 − χ − b) / 2 for one connected component
  int components = 0;
  std::vector<int> boundary_loop_sizes;       // edges per boundary loop
  std::vector<double> boundary_loop_lengths;  // Euclidean length per loop (same order)
};

/// χ, genus, connected components and boundary loops of `mesh` with #V×3 positions V.
Topology topology(const Mesh& mesh, const Eigen::MatrixXd& V);

/// Connected component id per vertex (face-edge connectivity), ids 0..k−1.
std::vector<int> vertex_components(const Mesh& mesh);

/// True when no two edges of `mesh` join the same two vertices and no edge is a loop (a mesh
/// built from a face list always is; one reached by intrinsic flips may not be).
bool is_simplicial(const Mesh& mesh);

}  // namespace rq
