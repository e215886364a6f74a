// Sectors of vertex fans between feature edges, and the feature nodes of a seamless map.
#include "ricciquad/trace/feature_fan.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "ricciquad/mesh/feature_edges.h"

namespace rq {
namespace {

constexpr double kQuarter = M_PI / 2;
/// Largest distance (radians) of a sector's uv angle to a multiple of π/2, as for cone angles.
constexpr double kSectorTolerance = 1e-6;
/// Largest deviation of a feature edge from its axis, relative to its uv length.
constexpr double kIsoLineTolerance = 1e-6;

/// Fan index of the corner of halfedge c.
int fan_index(const VertexFan& fan, Corner c) {
  for (std::size_t i = 0; i < fan.corners.size(); ++i)
    if (fan.corners[i].idx == c.idx) return static_cast<int>(i);
  throw std::logic_error("internal error: trace: corner " + std::to_string(c.idx) + " is not in the fan of vertex " +
                         std::to_string(fan.vertex));
}

/// Throws when the edge of interior halfedge h is not axis-aligned in the chart of its face.
void require_iso_line(const TraceInput& in, Halfedge h) {
  const Eigen::Vector2d d = in.uv[in.mesh.next(h).idx] - in.uv[h.idx];
  if (std::min(std::abs(d.x()), std::abs(d.y())) > kIsoLineTolerance * d.norm())
    throw std::logic_error("internal error: trace: feature edge " + std::to_string(in.mesh.edge(h).idx) +
                           " runs along no axis of the seamless map (uv direction " + std::to_string(d.x()) + ", " +
                           std::to_string(d.y()) + "); the map must make every feature curve an iso-line");
}

}  // namespace

std::vector<FanSector> fan_sectors(const Mesh& mesh, const EdgeData<char>& feature, const VertexFan& fan) {
  std::vector<FanSector> sectors;
  for (const Sector& s : feature_sectors(mesh, feature, Vertex{fan.vertex})) {
    FanSector f;
    f.first = fan_index(fan, s.corners.front());
    f.corners = static_cast<int>(s.corners.size());
    f.start = fan.offset[static_cast<std::size_t>(f.first)];
    for (int k = 0; k < f.corners; ++k)
      f.angle += fan.angle[(static_cast<std::size_t>(f.first + k)) % fan.corners.size()];
    f.quarters = static_cast<int>(std::lround(f.angle / kQuarter));
    if (f.quarters < 1 || std::abs(f.angle - f.quarters * kQuarter) > kSectorTolerance)
      throw std::logic_error("internal error: trace: a sector between feature edges at vertex " +
                             std::to_string(fan.vertex) + " has uv angle " + std::to_string(f.angle / kQuarter) +
                             "·π/2, not a positive multiple of π/2; the seamless map must align the features");
    sectors.push_back(f);
  }
  return sectors;
}

void set_features(TraceInput& in, const EdgeData<char>& feature) {
  const Mesh& m = in.mesh;
  if (!any_feature(feature)) return;
  if (static_cast<int>(feature.size()) != m.nEdges())
    throw std::logic_error("internal error: trace: the seamless map has " + std::to_string(feature.size()) +
                           " feature flags for " + std::to_string(m.nEdges()) + " edges");
  in.feature = feature;
  in.feature_vertex.assign(static_cast<std::size_t>(m.nVertices()), FeatureVertex::None);
  for (int e = 0; e < m.nEdges(); ++e) {
    if (!feature[e]) continue;
    if (m.isBoundary(Edge{e}))
      throw std::logic_error("internal error: trace: feature edge " + std::to_string(e) +
                             " is a boundary edge; feature curves must be interior");
    const Halfedge h = m.halfedge(Edge{e});
    require_iso_line(in, h);
    require_iso_line(in, m.twin(h));
    in.feature_vertex[static_cast<std::size_t>(m.tail(h).idx)] = FeatureVertex::OnCurve;
    in.feature_vertex[static_cast<std::size_t>(m.head(h).idx)] = FeatureVertex::OnCurve;
  }
  for (int v = 0; v < m.nVertices(); ++v) {
    if (in.feature_vertex[static_cast<std::size_t>(v)] == FeatureVertex::None) continue;
    const VertexFan fan = vertex_fan(m, in.uv, Vertex{v});
    const std::vector<FanSector> sectors = fan_sectors(m, feature, fan);
    int walls = fan.boundary ? 2 : 0;
    for (Halfedge h : fan.corners) walls += feature[m.edge(h)] != 0;
    bool turns = false;
    for (const FanSector& s : sectors) turns = turns || s.quarters != 2;
    if (in.singular(v) || walls != 2 || turns) in.feature_vertex[static_cast<std::size_t>(v)] = FeatureVertex::Node;
  }
}

}  // namespace rq
