// Input checks of the Ricci flow and its gauge.
#include "ricciquad/conformal/flow_input.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "ricciquad/conformal/ricci_flow.h"
#include "ricciquad/core/error.h"
#include "ricciquad/mesh/topology.h"

namespace rq {

std::vector<int> checked_gauge_vertices(const Mesh& mesh, const EdgeData<double>& initial_lengths,
                                        const VertexData<double>& target_angles) {
  if (static_cast<int>(initial_lengths.size()) != mesh.nEdges())
    throw InputError("conformal: " + std::to_string(initial_lengths.size()) + " edge lengths given for " +
                     std::to_string(mesh.nEdges()) + " edges; pass one length per edge");
  if (static_cast<int>(target_angles.size()) != mesh.nVertices())
    throw InputError("conformal: " + std::to_string(target_angles.size()) + " target angles given for " +
                     std::to_string(mesh.nVertices()) + " vertices; pass one target angle sum per vertex");
  for (int e = 0; e < mesh.nEdges(); ++e)
    if (!(std::isfinite(initial_lengths[e]) && initial_lengths[e] > 0))
      throw InputError("conformal: edge " + std::to_string(e) + " has length " + std::to_string(initial_lengths[e]) +
                       "; every edge needs a positive finite length (remove degenerate edges)");
  for (int v = 0; v < mesh.nVertices(); ++v)
    if (!(std::isfinite(target_angles[v]) && target_angles[v] > 0))
      throw InputError("conformal: vertex " + std::to_string(v) + " has target angle " +
                       std::to_string(target_angles[v]) + "; targets must be positive (valence·π/2)");

  const std::vector<int> component = vertex_components(mesh);
  int n_components = 0;
  for (int c : component) n_components = std::max(n_components, c + 1);
  std::vector<int> gauge(static_cast<std::size_t>(n_components), -1), euler(gauge.size(), 0);
  std::vector<long double> curvature(gauge.size(), 0.0L);
  for (int v = mesh.nVertices() - 1; v >= 0; --v) {
    const int c = component[v];
    gauge[c] = v;
    ++euler[c];
    curvature[c] += (mesh.isBoundary(Vertex{v}) ? M_PI : 2 * M_PI) - static_cast<long double>(target_angles[v]);
  }
  for (int e = 0; e < mesh.nEdges(); ++e) --euler[component[mesh.tail(mesh.halfedge(Edge{e})).idx]];
  for (int f = 0; f < mesh.nFaces(); ++f) ++euler[component[mesh.vertex(Face{f}, 0).idx]];
  for (int c = 0; c < n_components; ++c) {
    const long double required = 2 * M_PI * static_cast<long double>(euler[c]);
    if (std::abs(curvature[c] - required) > gauss_bonnet_tolerance) {
      std::ostringstream msg;
      msg.precision(12);
      msg << "conformal: the target angles violate Gauss–Bonnet on the component of vertex " << gauge[c]
          << ": total curvature " << static_cast<double>(curvature[c]) << " but 2π·χ = "
          << static_cast<double>(required) << " (χ = " << euler[c]
          << "); change the cone valences so that Σ(4−k) inside + Σ(2−k) on the boundary = 4χ";
      throw InputError(msg.str());
    }
  }
  return gauge;
}

}  // namespace rq
