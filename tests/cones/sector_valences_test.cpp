// Sector valences at feature vertices, feature corners in resolve_cones, Gauss–Bonnet per region.
#include "ricciquad/cones/sector_valences.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ricciquad/cones/region_gauss_bonnet.h"
#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"

namespace rq {
namespace {

Mesh mesh_of(const TriangleArrays& a) { return Mesh(static_cast<int>(a.V.rows()), a.F); }

TEST(SectorValences, RoundedAnglesAndAPrescribedTotal) {
  const TriangleArrays grid = grid_rectangle(4, 4, 1, 1);
  const Mesh mesh = mesh_of(grid);
  // An L: up the line x = 1/2 from the bottom to the centre (vertex 12), then right to x = 1.
  const EdgeData<char> flags = feature_edge_flags(mesh, make_feature_curves({{2, 7}, {7, 12}, {12, 13}, {13, 14}}));
  const std::vector<Sector> corner = feature_sectors(mesh, flags, Vertex{12});
  ASSERT_EQ(corner.size(), 2u);
  std::vector<int> k = rounded_sector_valences(mesh, grid.V, corner);
  std::sort(k.begin(), k.end());
  EXPECT_EQ(k, (std::vector<int>{1, 3}));   // 90° and 270°
  // A valence-5 cone there: the quarter turn goes to the sector whose rounding is farthest below.
  std::vector<int> five = rounded_sector_valences(mesh, grid.V, corner, 5);
  EXPECT_EQ(five[0] + five[1], 5);
  EXPECT_THROW(rounded_sector_valences(mesh, grid.V, corner, 1), InputError);
}

TEST(SectorValences, BoxCornersBecomeValenceThreeConesAndEveryFaceBalances) {
  const TriangleArrays box = cube_surface(3, false);
  const Mesh mesh = mesh_of(box);
  const EdgeData<char> flags = feature_edge_flags(mesh, sharp_edges(mesh, box.V, 35 * M_PI / 180));
  ConeSpec none;
  none.corners = ConeSpec::Corners::None;
  const ConeSet cones = resolve_cones(none, mesh, box.V, flags);
  ASSERT_EQ(cones.cones.size(), 8u);
  for (const Cone& c : cones.cones) EXPECT_EQ(c.valence, 3);
  for (const SectorValence& s : cones.sectors) {
    const bool corner = cones.valence[s.vertex] == 3;
    EXPECT_EQ(s.valence, corner ? 1 : 2) << s.vertex;
  }
  EXPECT_NO_THROW(require_gauss_bonnet(mesh, cones));
  EXPECT_NO_THROW(require_region_gauss_bonnet(mesh, cones, flags));
}

TEST(SectorValences, ARegionThatDoesNotBalanceIsRefusedByName) {
  const TriangleArrays grid = grid_rectangle(4, 4, 1, 1);
  const Mesh mesh = mesh_of(grid);
  // The diagonal from corner 0 to corner 24 through the grid's diagonals cuts the square into two
  // triangles, each with three corners (90°, 45°, 45° → valence 1): each needs one valence-3 cone.
  // Both cones in the upper one balance the square but neither triangle.
  const EdgeData<char> flags = feature_edge_flags(mesh, make_feature_curves({{0, 6}, {6, 12}, {12, 18}, {18, 24}}));
  ASSERT_TRUE(any_feature(flags));
  ConeSpec spec;   // corners auto
  for (int v : {11, 16}) {   // (1/4, 1/2) and (1/4, 3/4), above the diagonal
    ConeEntry cone;
    cone.vertex = v;
    cone.valence = 3;
    spec.cones.push_back(cone);
  }
  const ConeSet cones = resolve_cones(spec, mesh, grid.V, flags);
  EXPECT_NO_THROW(require_gauss_bonnet(mesh, cones));   // the whole square balances ...
  try {
    require_region_gauss_bonnet(mesh, cones, flags);     // ... its two triangles do not
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("region between feature curves"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("valences fall short of 4 by 1"), std::string::npos) << e.what();
  }
}

TEST(SectorValences, CarriedThroughARebuildKeepTheirValences) {
  const TriangleArrays grid = grid_rectangle(4, 4, 1, 1);
  const Mesh mesh = mesh_of(grid);
  const EdgeData<char> flags = feature_edge_flags(mesh, make_feature_curves({{2, 7}, {7, 12}, {12, 13}, {13, 14}}));
  std::vector<SectorValence> previous = sector_valences(mesh, grid.V, flags, VertexData<int>(25, 0));
  for (SectorValence& s : previous) s.valence += 1;   // a marker the carry must keep
  const std::vector<SectorValence> carried = carry_sector_valences(previous, mesh, grid.V, flags);
  ASSERT_EQ(carried.size(), previous.size());
  for (std::size_t i = 0; i < carried.size(); ++i) EXPECT_EQ(carried[i].valence, previous[i].valence);
  // A vertex that had sectors keeps them, so one whose edges are not its old ones is a bug.
  std::vector<SectorValence> moved = previous;
  for (SectorValence& s : moved)
    if (s.vertex == 12) s.after = 0;   // toward the far corner, no feature edge of 12 on it
  EXPECT_THROW(carry_sector_valences(moved, mesh, grid.V, flags), std::logic_error);
  // A vertex without sectors before (a midpoint put on the curve) gets its rounded ones.
  const std::vector<SectorValence> fresh = carry_sector_valences({}, mesh, grid.V, flags);
  EXPECT_EQ(fresh.size(), previous.size());
}

}  // namespace
}  // namespace rq
