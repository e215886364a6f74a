// Domain-spec parsing: accepted forms and every InputError with its message.
#include "ricciquad/domain/domain.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ricciquad/core/error.h"
#include "test_support.h"

namespace rq {
namespace {

const std::string kOuter = R"("outer": {"polygon": [[0, 0], [4, 0], [4, 2], [0, 2]]})";
const std::string kTwoCircles =
    R"("holes": [{"circle": {"center": [1, 1], "radius": 0.4}}, {"circle": {"center": [3, 1], "radius": 0.4}}])";

std::string error_of(const std::string& text) { return test::input_error_message([&] { parse_domain_spec(text, "d.json"); }); }

TEST(DomainSpec, ReadsOuterHolesSizeAndCones) {
  const DomainSpec s = parse_domain_spec(
      "{" + kOuter + ", " + kTwoCircles +
          R"(, "mesh_size": 0.05, "cones": [{"position": [2, 1], "valence": 8}], "corners": "none"})",
      "d");
  EXPECT_EQ(s.outer.rows(), 4);
  EXPECT_EQ(s.outer(2, 0), 4.0);
  ASSERT_EQ(s.holes.size(), 2u);
  EXPECT_EQ(s.holes[1].center, Eigen::Vector2d(3, 1));
  EXPECT_EQ(s.holes[1].radius, 0.4);
  EXPECT_EQ(s.holes[0].polygon.rows(), 0);
  EXPECT_EQ(s.mesh_size, 0.05);
  EXPECT_EQ(s.target_vertices, 0);
  ASSERT_EQ(s.cones.cones.size(), 1u);
  EXPECT_EQ(*s.cones.cones[0].position, Eigen::Vector3d(2, 1, 0));
  EXPECT_EQ(s.cones.corners, ConeSpec::Corners::None);
}

TEST(DomainSpec, SizeDefaultsToTenThousandVertices) {
  const DomainSpec s = parse_domain_spec("{" + kOuter + "}", "d");
  EXPECT_EQ(s.target_vertices, kDefaultDomainVertices);
  EXPECT_EQ(s.mesh_size, 0);
  EXPECT_EQ(parse_domain_spec("{" + kOuter + R"(, "target_vertices": 500})", "d").target_vertices, 500);
  EXPECT_NE(error_of("{" + kOuter + R"(, "target_vertices": 500, "mesh_size": 0.1})").find("not both"),
            std::string::npos);
  EXPECT_NE(error_of("{" + kOuter + R"(, "mesh_size": 0})").find("mesh_size must be > 0"), std::string::npos);
  EXPECT_NE(error_of("{" + kOuter + R"(, "mesh_size": 1e-6})").find("would give about"), std::string::npos);
  EXPECT_NE(error_of("{" + kOuter + R"(, "target_vertices": 2.5})").find("target_vertices must be an integer"),
            std::string::npos);
}

TEST(DomainSpec, UnknownKeysAndMissingOuter) {
  std::string e = error_of("{" + kOuter + R"(, "holez": []})");
  EXPECT_NE(e.find("unknown key \"holez\""), std::string::npos) << e;
  EXPECT_NE(e.find("\"holes\""), std::string::npos) << e;
  e = error_of(R"({"holes": []})");
  EXPECT_NE(e.find("missing \"outer\""), std::string::npos) << e;
  e = error_of("{" + kOuter + R"(, "holes": [{"circle": {"center": [1, 1], "radius": 0.4, "r": 1}}]})");
  EXPECT_NE(e.find("holes[0].circle: unknown key \"r\""), std::string::npos) << e;
}

TEST(DomainSpec, RefusesBadPolygons) {
  std::string e = error_of(R"({"outer": {"polygon": [[0, 0], [1, 0]]}})");
  EXPECT_NE(e.find("outer.polygon must list at least 3 points"), std::string::npos) << e;
  e = error_of(R"({"outer": {"polygon": [[0, 0], [2, 2], [2, 0], [0, 2]]}})");
  EXPECT_NE(e.find("outer.polygon is self-intersecting: edge 0 (point 0 → 1) meets edge 2 (point 2 → 3)"),
            std::string::npos)
      << e;
  e = error_of(R"({"outer": {"polygon": [[0, 0], [1, 0], [1, 0], [0, 1]]}})");
  EXPECT_NE(e.find("point 2 repeats point 1"), std::string::npos) << e;
  e = error_of(R"({"outer": {"polygon": [[0, 0], [1, 0], [1, 1, 2]]}})");
  EXPECT_NE(e.find("outer.polygon[2] must be a planar point"), std::string::npos) << e;
  e = error_of(R"({"outer": {"polygon": [[0, 0], [3, 0], [3, 1], [1e-60, 1], [1, 3], [0, 3]]}})");
  EXPECT_NE(e.find("outer.polygon: point 3 (1e-60, 1) is 1e-60 from edge 5 (point 5 → 0)"), std::string::npos) << e;
  EXPECT_NE(e.find("nearly touches itself"), std::string::npos) << e;
  e = error_of(R"({"outer": {"polygon": [[0, 0], [1e200, 0], [0, 1]]}})");
  EXPECT_NE(e.find("outer.polygon has a coordinate that is not finite or beyond ±1e9"), std::string::npos) << e;
}

TEST(DomainSpec, RefusesHolesOutsideOrOverlapping) {
  std::string e = error_of("{" + kOuter + R"(, "holes": [{"circle": {"center": [5, 1], "radius": 0.4}}]})");
  EXPECT_NE(e.find("holes[0] is not strictly inside the outer polygon"), std::string::npos) << e;
  e = error_of("{" + kOuter + R"(, "holes": [{"circle": {"center": [0.3, 1], "radius": 0.4}}]})");
  EXPECT_NE(e.find("holes[0] is not strictly inside"), std::string::npos) << e;
  e = error_of("{" + kOuter + R"(, "holes": [{"polygon": [[3, 1], [5, 1], [5, 1.5]]}]})");
  EXPECT_NE(e.find("holes[0] is not strictly inside"), std::string::npos) << e;
  e = error_of("{" + kOuter +
               R"(, "holes": [{"circle": {"center": [1, 1], "radius": 0.4}}, {"circle": {"center": [1.5, 1], "radius": 0.2}}]})");
  EXPECT_NE(e.find("holes[0] and holes[1] overlap or touch"), std::string::npos) << e;
  e = error_of("{" + kOuter +
               R"(, "holes": [{"polygon": [[0.5, 0.5], [1.5, 0.5], [1.5, 1.5], [0.5, 1.5]]}, {"circle": {"center": [1, 1], "radius": 0.1}}]})");
  EXPECT_NE(e.find("holes[0] and holes[1] overlap"), std::string::npos) << e;
  e = error_of("{" + kOuter +
               R"(, "holes": [{"polygon": [[0.5, 0.5], [1.5, 0.5], [1.5, 1.5], [0.5, 1.5]]}, {"polygon": [[1, 1], [2, 1], [2, 1.8]]}]})");
  EXPECT_NE(e.find("holes[0] and holes[1] overlap"), std::string::npos) << e;
  e = error_of("{" + kOuter + R"(, "holes": [{"polygon": [[0.5, 1e-14], [1, 0.5], [0.5, 0.5]]}]})");
  EXPECT_NE(e.find("holes[0] is not strictly inside"), std::string::npos) << e;
  e = error_of("{" + kOuter +
               R"(, "holes": [{"polygon": [[0.5, 0.5], [1, 0.5], [1, 1], [0.5, 1]]}, {"polygon": [[1.000000000001, 0.5], [1.5, 0.5], [1.5, 1]]}]})");
  EXPECT_NE(e.find("holes[0] and holes[1] overlap or touch"), std::string::npos) << e;
  e = error_of("{" + kOuter + R"(, "holes": [{"circle": {"center": [1, 1], "radius": -1}}]})");
  EXPECT_NE(e.find("holes[0].circle.radius must be > 0"), std::string::npos) << e;
  EXPECT_NE(e.find("got -1"), std::string::npos) << e;
  e = error_of("{" + kOuter + R"(, "holes": [{"circle": {"center": [1, 1], "radius": 0.1}, "polygon": []}]})");
  EXPECT_NE(e.find("exactly one of \"polygon\" or \"circle\""), std::string::npos) << e;
}

TEST(DomainSpec, RefusesConesOutsideTheDomainAndCornersOffTheBoundary) {
  std::string e = error_of("{" + kOuter + ", " + kTwoCircles + R"(, "cones": [{"position": [1, 1], "valence": 5}]})");
  EXPECT_NE(e.find("cones[0] at (1, 1) is outside the domain"), std::string::npos) << e;
  e = error_of("{" + kOuter + R"(, "cones": [{"position": [4, 1], "valence": 5}]})");
  EXPECT_NE(e.find("cones[0] at (4, 1) is on the boundary"), std::string::npos) << e;
  e = error_of("{" + kOuter + R"(, "cones": [{"position": [9, 1], "valence": 5}]})");
  EXPECT_NE(e.find("is outside the domain"), std::string::npos) << e;
  e = error_of("{" + kOuter + R"(, "cones": [{"vertex": 3, "valence": 5}]})");
  EXPECT_NE(e.find("cones[0] gives a vertex index, unknown before meshing"), std::string::npos) << e;
  e = error_of("{" + kOuter + R"(, "cones": [{"position": [2, 1], "valence": 5}, {"position": [2, 1], "valence": 3}]})");
  EXPECT_NE(e.find("cones[0] and cones[1] are both at (2, 1)"), std::string::npos) << e;
  e = error_of("{" + kOuter + R"(, "corners": [{"position": [2, 0.5], "valence": 1}]})");
  EXPECT_NE(e.find("corners[0] at (2, 0.5) is 0.5 away from the domain boundary"), std::string::npos) << e;
  EXPECT_EQ(error_of("{" + kOuter + ", " + kTwoCircles + R"(, "corners": [{"position": [1.4, 1], "valence": 3}]})"), "");
}

TEST(DomainSpec, CheckRefusesSpecsBuiltInCodeThatTheParserWouldRefuse) {
  DomainSpec spec = parse_domain_spec("{" + kOuter + ", " + kTwoCircles + "}", "d");
  EXPECT_NO_THROW(check_domain_spec(spec, "code"));
  spec.holes[1].center = Eigen::Vector2d(1.2, 1);
  EXPECT_THROW(check_domain_spec(spec, "code"), InputError);
  spec.holes[1].center = Eigen::Vector2d(5, 1);
  EXPECT_THROW(check_domain_spec(spec, "code"), InputError);
  spec.holes.pop_back();
  spec.target_vertices = 0;
  EXPECT_THROW(check_domain_spec(spec, "code"), InputError);
  spec.target_vertices = 100;
  ConeEntry nowhere;
  nowhere.position = Eigen::Vector3d(NAN, 1, 0);
  spec.cones.cones.push_back(nowhere);
  try {
    check_domain_spec(spec, "code");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("code: cones[0].position must be a finite planar point"), std::string::npos)
        << e.what();
  }
}

TEST(DomainSpec, ToleranceScalesWithTheOuterPolygon) {
  EXPECT_DOUBLE_EQ(domain_tolerance(parse_domain_spec("{" + kOuter + "}", "d")), 1e-6 * std::sqrt(20.0));
}

TEST(DomainSpec, ReadsFiles) {
  const std::string dir = test::temp_dir();
  test::write_text(dir + "/d.json", "{" + kOuter + "}");
  EXPECT_EQ(read_domain_spec(dir + "/d.json").outer.rows(), 4);
  EXPECT_THROW(read_domain_spec(dir + "/nothing.json"), InputError);
}

}  // namespace
}  // namespace rq
