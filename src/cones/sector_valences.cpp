// Sector valences at vertices on feature curves: rounded sector angles, moved to a prescribed sum.
#include "ricciquad/cones/sector_valences.h"

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {

std::vector<int> rounded_sector_valences(const Mesh& mesh, const Eigen::MatrixXd& V, const std::vector<Sector>& sectors,
                                         std::optional<int> total) {
  const int n = static_cast<int>(sectors.size());
  std::vector<double> quarters(sectors.size(), 0.0);
  std::vector<int> k(sectors.size(), 1);
  int sum = 0;
  for (int s = 0; s < n; ++s) {
    for (const Corner c : sectors[static_cast<std::size_t>(s)].corners) {
      const Halfedge h = mesh.halfedge(c);
      const Eigen::Vector3d p = V.row(mesh.tail(h).idx), a = V.row(mesh.head(h).idx),
                            b = V.row(mesh.tail(mesh.prev(h)).idx);
      quarters[static_cast<std::size_t>(s)] += std::atan2((a - p).cross(b - p).norm(), (a - p).dot(b - p)) / (M_PI / 2);
    }
    k[static_cast<std::size_t>(s)] = std::max(1, static_cast<int>(std::lround(quarters[static_cast<std::size_t>(s)])));
    sum += k[static_cast<std::size_t>(s)];
  }
  if (!total) return k;
  if (*total < n)
    throw InputError("cone spec: vertex " + std::to_string(sectors.front().vertex) + " lies where feature curves cut " +
                     std::to_string(n) + " sectors, so its valence must be at least " + std::to_string(n) + ", not " +
                     std::to_string(*total) + "; move the cone off the feature or raise its valence");
  while (sum != *total) {
    const int step = sum < *total ? 1 : -1;
    int best = -1;
    double best_gap = -INFINITY;
    for (int s = 0; s < n; ++s) {
      const auto i = static_cast<std::size_t>(s);
      if (step < 0 && k[i] == 1) continue;
      const double gap = step * (quarters[i] - k[i]);
      if (gap > best_gap) best_gap = gap, best = s;
    }
    k[static_cast<std::size_t>(best)] += step;
    sum += step;
  }
  return k;
}

std::vector<SectorValence> sector_valences(const Mesh& mesh, const Eigen::MatrixXd& V, const EdgeData<char>& feature,
                                           const VertexData<int>& prescribed) {
  std::vector<SectorValence> out;
  if (!any_feature(feature)) return out;
  for (int v = 0; v < mesh.nVertices(); ++v) {
    const std::vector<Sector> sectors = feature_sectors(mesh, feature, Vertex{v});
    if (sectors.empty()) continue;
    const std::optional<int> total = prescribed[v] > 0 ? std::optional<int>(prescribed[v]) : std::nullopt;
    const std::vector<int> k = rounded_sector_valences(mesh, V, sectors, total);
    for (std::size_t s = 0; s < sectors.size(); ++s) out.push_back({v, sectors[s].after, k[s]});
  }
  return out;
}

std::vector<SectorValence> carry_sector_valences(const std::vector<SectorValence>& previous, const Mesh& mesh,
                                                 const Eigen::MatrixXd& V, const EdgeData<char>& feature) {
  std::map<std::pair<int, int>, int> known;
  std::map<int, std::vector<int>> ends;   // per vertex, the far ends of its previous sectors
  for (const SectorValence& s : previous) {
    known[{s.vertex, s.after}] = s.valence;
    ends[s.vertex].push_back(s.after);
  }
  const auto on_segment = [&](int v, int a, int p) {
    const Eigen::Vector3d d = V.row(a) - V.row(v), x = V.row(p) - V.row(v);
    const double t = x.dot(d);
    return t > 0 && t < d.squaredNorm() && d.cross(x).norm() <= 1e-9 * d.squaredNorm();
  };
  std::vector<SectorValence> out;
  if (!any_feature(feature)) return out;
  for (int v = 0; v < mesh.nVertices(); ++v) {
    const std::vector<Sector> sectors = feature_sectors(mesh, feature, Vertex{v});
    if (sectors.empty()) continue;
    if (!ends.count(v)) {   // a vertex new on a feature (a midpoint split): rounded, 2 and 2 on a straight curve
      const std::vector<int> k = rounded_sector_valences(mesh, V, sectors);
      for (std::size_t s = 0; s < sectors.size(); ++s) out.push_back({v, sectors[s].after, k[s]});
      continue;
    }
    for (const Sector& sector : sectors) {
      auto it = known.find({v, sector.after});
      for (const int a : ends[v])
        if (it == known.end() && on_segment(v, a, sector.after)) it = known.find({v, a});
      if (it == known.end())
        throw std::logic_error("internal error: cones: the sector of vertex " + std::to_string(v) + " after vertex " +
                               std::to_string(sector.after) + " has no predecessor");
      out.push_back({v, sector.after, it->second});
    }
  }
  return out;
}

}  // namespace rq
