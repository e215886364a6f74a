// Cone resolution: snapping, corner rules, conflicts, and the per-vertex targets.
#include "ricciquad/cones/cone_spec.h"

#include <gtest/gtest.h>

#include "test_support.h"

#include <cmath>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"

namespace rq {
namespace {

struct Grid {
  TriangleArrays a = grid_rectangle(4, 2, 4.0, 2.0);   // vertex (i, j) has index 5j + i
  Mesh mesh{static_cast<int>(a.V.rows()), a.F};
};

std::string error_of(const std::string& spec, const Grid& g) { return test::input_error_message([&] { resolve_cones(parse_cone_spec(spec, "c"), g.mesh, g.a.V); }); }

TEST(ResolveCones, SnapsPositionsAndSetsTargets) {
  const Grid g;
  const ConeSet s = resolve_cones(
      parse_cone_spec(R"({"cones": [{"position": [2.1, 0.95], "valence": 6}, {"vertex": 6, "valence": 3}]})", "c"),
      g.mesh, g.a.V);
  ASSERT_EQ(s.cones.size(), 6u);   // two cones and the rectangle's four corners
  EXPECT_EQ(s.valence[7], 6);
  EXPECT_EQ(s.valence[6], 3);
  EXPECT_EQ(s.valence[8], 4);
  EXPECT_EQ(s.valence[2], 2);
  EXPECT_EQ(s.valence[0], 1);
  for (int v = 0; v < g.mesh.nVertices(); ++v) EXPECT_DOUBLE_EQ(s.target_angle[v], s.valence[v] * M_PI / 2);
  for (std::size_t i = 1; i < s.cones.size(); ++i) EXPECT_LT(s.cones[i - 1].vertex, s.cones[i].vertex);
  EXPECT_EQ(s.cones[2].vertex, 6);
  EXPECT_FALSE(s.cones[2].boundary);
  EXPECT_EQ(s.cones[3].position, Eigen::Vector3d(2, 1, 0));
}

TEST(ResolveCones, CornerListReplacesAutomaticCorners) {
  const Grid g;
  const ConeSet s = resolve_cones(parse_cone_spec(R"({"corners": [{"vertex": 2, "valence": 3}]})", "c"), g.mesh, g.a.V);
  ASSERT_EQ(s.cones.size(), 1u);
  EXPECT_TRUE(s.cones[0].boundary);
  EXPECT_EQ(s.valence[0], 2);
  EXPECT_EQ(s.valence[2], 3);
  EXPECT_TRUE(resolve_cones(parse_cone_spec(R"({"corners": "none"})", "c"), g.mesh, g.a.V).cones.empty());
}

TEST(ResolveCones, RefusesOutOfRangeAndFarAwayCones) {
  const Grid g;
  std::string e = error_of(R"({"cones": [{"vertex": 15, "valence": 5}]})", g);
  EXPECT_NE(e.find("cones[0]: vertex 15 is out of range: the mesh has 15 vertices"), std::string::npos) << e;
  e = error_of(R"({"cones": [{"position": [2, 1, 1.5], "valence": 5}]})", g);
  EXPECT_NE(e.find("cones[0]: position (2, 1, 1.5) is 1.5 away from the nearest vertex 7"), std::string::npos) << e;
  EXPECT_NE(e.find("\"vertex\": 7"), std::string::npos) << e;
}

TEST(ResolveCones, RefusesTwoSingularitiesOnOneVertex) {
  const Grid g;
  const std::string e = error_of(R"({"cones": [{"vertex": 7, "valence": 5}, {"position": [2, 1], "valence": 3}]})", g);
  EXPECT_NE(e.find("cones[0] and cones[1] are both on vertex 7"), std::string::npos) << e;
  const std::string c = error_of(R"({"corners": [{"vertex": 1, "valence": 1}, {"vertex": 1, "valence": 3}]})", g);
  EXPECT_NE(c.find("corners[0] and corners[1] are both on vertex 1"), std::string::npos) << c;
}

TEST(ResolveCones, SendsBoundarySingularitiesToCornersAndBack) {
  const Grid g;
  std::string e = error_of(R"({"cones": [{"vertex": 2, "valence": 5}]})", g);
  EXPECT_NE(e.find("cones[0] (vertex 2, valence 5) lies on the boundary: list boundary singularities under \"corners\""),
            std::string::npos)
      << e;
  e = error_of(R"({"corners": [{"vertex": 7, "valence": 1}]})", g);
  EXPECT_NE(e.find("corners[0] (vertex 7) is not on the boundary"), std::string::npos) << e;
}

TEST(ResolveCones, RefusesPositionsOfTheWrongShape) {
  const Grid g;
  EXPECT_THROW(resolve_cones(ConeSpec{}, g.mesh, Eigen::MatrixXd(g.a.V.leftCols(2))), InputError);
}

}  // namespace
}  // namespace rq
