// Independent checks of a quad mesh for the extract tests: counts edges, loops and valences.
#pragma once
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <utility>

#include "ricciquad/extract/extract_quads.h"

namespace rq::test {

/// Topology of a quad mesh counted from its quads.
struct QuadTopology {
  int vertices = 0, edges = 0, faces = 0, boundary_edges = 0, boundary_loops = 0;
  int euler() const { return vertices - edges + faces; }
  std::map<int, int> valence;        // per vertex: incident edges
  std::set<int> boundary_vertices;
};

/// Expects every edge in one or two quads, each directed edge at most once (consistent
/// orientation), every vertex used, boundary vertices on exactly two boundary edges; counts
/// the boundary loops.
inline QuadTopology check_quad_topology(const QuadMesh& q) {
  QuadTopology t;
  t.vertices = static_cast<int>(q.V.rows());
  t.faces = static_cast<int>(q.Q.rows());
  std::map<std::pair<int, int>, int> undirected;
  std::set<std::pair<int, int>> directed;
  std::set<int> used;
  for (int f = 0; f < q.Q.rows(); ++f)
    for (int k = 0; k < 4; ++k) {
      const int a = q.Q(f, k), b = q.Q(f, (k + 1) % 4);
      EXPECT_GE(a, 0);
      EXPECT_LT(a, t.vertices);
      EXPECT_NE(a, b) << "quad " << f;
      used.insert(a);
      EXPECT_TRUE(directed.insert({a, b}).second) << "directed edge " << a << "→" << b << " twice";
      ++undirected[{std::min(a, b), std::max(a, b)}];
    }
  EXPECT_EQ(static_cast<int>(used.size()), t.vertices) << "unused vertices";
  t.edges = static_cast<int>(undirected.size());
  std::map<int, int> next;   // boundary successor
  for (const auto& [e, count] : undirected) {
    EXPECT_LE(count, 2) << "edge " << e.first << "-" << e.second << " in " << count << " quads";
    ++t.valence[e.first];
    ++t.valence[e.second];
    if (count != 1) continue;
    ++t.boundary_edges;
    const bool forward = directed.count(e) > 0;
    const int from = forward ? e.first : e.second, to = forward ? e.second : e.first;
    EXPECT_TRUE(next.emplace(from, to).second) << "boundary vertex " << from << " is non-manifold";
    t.boundary_vertices.insert(from);
  }
  std::set<int> walked;
  for (const auto& [start, unused] : next) {
    if (walked.count(start)) continue;
    ++t.boundary_loops;
    int v = start;
    while (walked.insert(v).second) {
      auto it = next.find(v);
      if (it == next.end()) {
        ADD_FAILURE() << "boundary does not close at " << v;
        break;
      }
      v = it->second;
    }
  }
  return t;
}

}  // namespace rq::test
