// Gauss–Bonnet per region between feature curves, in units of π/2.
#include "ricciquad/cones/region_gauss_bonnet.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/feature_edges.h"

namespace rq {

void require_region_gauss_bonnet(const Mesh& mesh, const ConeSet& cones, const EdgeData<char>& feature) {
  if (feature.raw().empty() || !any_feature(feature)) return;
  const std::vector<int> region = feature_regions(mesh, feature);
  int regions = 0;
  for (int r : region) regions = std::max(regions, r + 1);
  std::vector<long> chi(static_cast<std::size_t>(regions), 0), prescribed(static_cast<std::size_t>(regions), 0);
  std::vector<int> some_face(static_cast<std::size_t>(regions), -1);
  const auto of = [&](Corner c) { return static_cast<std::size_t>(region[static_cast<std::size_t>(mesh.face(c).idx)]); };
  for (int f = 0; f < mesh.nFaces(); ++f) {
    chi[static_cast<std::size_t>(region[static_cast<std::size_t>(f)])] += 1;
    if (some_face[static_cast<std::size_t>(region[static_cast<std::size_t>(f)])] < 0)
      some_face[static_cast<std::size_t>(region[static_cast<std::size_t>(f)])] = f;
  }
  for (int e = 0; e < mesh.nEdges(); ++e) {   // a feature edge is a border edge of the region on each side
    const Halfedge h = mesh.halfedge(Edge{e});
    chi[of(mesh.corner(h))] -= 1;
    if (feature[e]) chi[of(mesh.corner(mesh.twin(h)))] -= 1;
  }
  std::map<std::pair<int, int>, int> sector_valence;
  for (const SectorValence& s : cones.sectors) sector_valence[{s.vertex, s.after}] = s.valence;
  for (int v = 0; v < mesh.nVertices(); ++v) {
    const std::vector<Sector> sectors = feature_sectors(mesh, feature, Vertex{v});
    if (sectors.empty()) {
      const std::size_t r = of(mesh.corner(mesh.halfedge(Vertex{v})));
      chi[r] += 1;
      prescribed[r] += (mesh.isBoundary(Vertex{v}) ? 2 : 4) - cones.valence[v];
      continue;
    }
    for (const Sector& s : sectors) {
      const auto it = sector_valence.find({v, s.after});
      if (it == sector_valence.end())
        throw std::logic_error("internal error: cones: a sector of feature vertex " + std::to_string(v) + " has no valence");
      const std::size_t r = of(s.corners.front());
      chi[r] += 1;
      prescribed[r] += 2 - it->second;
    }
  }
  for (int r = 0; r < regions; ++r) {
    const auto i = static_cast<std::size_t>(r);
    if (prescribed[i] == 4 * chi[i]) continue;
    const long missing = 4 * chi[i] - prescribed[i];
    throw InputError("cone spec: Gauss–Bonnet fails on the region between feature curves that holds face " +
                     std::to_string(some_face[i]) + ": its cones and feature corners prescribe total curvature " +
                     std::to_string(prescribed[i]) + " (units of π/2) but its χ = " + std::to_string(chi[i]) +
                     " requires " + std::to_string(4 * chi[i]) + "; " +
                     (missing > 0 ? "add interior cones in it whose valences fall short of 4 by " + std::to_string(missing)
                                  : "add interior cones in it whose valences exceed 4 by " + std::to_string(-missing)) +
                     " in total, or use automatic cones (no cone file), or drop feature curves (--features none)");
  }
}

}  // namespace rq
