// Welding coincident vertices by spatial hashing: sort points by grid cell, compare each point
// with the points of its own cell and, when it lies within `tolerance` of a cell wall, with the
// points of the neighbouring cells across that wall.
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

struct CellPoint {
  Cell cell;
  int index;
};

}  // namespace

std::vector<int> weld_coincident_vertices(const Eigen::MatrixXd& V, double tolerance) {
  const int n = static_cast<int>(V.rows());
  std::vector<int> representative(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) representative[i] = i;

  std::vector<int> finite;
  finite.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    if (V.row(i).allFinite()) finite.push_back(i);
  if (finite.size() < 2) return representative;

  Eigen::RowVector3d lo = V.row(finite[0]), hi = lo;
  for (int i : finite) {
    lo = lo.cwiseMin(V.row(i));
    hi = hi.cwiseMax(V.row(i));
  }
  const double extent = (hi - lo).maxCoeff();
  double cell = std::max(kCellsPerTolerance * tolerance, kMinCellFraction * extent);
  if (!(cell > 0)) cell = 1.0;   // every point coincides

  std::vector<CellPoint> points;
  points.reserve(finite.size());
  for (int i : finite) {
    CellPoint p{{}, i};
    for (int k = 0; k < 3; ++k) p.cell[k] = static_cast<std::int64_t>(std::floor((V(i, k) - lo[k]) / cell));
    points.push_back(p);
  }
  // Within a cell, exact duplicates become neighbours in the order.
  std::sort(points.begin(), points.end(), [&](const CellPoint& a, const CellPoint& b) {
    if (a.cell != b.cell) return a.cell < b.cell;
    for (int k = 0; k < 3; ++k)
      if (V(a.index, k) != V(b.index, k)) return V(a.index, k) < V(b.index, k);
    return a.index < b.index;
  });

  DisjointSets sets(n);
  // Exact duplicates first; `distinct` keeps one point per position, still sorted by cell.
  std::vector<CellPoint> distinct;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!distinct.empty() && V.row(distinct.back().index) == V.row(points[i].index))
      sets.unite(distinct.back().index, points[i].index);
    else
      distinct.push_back(points[i]);
  }
  if (tolerance <= 0) {
    for (int i = 0; i < n; ++i) representative[i] = sets.find(i);
  } else {
    const double tol2 = tolerance * tolerance;
    auto cellRange = [&](const Cell& c) {
      return std::equal_range(distinct.begin(), distinct.end(), CellPoint{c, 0},
                              [](const CellPoint& a, const CellPoint& b) { return a.cell < b.cell; });
    };
    auto uniteWithin = [&](int i, std::vector<CellPoint>::const_iterator first,
                           std::vector<CellPoint>::const_iterator last) {
      for (auto it = first; it != last; ++it)
        if (it->index != i && (V.row(it->index) - V.row(i)).squaredNorm() <= tol2) sets.unite(i, it->index);
    };
    for (std::size_t a = 0; a < distinct.size();) {
      std::size_t b = a;
      while (b < distinct.size() && distinct[b].cell == distinct[a].cell) ++b;
      for (std::size_t i = a; i < b; ++i) {
        const CellPoint& p = distinct[i];
        uniteWithin(p.index, distinct.begin() + static_cast<long>(i) + 1, distinct.begin() + static_cast<long>(b));
        // Which walls is p near? step[k] is −1, 0 or +1 per axis.
        std::array<int, 3> step{};
        for (int k = 0; k < 3; ++k) {
          const double offset = V(p.index, k) - lo[k] - static_cast<double>(p.cell[k]) * cell;
          step[k] = offset <= tolerance ? -1 : (cell - offset <= tolerance ? 1 : 0);
        }
        for (int mask = 1; mask < 8; ++mask) {
          Cell c = p.cell;
          bool used = true;
          for (int k = 0; k < 3; ++k) {
            if (!(mask & (1 << k))) continue;
            if (step[k] == 0) used = false;
            c[k] += step[k];
          }
          if (!used) continue;
          const auto range = cellRange(c);
          uniteWithin(p.index, range.first, range.second);
        }
      }
      a = b;
    }
  }
  // Representative = smallest index of the cluster.
  std::vector<int> smallest(static_cast<std::size_t>(n), n);
  for (int i = 0; i < n; ++i) smallest[sets.find(i)] = std::min(smallest[sets.find(i)], i);
  for (int i = 0; i < n; ++i) representative[i] = smallest[sets.find(i)];
  return representative;
}

}  // namespace rq
