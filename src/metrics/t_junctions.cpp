// T-junction search: vertices bucketed in a uniform grid sorted by cell; every edge tests the
// vertices of the cells its (tolerance-padded) bounding box overlaps.
#include "ricciquad/metrics/t_junctions.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

#include "ricciquad/metrics/point_triangle_distance.h"
#include "ricciquad/metrics/polygon_edges.h"

namespace rq {

namespace {

// Cells per axis stay below 2^20 so a cell packs into 60 bits.
constexpr double kMaxCellsPerAxis = 1 << 20;

}  // namespace

std::vector<int> t_junction_vertices(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, double tolerance) {
  const EdgeGroups edges = group_polygon_edges(F);
  std::vector<char> referenced(static_cast<std::size_t>(V.rows()), 0);
  for (Eigen::Index i = 0; i < F.size(); ++i) referenced[F.data()[i]] = 1;
  if (edges.size() == 0) return {};
  Eigen::Vector3d lo = V.row(F(0, 0)).transpose(), hi = lo;
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    if (referenced[v]) {
      lo = lo.cwiseMin(V.row(v).transpose());
      hi = hi.cwiseMax(V.row(v).transpose());
    }
  double meanLength = 0;
  for (int g = 0; g < edges.size(); ++g) {
    const int h = edges.halfedge(g, 0);
    meanLength += (V.row(polygon_halfedge_head(F, h)) - V.row(polygon_halfedge_tail(F, h))).norm();
  }
  meanLength /= edges.size();
  const double width = std::max({meanLength, (hi - lo).maxCoeff() / kMaxCellsPerAxis, 1e-300});
  auto cellOf = [&](const Eigen::Vector3d& x) {
    std::array<std::int64_t, 3> c;
    for (int k = 0; k < 3; ++k)
      c[k] = std::min<std::int64_t>(static_cast<std::int64_t>(kMaxCellsPerAxis) - 1,
                                    std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor((x[k] - lo[k]) / width))));
    return c;
  };
  auto keyOf = [](const std::array<std::int64_t, 3>& c) {
    return static_cast<std::uint64_t>(c[0]) << 40 | static_cast<std::uint64_t>(c[1]) << 20 | static_cast<std::uint64_t>(c[2]);
  };
  std::vector<std::pair<std::uint64_t, int>> buckets;
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    if (referenced[v]) buckets.emplace_back(keyOf(cellOf(V.row(v).transpose())), static_cast<int>(v));
  std::sort(buckets.begin(), buckets.end());

  std::vector<char> junction(referenced.size(), 0);
  const double tolerance2 = tolerance * tolerance;
  for (int g = 0; g < edges.size(); ++g) {
    const int h = edges.halfedge(g, 0);
    const int ia = polygon_halfedge_tail(F, h), ib = polygon_halfedge_head(F, h);
    const Eigen::Vector3d a = V.row(ia).transpose(), b = V.row(ib).transpose();
    const Eigen::Vector3d pad = Eigen::Vector3d::Constant(tolerance);
    const auto c0 = cellOf(a.cwiseMin(b) - pad), c1 = cellOf(a.cwiseMax(b) + pad);
    for (std::int64_t x = c0[0]; x <= c1[0]; ++x)
      for (std::int64_t y = c0[1]; y <= c1[1]; ++y)
        for (std::int64_t z = c0[2]; z <= c1[2]; ++z) {
          const std::uint64_t key = keyOf({x, y, z});
          auto it = std::lower_bound(buckets.begin(), buckets.end(), std::make_pair(key, -1));
          for (; it != buckets.end() && it->first == key; ++it) {
            const int v = it->second;
            if (v == ia || v == ib || junction[v]) continue;
            const Eigen::Vector3d p = V.row(v).transpose();
            if ((p - a).squaredNorm() <= tolerance2 || (p - b).squaredNorm() <= tolerance2) continue;
            if ((closest_point_on_segment(p, a, b) - p).squaredNorm() <= tolerance2) junction[v] = 1;
          }
        }
  }
  std::vector<int> out;
  for (std::size_t v = 0; v < junction.size(); ++v)
    if (junction[v]) out.push_back(static_cast<int>(v));
  return out;
}

}  // namespace rq
