// The seamless map's transitions: fixed once from the holonomy, equal to what each cut edge's
// two sides say, inverse on the twins; a layout that is not seamless is refused.
#include "ricciquad/layout/seamless_map.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ricciquad/core/error.h"
#include "ricciquad/pipeline/flatten.h"
#include "ricciquad/pipeline/load_input.h"
#include "test_support.h"

namespace rq {
namespace {

/// Quarter turns from face(h)'s chart to face(twin(h))'s read from the edge's two sides alone.
int edge_reading(const SeamlessMap& map, Halfedge h) {
  const Mesh& m = map.mesh;
  const Halfedge t = m.twin(h);
  const Eigen::Vector2d here = map.layout.uv[m.next(h).idx] - map.layout.uv[h.idx];
  const Eigen::Vector2d there = map.layout.uv[t.idx] - map.layout.uv[m.next(t).idx];
  return nearest_quarter_turns(std::atan2(here.x() * there.y() - here.y() * there.x(), here.dot(there)));
}

TEST(SeamlessMap, FlattenFixesEveryCutEdgesQuarterTurnsOnce) {
  const LoadedInput input = load_input(test::shared_mesh("3holes.off"));
  const FlattenResult flat = flatten(input, cone_spec_for(input, ""));
  ASSERT_TRUE(flat.map);
  const SeamlessMap& map = *flat.map;
  EXPECT_EQ(map.mesh.nFaces(), flat.F.rows());
  int turned = 0, cut = 0;
  for (int h = 0; h < map.mesh.nInteriorHalfedges(); ++h) {
    const Halfedge he{h};
    if (map.mesh.isBoundary(map.mesh.twin(he))) continue;
    const int k = map.quarter_turns[he];
    EXPECT_EQ((k + map.quarter_turns[map.mesh.twin(he)]) % 4, 0);
    if (!map.cut.is_cut[map.mesh.edge(he)]) {
      EXPECT_EQ(k, 0);
      continue;
    }
    ++cut;
    turned += k != 0;
    EXPECT_EQ(k, edge_reading(map, he)) << "halfedge " << h;
  }
  EXPECT_GT(cut, 0);
  EXPECT_GT(turned, 0);   // a genus-3 surface with cones: some charts meet rotated
}

TEST(SeamlessMap, RefusesALayoutThatIsNotSeamless) {
  const LoadedInput input = load_input(test::shared_mesh("3holes.off"));
  const FlattenResult flat = flatten(input, cone_spec_for(input, ""));
  ASSERT_TRUE(flat.map);
  Holonomy off = flat.holonomy_after;
  ASSERT_FALSE(off.segments.empty());
  off.segments[0].rotation_error = 1e-3;   // as measured on a layout whose charts do not meet by k·π/2
  EXPECT_THROW(seamless_map(flat.map->mesh, flat.map->cut, flat.map->layout, off), NumericalError);
  Holonomy foreign = flat.holonomy_after;
  foreign.segments[0].halfedges.push_back(Halfedge{flat.map->mesh.nHalfedges() + 5});
  EXPECT_THROW(seamless_map(flat.map->mesh, flat.map->cut, flat.map->layout, foreign), InputError);
}

}  // namespace
}  // namespace rq
