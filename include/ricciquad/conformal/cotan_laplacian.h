// The cotan Laplacian (the Hessian of the discrete-conformal energy) on a fixed sparsity pattern.
#pragma once
#include <vector>

#include "ricciquad/mesh/mesh.h"

namespace rq {

/// Lower triangle of a #V×#V symmetric matrix in compressed-column form, with the value slot of
/// every edge and every diagonal entry precomputed, so a Newton iteration assembles in place.
/// Rows and columns of pinned vertices hold only their diagonal (the gauge, see ricci_flow.h).
struct LaplacianPattern {
  int size = 0;
  std::vector<int> column_start;    // size+1 offsets into row_index
  std::vector<int> row_index;       // sorted within each column; the diagonal comes first
  std::vector<int> diagonal_slot;   // per vertex
  std::vector<int> edge_slot;       // per edge; −1 when the edge touches a pinned vertex
  std::vector<char> pinned;         // per vertex
  int nonzeros() const { return static_cast<int>(row_index.size()); }
};

/// Sparsity pattern of the cotan Laplacian of `mesh` with the rows/columns of `pinned_vertices`
/// reduced to their diagonal.
LaplacianPattern laplacian_pattern(const Mesh& mesh, const std::vector<int>& pinned_vertices);

/// Cotangent of every corner angle from edge lengths (0 on degenerate triangles, BPS 2015).
CornerData<double> corner_cotans(const Mesh& mesh, const EdgeData<double>& lengths);

/// Fills `values` (size pattern.nonzeros()) with the cotan Laplacian L, L_ij = −w_ij,
/// L_ii = Σ_j w_ij, w_ij = (cot α + cot β)/2 (Pinkall–Polthier 1993), and 1 on pinned diagonals.
void assemble_cotan_laplacian(const Mesh& mesh, const LaplacianPattern& pattern, const CornerData<double>& cotans,
                              std::vector<double>& values);

}  // namespace rq
