// Gauss–Bonnet on analytic cases, and the wording of its error.
#include "ricciquad/cones/cone_spec.h"

#include <gtest/gtest.h>

#include "test_support.h"

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"

namespace rq {
namespace {

struct Case {
  TriangleArrays a;
  Mesh mesh;
  explicit Case(TriangleArrays arrays) : a(std::move(arrays)), mesh(static_cast<int>(a.V.rows()), a.F) {}
  ConeSet cones(const std::string& spec) const { return resolve_cones(parse_cone_spec(spec, "c"), mesh, a.V); }
};

std::string cube_corner_cones(int count) {
  std::string s = R"({"cones": [)";
  for (int i = 0; i < count; ++i)
    s += std::string(i ? ", " : "") + "{\"position\": [" + (i & 1 ? "1" : "-1") + ", " + (i & 2 ? "1" : "-1") + ", " +
         (i & 4 ? "1" : "-1") + "], \"valence\": 3}";
  return s + "]}";
}

std::string error_of(const Case& c, const ConeSet& s) { return test::input_error_message([&] { require_gauss_bonnet(c.mesh, s); }); }

TEST(GaussBonnet, RectangleWithFourAutomaticCornersHolds) {
  const Case c(grid_rectangle(5, 3, 5.0, 3.0));
  const GaussBonnet gb = gauss_bonnet(c.mesh, c.cones("{}"));
  EXPECT_EQ(gb.prescribed, 4);
  EXPECT_EQ(gb.required, 4);
  EXPECT_TRUE(gb.ok());
  EXPECT_NO_THROW(require_gauss_bonnet(c.mesh, c.cones("{}")));
}

TEST(GaussBonnet, CubeWithEightValenceThreeConesHolds) {
  const Case c(cube_surface(3, false));
  const GaussBonnet gb = gauss_bonnet(c.mesh, c.cones(cube_corner_cones(8)));
  EXPECT_EQ(gb.prescribed, 8);
  EXPECT_EQ(gb.required, 8);
  EXPECT_NO_THROW(require_gauss_bonnet(c.mesh, c.cones(cube_corner_cones(8))));
}

TEST(GaussBonnet, TorusWithoutConesHolds) {
  const Case c(torus(12, 6, 2.0, 0.7));
  const GaussBonnet gb = gauss_bonnet(c.mesh, c.cones("{}"));
  EXPECT_EQ(gb.prescribed, 0);
  EXPECT_EQ(gb.required, 0);
  EXPECT_TRUE(gb.ok());
}

TEST(GaussBonnet, MissingConeGivesBothTotalsAndAFix) {
  const Case c(cube_surface(3, false));
  const std::string e = error_of(c, c.cones(cube_corner_cones(7)));
  EXPECT_NE(e.find("7 interior cone(s) and 0 boundary corner(s) prescribe total curvature 7"), std::string::npos) << e;
  EXPECT_NE(e.find("χ = 2 requires 4χ = 8"), std::string::npos) << e;
  EXPECT_NE(e.find("fall short of 4 by 1 in total (e.g. one of valence 3)"), std::string::npos) << e;
  EXPECT_EQ(e.find("boundary corners of valence"), std::string::npos) << e;
}

TEST(GaussBonnet, TooMuchPositiveCurvatureSuggestsHigherValences) {
  const Case c(grid_rectangle(5, 3, 5.0, 3.0));
  // Four corners (+4) and an interior valence-2 cone (+2) against 4χ = 4.
  const std::string e = error_of(c, c.cones(R"({"cones": [{"vertex": 8, "valence": 2}]})"));
  EXPECT_NE(e.find("prescribe total curvature 6"), std::string::npos) << e;
  EXPECT_NE(e.find("requires 4χ = 4"), std::string::npos) << e;
  EXPECT_NE(e.find("exceed 4 by 2 in total (e.g. one of valence 6, or 2 of valence 5)"), std::string::npos) << e;
  EXPECT_NE(e.find("boundary corners of valence 3"), std::string::npos) << e;
}

TEST(GaussBonnet, LargeDeficitListsSeveralWaysToFixIt) {
  const Case c(torus(12, 6, 2.0, 0.7));
  const GaussBonnet gb = gauss_bonnet(c.mesh, c.cones(R"({"cones": [{"vertex": 3, "valence": 12}]})"));
  EXPECT_EQ(gb.prescribed, -8);
  const std::string e = error_of(c, c.cones(R"({"cones": [{"vertex": 3, "valence": 12}]})"));
  EXPECT_NE(e.find("fall short of 4 by 8 in total (e.g. 8 of valence 3, or 4 of valence 2)"), std::string::npos) << e;
}

/// The 6×3 grid on [0,6]×[0,3] without the unit squares at (1,1) and (4,1): χ = −1, three loops.
TriangleArrays grid_with_two_square_holes() {
  TriangleArrays g = grid_rectangle(6, 3, 6.0, 3.0);
  Eigen::MatrixXi F(g.F.rows() - 4, 3);
  int k = 0;
  for (int f = 0; f < g.F.rows(); ++f) {
    const Eigen::Vector3d c = (g.V.row(g.F(f, 0)) + g.V.row(g.F(f, 1)) + g.V.row(g.F(f, 2))).transpose() / 3;
    const bool in_hole = c.y() > 1 && c.y() < 2 && ((c.x() > 1 && c.x() < 2) || (c.x() > 4 && c.x() < 5));
    if (!in_hole) F.row(k++) = g.F.row(f);
  }
  g.F = F;
  return g;
}

TEST(GaussBonnet, SquareHolesBalanceTheirReflexCornersAgainstTheOuterOnes) {
  const Case c(grid_with_two_square_holes());
  const ConeSet automatic = c.cones("{}");
  EXPECT_EQ(automatic.cones.size(), 12u);   // 4 outer corners of valence 1, 8 hole corners of valence 3
  const GaussBonnet gb = gauss_bonnet(c.mesh, automatic);
  EXPECT_EQ(gb.prescribed, -4);
  EXPECT_EQ(gb.required, -4);
}

TEST(GaussBonnet, OuterCornersAloneOnAnAnnulusPairAskForNegativeCurvature) {
  const Case c(grid_with_two_square_holes());
  const std::string e = error_of(c, c.cones(R"({"corners": [{"vertex": 0, "valence": 1}, {"vertex": 6, "valence": 1},
                                                            {"vertex": 21, "valence": 1}, {"vertex": 27, "valence": 1}]})"));
  EXPECT_NE(e.find("0 interior cone(s) and 4 boundary corner(s) prescribe total curvature 4"), std::string::npos) << e;
  EXPECT_NE(e.find("χ = -1 requires 4χ = -4"), std::string::npos) << e;
  EXPECT_NE(e.find("exceed 4 by 8 in total (e.g. one of valence 12, 2 of valence 8, 4 of valence 6, or 8 of valence 5)"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("remove boundary corners of valence 1"), std::string::npos) << e;
}

}  // namespace
}  // namespace rq
