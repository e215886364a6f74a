// Angle-sum rows per vertex or per feature sector, one implied row per region left out.
#include "ricciquad/seamless/angle_rows.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "ricciquad/mesh/feature_edges.h"

namespace rq {

AngleRows angle_rows(const Mesh& mesh, const VertexData<double>& target_angles, const EdgeData<char>& feature,
                     const std::vector<SectorValence>& sectors) {
  const bool features = !feature.raw().empty() && any_feature(feature);
  std::map<std::pair<int, int>, int> valence;
  for (const SectorValence& s : sectors) valence[{s.vertex, s.after}] = s.valence;
  std::vector<AngleRow> rows;
  for (int v = 0; v < mesh.nVertices(); ++v) {
    std::vector<Sector> fan = features ? feature_sectors(mesh, feature, Vertex{v}) : std::vector<Sector>();
    // By far end: the same order on every triangulation that keeps the feature edges (flips).
    std::sort(fan.begin(), fan.end(), [](const Sector& a, const Sector& b) { return a.after < b.after; });
    if (fan.empty()) {
      AngleRow row{v, -1, {}, target_angles[v]};
      for (const Halfedge h : mesh.outgoingHalfedges(Vertex{v})) row.corners.push_back(mesh.corner(h));
      rows.push_back(std::move(row));
      continue;
    }
    for (std::size_t s = 0; s < fan.size(); ++s) {
      const auto it = valence.find({v, fan[s].after});
      if (it == valence.end())
        throw std::logic_error("internal error: seamless: the sector after vertex " + std::to_string(fan[s].after) + " at vertex " +
                               std::to_string(v) + " has no valence");
      rows.push_back({v, fan[s].after, fan[s].corners, it->second * M_PI / 2});
    }
  }
  const std::vector<int> region = feature_regions(mesh, feature);
  const auto region_of = [&](const AngleRow& row) { return region[static_cast<std::size_t>(mesh.face(row.corners.front()).idx)]; };
  std::map<int, std::size_t> last;
  for (std::size_t r = 0; r < rows.size(); ++r) last[region_of(rows[r])] = r;
  AngleRows out;
  for (std::size_t r = 0; r < rows.size(); ++r)
    (last[region_of(rows[r])] == r ? out.implied : out.kept).push_back(std::move(rows[r]));
  return out;
}

}  // namespace rq
