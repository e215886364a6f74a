// Cones and corners read off a flat cone metric: angle sums that round to a non-regular valence.
#include <cmath>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/cut/cut_graph.h"
#include "ricciquad/layout/layout.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {

void require_vertex_flags(const Mesh& mesh, const VertexData<char>& singular) {
  if (static_cast<int>(singular.size()) != mesh.nVertices())
    throw InputError("layout: got " + std::to_string(singular.size()) + " singular-vertex flags for a mesh with " +
                     std::to_string(mesh.nVertices()) + " vertices; pass one flag per vertex");
}

VertexData<char> singular_vertices(const Mesh& mesh, const EdgeData<double>& lengths) {
  require_edge_lengths(mesh, lengths, "layout");
  const VertexData<double> sums = angle_sums(mesh, corner_angles(mesh, lengths));
  VertexData<char> singular(static_cast<std::size_t>(mesh.nVertices()), 0);
  for (int v = 0; v < mesh.nVertices(); ++v) {
    const long valence = std::lround(sums[v] / (M_PI / 2));
    singular[v] = valence != (mesh.isBoundary(Vertex{v}) ? 2 : 4);
  }
  return singular;
}

}  // namespace rq
