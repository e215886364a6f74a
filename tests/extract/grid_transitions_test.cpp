// The integer-grid map of extracted quad meshes: every quad is a cell of its patch's grid, and
// the grids meet by quarter turns plus integer translations, exactly (docs/design.md §10).
#include "ricciquad/extract/grid_transitions.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <stdexcept>
#include <utility>

#include "../quantize/quantize_cases.h"
#include "ricciquad/pipeline/load_input.h"
#include "ricciquad/pipeline/quad.h"
#include "test_support.h"

namespace rq {
namespace {

Eigen::Vector2i turned(Eigen::Vector2i p, int k) {
  for (int i = 0; i < k; ++i) p = Eigen::Vector2i(-p.y(), p.x());
  return p;
}

/// The grid points of every quad vertex: (grid, i, j) for each grid it lies on.
std::map<int, std::vector<std::pair<int, Eigen::Vector2i>>> grid_points(const QuadMesh& q) {
  std::map<int, std::vector<std::pair<int, Eigen::Vector2i>>> out;
  for (std::size_t g = 0; g < q.grids.size(); ++g)
    for (int j = 0; j <= q.grids[g].height; ++j)
      for (int i = 0; i <= q.grids[g].width; ++i)
        out[q.grids[g].at(i, j)].push_back({static_cast<int>(g), Eigen::Vector2i(i, j)});
  return out;
}

/// Checks the integer-grid map of `q` independently of grid_transitions' bookkeeping: the quads
/// are exactly the grid cells in order, and every vertex on two grids (a border point) is carried
/// from its point in one to its point in the other by one of the listed changes between them.
void expect_integer_grid_map(const QuadMesh& q, const std::vector<GridTransition>& transitions) {
  int cell = 0;
  for (const PatchGrid& g : q.grids)
    for (int j = 0; j < g.height; ++j)
      for (int i = 0; i < g.width; ++i, ++cell) {
        ASSERT_LT(cell, q.Q.rows());
        EXPECT_EQ(q.Q(cell, 0), g.at(i, j));
        EXPECT_EQ(q.Q(cell, 1), g.at(i + 1, j));
        EXPECT_EQ(q.Q(cell, 2), g.at(i + 1, j + 1));
        EXPECT_EQ(q.Q(cell, 3), g.at(i, j + 1));
      }
  EXPECT_EQ(cell, q.Q.rows());
  int border_points = 0;
  for (const auto& [vertex, points] : grid_points(q)) {
    for (const auto& [a, pa] : points)
      for (const auto& [b, pb] : points) {
        if (a == b && pa == pb) continue;
        ++border_points;
        bool carried = false;
        for (const GridTransition& t : transitions) {
          EXPECT_GE(t.quarter_turns, 0);
          EXPECT_LT(t.quarter_turns, 4);
          if (t.from == a && t.to == b && turned(pa, t.quarter_turns) + t.translation == pb) carried = true;
        }
        // A vertex two grids share only at a corner (a cone or a T-junction node) may have no
        // shared edge there; every other shared point lies on a shared run.
        const PatchGrid& ga = q.grids[static_cast<std::size_t>(a)];
        const bool grid_corner = (pa.x() == 0 || pa.x() == ga.width) && (pa.y() == 0 || pa.y() == ga.height);
        if (!grid_corner) {
          EXPECT_TRUE(carried) << "vertex " << vertex << " of grid " << a << " at (" << pa.x() << ", " << pa.y()
                               << ") is not carried to grid " << b;
        }
      }
  }
  if (q.grids.size() > 1) {
    EXPECT_GT(border_points, 0);
  }
}

TEST(GridTransitions, SyntheticPatchesMeetByExactChanges) {
  int several = 0;
  for (const test::TracedCase& c : test::traced_cases()) {
    SCOPED_TRACE(c.name);
    const QuadMesh q = extract_quads(map_of(c.map), c.map.V, c.skeleton, quantize_skeleton(c.skeleton, 0.25));
    const std::vector<GridTransition> transitions = grid_transitions(q);
    EXPECT_EQ(transitions.empty(), q.grids.size() < 2);   // one patch (the rectangle) meets no other
    several += q.grids.size() > 1;
    expect_integer_grid_map(q, transitions);
  }
  EXPECT_GE(several, 8);
}

TEST(GridTransitions, PipelineMeshesMeetByQuarterTurnsAndIntegerTranslations) {
  // The genus-3 surface's cut carries rotations by quarter turns; the paper's rectangle is planar.
  for (const char* name : {"3holes.off", "torus.obj"}) {
    SCOPED_TRACE(name);
    const LoadedInput input = load_input(test::shared_mesh(name));
    QuadOptions options;
    options.faces = 1500;
    const QuadResult r = quad_pipeline(input, cone_spec_for(input, ""), options);
    ASSERT_FALSE(r.transitions.empty());
    expect_integer_grid_map(r.quads, r.transitions);
    // Each shared run is listed from both sides, the second the inverse of the first.
    std::multiset<std::pair<int, int>> pairs;
    for (const GridTransition& t : r.transitions) pairs.insert({t.from, t.to});
    for (const GridTransition& t : r.transitions) EXPECT_EQ(pairs.count({t.from, t.to}), pairs.count({t.to, t.from}));
  }
}

TEST(GridTransitions, ABrokenGridIsABugOfTheExtractor) {
  const test::TracedCase c = test::traced("l", test::cell_domain(2, 2, 5, [](int i, int j) { return !(i == 1 && j == 1); }));
  QuadMesh q = extract_quads(map_of(c.map), c.map.V, c.skeleton, quantize_skeleton(c.skeleton, 0.25));
  ASSERT_GE(q.grids.size(), 2u);
  // Mirror one grid left to right: its shared border now meets its neighbour reflected.
  PatchGrid& g = q.grids[0];
  PatchGrid mirrored = g;
  for (int j = 0; j <= g.height; ++j)
    for (int i = 0; i <= g.width; ++i)
      mirrored.vertex[static_cast<std::size_t>(j * (g.width + 1) + i)] = g.at(g.width - i, j);
  g = mirrored;
  EXPECT_THROW(grid_transitions(q), std::logic_error);
}

}  // namespace
}  // namespace rq
