// Welding coincident vertices by spatial hashing: points are radix-sorted by a hash of their
// grid cell, so every cell's points are contiguous; each point is compared with the points of its own
// cell and, when it lies within `tolerance` of a cell wall, with those of the neighbouring cells
// across that wall (found by binary search).
#include "ricciquad/mesh/weld_vertices.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "ricciquad/mesh/disjoint_sets.h"

namespace rq {

namespace {

using Cell = std::array<std::int64_t, 3>;

// Cells are this many tolerances wide, so that few points lie near a cell wall.
constexpr double kCellsPerTolerance = 1000.0;
// Cell coordinates stay far below 2^63 even for a zero tolerance.
constexpr double kMinCellFraction = 1e-12;

// 32-bit hash of a cell; equal cells have equal keys (different cells rarely do: checked).
std::uint32_t cell_key(const Cell& c) {
  std::uint64_t h = static_cast<std::uint64_t>(c[0]) * 0x9E3779B97F4A7C15ull ^
                    static_cast<std::uint64_t>(c[1]) * 0xC2B2AE3D27D4EB4Full ^
                    static_cast<std::uint64_t>(c[2]) * 0x165667B19E3779F9ull;
  return static_cast<std::uint32_t>(h >> 32);
}

// Entries pack (key << 32 | point index); sorted by key, stably (LSD radix sort, 4 byte passes).
void radix_sort_by_key(std::vector<std::uint64_t>& entries) {
  std::vector<std::uint64_t> buffer(entries.size());
  for (int shift = 32; shift < 64; shift += 8) {
    std::array<std::size_t, 257> start{};
    for (std::uint64_t e : entries) ++start[((e >> shift) & 0xFF) + 1];
    for (int d = 0; d < 256; ++d) start[d + 1] += start[d];
    for (std::uint64_t e : entries) buffer[start[(e >> shift) & 0xFF]++] = e;
    entries.swap(buffer);
  }
}

std::uint32_t key_of(std::uint64_t entry) { return static_cast<std::uint32_t>(entry >> 32); }
int index_of(std::uint64_t entry) { return static_cast<int>(entry & 0xFFFFFFFFu); }

}  // namespace

std::vector<int> weld_coincident_vertices(const Eigen::MatrixXd& V, double tolerance) {
  const int n = static_cast<int>(V.rows());
  std::vector<int> representative(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) representative[i] = i;
  // Row-major copy: one cache line per point in the random accesses below.
  std::vector<Eigen::Vector3d> position(static_cast<std::size_t>(n));
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < n; ++i) position[i][k] = V(i, k);
  std::vector<int> finite;
  for (int i = 0; i < n; ++i)
    if (position[i].allFinite()) finite.push_back(i);
  if (finite.size() < 2) return representative;

  Eigen::Vector3d lo = position[finite[0]], hi = lo;
  for (int i : finite) {
    lo = lo.cwiseMin(position[i]);
    hi = hi.cwiseMax(position[i]);
  }
  tolerance = std::max(tolerance, 0.0);
  double width = std::max(kCellsPerTolerance * tolerance, kMinCellFraction * (hi - lo).maxCoeff());
  if (!(width > 0)) width = 1.0;   // every point coincides
  auto cellOf = [&](const Eigen::Vector3d& x) {
    Cell c;
    for (int k = 0; k < 3; ++k) c[k] = static_cast<std::int64_t>(std::floor((x[k] - lo[k]) / width));
    return c;
  };
  std::vector<std::uint64_t> entries;
  entries.reserve(finite.size());
  for (int i : finite) entries.push_back(static_cast<std::uint64_t>(cell_key(cellOf(position[i]))) << 32 | static_cast<std::uint32_t>(i));
  radix_sort_by_key(entries);

  // From here on points are addressed by their place p in the sorted order, so that the
  // points of one cell (and their union–find entries) are contiguous in memory.
  const int m = static_cast<int>(entries.size());
  std::vector<Eigen::Vector3d> point(static_cast<std::size_t>(m));
  for (int p = 0; p < m; ++p) point[p] = position[index_of(entries[p])];
  DisjointSets sets(m);
  const double tol2 = tolerance * tolerance;
  auto close = [&](int p, int q) { return (point[p] - point[q]).squaredNorm() <= tol2 && cellOf(point[p]) == cellOf(point[q]); };
  std::vector<int> distinct;   // per cell: points not within tolerance of an earlier point
  for (int a = 0; a < m;) {
    int b = a;
    while (b < m && key_of(entries[b]) == key_of(entries[a])) ++b;
    // Same key: compare each point with the distinct positions seen so far, so a cluster of k
    // copies of one position costs O(k).
    distinct.clear();
    for (int p = a; p < b; ++p) {
      bool matched = false;
      for (int q : distinct)
        if (close(p, q)) {
          sets.unite(p, q);
          matched = true;
        }
      if (!matched) distinct.push_back(p);
    }
    // Neighbouring cells, only for points within tolerance of a wall (step[k] ∈ {−1, 0, +1}).
    for (int p : distinct) {
      const Cell cell = cellOf(point[p]);
      std::array<int, 3> step{};
      for (int k = 0; k < 3; ++k) {
        const double offset = point[p][k] - lo[k] - static_cast<double>(cell[k]) * width;
        step[k] = offset <= tolerance ? -1 : (width - offset <= tolerance ? 1 : 0);
      }
      if (step == std::array<int, 3>{}) continue;
      for (int mask = 1; mask < 8; ++mask) {
        Cell neighbour = cell;
        bool across = true;
        for (int k = 0; k < 3; ++k)
          if (mask & (1 << k)) {
            across = across && step[k] != 0;
            neighbour[k] += step[k];
          }
        if (!across) continue;
        const std::uint64_t first = static_cast<std::uint64_t>(cell_key(neighbour)) << 32;
        for (int q = static_cast<int>(std::lower_bound(entries.begin(), entries.end(), first) - entries.begin());
             q < m && key_of(entries[q]) == key_of(first); ++q)
          if ((point[p] - point[q]).squaredNorm() <= tol2 && cellOf(point[q]) == neighbour) sets.unite(p, q);
      }
    }
    a = b;
  }
  // Representative = smallest input index of the cluster.
  std::vector<int> smallest(static_cast<std::size_t>(m), n);
  for (int p = 0; p < m; ++p) smallest[sets.find(p)] = std::min(smallest[sets.find(p)], index_of(entries[p]));
  for (int p = 0; p < m; ++p) representative[index_of(entries[p])] = smallest[sets.find(p)];
  return representative;
}

}  // namespace rq
