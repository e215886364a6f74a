// Cut graph (DESIGN.md §2 cut/): cutting along it turns the surface into a topological disk.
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
CutGraph cut_graph(const Mesh& mesh, const EdgeData<double>& lengths, const std::vector<int>& cone_vertices);

}  // namespace rq
