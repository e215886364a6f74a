// Chart changes between the patch grids of a quad mesh, in integer arithmetic.
#include "ricciquad/extract/grid_transitions.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace rq {
namespace {

Eigen::Vector2i quarter_turn(const Eigen::Vector2i& p, int k) {
  Eigen::Vector2i q = p;
  for (int i = 0; i < k; ++i) q = Eigen::Vector2i(-q.y(), q.x());
  return q;
}

/// One border edge of a grid: its two quad vertices, their integer points, the unit normal
/// into the grid's cells, and its place along the grid's border (side, step) for runs.
struct BorderEdge {
  int grid = -1, side = 0, step = 0;
  int v0 = -1, v1 = -1;
  Eigen::Vector2i p0, p1, inward;
};

std::vector<BorderEdge> border_edges(const PatchGrid& g, int index) {
  std::vector<BorderEdge> out;
  auto add = [&](int side, int step, Eigen::Vector2i p0, Eigen::Vector2i p1, Eigen::Vector2i inward) {
    out.push_back({index, side, step, g.at(p0.x(), p0.y()), g.at(p1.x(), p1.y()), p0, p1, inward});
  };
  for (int i = 0; i < g.width; ++i) add(0, i, {i, 0}, {i + 1, 0}, {0, 1});
  for (int j = 0; j < g.height; ++j) add(1, j, {g.width, j}, {g.width, j + 1}, {-1, 0});
  for (int i = g.width; i > 0; --i) add(2, g.width - i, {i, g.height}, {i - 1, g.height}, {0, -1});
  for (int j = g.height; j > 0; --j) add(3, g.height - j, {0, j}, {0, j - 1}, {1, 0});
  return out;
}

/// The change taking edge a's points to edge b's (same two vertices), or a logic_error when no
/// orientation-keeping change of the integer lattice does.
GridTransition change_between(const BorderEdge& a, const BorderEdge& b) {
  // b's points of a's two vertices, in a's order.
  const Eigen::Vector2i b0 = b.v0 == a.v0 ? b.p0 : b.p1, b1 = b.v0 == a.v0 ? b.p1 : b.p0;
  GridTransition t;
  t.from = a.grid, t.to = b.grid, t.edges = 1;
  for (; t.quarter_turns < 4; ++t.quarter_turns)
    if (quarter_turn(a.p1 - a.p0, t.quarter_turns) == b1 - b0) break;
  if (t.quarter_turns == 4 || quarter_turn(a.inward, t.quarter_turns) != -b.inward)
    throw std::logic_error("internal error: extract: grids " + std::to_string(a.grid) + " and " +
                           std::to_string(b.grid) + " meet at quad vertices " + std::to_string(a.v0) + " and " +
                           std::to_string(a.v1) + " by a change that is not a quarter turn keeping orientation");
  t.translation = b0 - quarter_turn(a.p0, t.quarter_turns);
  return t;
}

}  // namespace

std::vector<GridTransition> grid_transitions(const QuadMesh& quads) {
  std::vector<BorderEdge> edges;
  for (std::size_t g = 0; g < quads.grids.size(); ++g) {
    const std::vector<BorderEdge> border = border_edges(quads.grids[g], static_cast<int>(g));
    edges.insert(edges.end(), border.begin(), border.end());
  }
  std::map<std::pair<int, int>, std::vector<std::size_t>> by_vertices;
  for (std::size_t e = 0; e < edges.size(); ++e)
    by_vertices[{std::min(edges[e].v0, edges[e].v1), std::max(edges[e].v0, edges[e].v1)}].push_back(e);
  std::vector<GridTransition> runs;
  const BorderEdge* last = nullptr;   // the edge that extended runs.back()
  for (const BorderEdge& a : edges) {
    const std::vector<std::size_t>& same = by_vertices[{std::min(a.v0, a.v1), std::max(a.v0, a.v1)}];
    if (same.size() > 2)
      throw std::logic_error("internal error: extract: the edge between quad vertices " + std::to_string(a.v0) +
                             " and " + std::to_string(a.v1) + " lies on " + std::to_string(same.size()) +
                             " patch grid sides");
    if (same.size() < 2) continue;   // on the boundary
    const BorderEdge& b = edges[same[0]].grid == a.grid && edges[same[0]].side == a.side &&
                                  edges[same[0]].step == a.step
                              ? edges[same[1]]
                              : edges[same[0]];
    const GridTransition t = change_between(a, b);
    const bool continues = last && last->grid == a.grid && last->side == a.side && last->step + 1 == a.step &&
                           runs.back().to == t.to && runs.back().quarter_turns == t.quarter_turns &&
                           runs.back().translation == t.translation;
    if (continues) ++runs.back().edges;
    else runs.push_back(t);
    last = &a;
  }
  return runs;
}

}  // namespace rq
