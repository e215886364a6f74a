// Input checks shared by the cut and layout stages.
#include <cmath>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/cut/cut_graph.h"

namespace rq {

void require_edge_lengths(const Mesh& mesh, const EdgeData<double>& lengths, const char* stage) {
  if (static_cast<int>(lengths.size()) != mesh.nEdges())
    throw InputError(std::string(stage) + ": got " + std::to_string(lengths.size()) + " edge lengths for a mesh with " +
                     std::to_string(mesh.nEdges()) + " edges; pass one length per edge");
  for (int e = 0; e < mesh.nEdges(); ++e)
    if (!(std::isfinite(lengths[e]) && lengths[e] > 0))
      throw InputError(std::string(stage) + ": edge " + std::to_string(e) + " has length " +
                       std::to_string(lengths[e]) + "; every edge length must be positive and finite");
}

void require_cut_matches(const Mesh& mesh, const CutGraph& cut) {
  if (static_cast<int>(cut.is_cut.size()) != mesh.nEdges())
    throw InputError("cut: the cut graph has " + std::to_string(cut.is_cut.size()) + " edge flags but the mesh has " +
                     std::to_string(mesh.nEdges()) + " edges; compute it with cut_graph() on this mesh");
  for (int e = 0; e < mesh.nEdges(); ++e)
    if (cut.is_cut[e] && mesh.isBoundary(Edge{e}))
      throw InputError("cut: boundary edge " + std::to_string(e) + " is marked as cut; only interior edges can be cut");
}

}  // namespace rq
