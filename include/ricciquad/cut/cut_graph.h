// Cut graph (docs/design.md §6): cutting along it turns the surface into a topological disk.
#pragma once
#include <vector>

#include "ricciquad/mesh/mesh.h"

namespace rq {

/// Edges to cut. Cutting along them (and keeping the boundary) leaves a topological disk
/// with every listed cone vertex on its boundary.
struct CutGraph {
  EdgeData<char> is_cut;   // 1 for a cut edge (never a boundary edge)
};

/// Tree–cotree homology generators (Erickson–Whittlesey 2005; Eppstein 2003) plus shortest
/// paths (by `lengths`) joining every cone vertex and every boundary loop into one tree.
/// Throws InputError for bad lengths or cone indices, a disconnected mesh, or a closed
/// genus-0 surface with fewer than 2 cones (it cannot be cut into a disk with cones on the cut).
CutGraph cut_graph(const Mesh& mesh, const EdgeData<double>& lengths, const std::vector<int>& cone_vertices);

/// Throws InputError, naming `stage` and the edge, unless `lengths` has one positive, finite
/// length per edge of `mesh`.
void require_edge_lengths(const Mesh& mesh, const EdgeData<double>& lengths, const char* stage);

/// Throws InputError unless `cut` has one flag per edge of `mesh` and cuts no boundary edge.
void require_cut_matches(const Mesh& mesh, const CutGraph& cut);

/// Number of cut edges at every vertex (boundary edges do not count).
VertexData<int> cut_degree(const Mesh& mesh, const CutGraph& cut);

/// The vertices of the cut surface: corners of one mesh vertex glued across non-cut interior
/// edges form one cut-surface vertex.
struct CutVertices {
  CornerData<int> id;   // per corner, ids 0..count−1
  int count = 0;
};

/// Cut-surface vertex of every corner (walks each vertex's corner fan, splitting at cut edges
/// and at the boundary).
CutVertices cut_vertices(const Mesh& mesh, const CutGraph& cut);

/// Euler characteristic V′ − E′ + F of the cut surface, where E′ counts every cut edge twice
/// (1 for a topological disk).
int cut_surface_euler(const Mesh& mesh, const CutGraph& cut);

}  // namespace rq
