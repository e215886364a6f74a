// Cone-spec parsing: accepted forms and every InputError the parser raises.
#include "ricciquad/cones/cone_spec.h"

#include <gtest/gtest.h>

#include "ricciquad/core/error.h"
#include "test_support.h"

namespace rq {
namespace {

std::string error_of(const std::string& text) { return test::input_error_message([&] { parse_cone_spec(text, "c.json"); }); }

TEST(ConeSpecParse, ReadsVerticesPositionsAndCornerRules) {
  const ConeSpec s = parse_cone_spec(
      R"({"cones": [{"vertex": 812, "valence": 5}, {"position": [1.0, 1.6], "valence": 6}], "corners": "none"})", "c");
  ASSERT_EQ(s.cones.size(), 2u);
  EXPECT_EQ(*s.cones[0].vertex, 812);
  EXPECT_FALSE(s.cones[0].position.has_value());
  EXPECT_EQ(s.cones[0].valence, 5);
  EXPECT_EQ(*s.cones[1].position, Eigen::Vector3d(1.0, 1.6, 0.0));
  EXPECT_EQ(s.corners, ConeSpec::Corners::None);
  EXPECT_EQ(parse_cone_spec(R"({"cones": []})", "c").corners, ConeSpec::Corners::Auto);
  EXPECT_EQ(parse_cone_spec(R"({"corners": "auto"})", "c").corners, ConeSpec::Corners::Auto);
  const ConeSpec l = parse_cone_spec(R"({"corners": [{"position": [0, 0, 2], "valence": 1}, {"vertex": 3, "valence": 3}]})", "c");
  EXPECT_EQ(l.corners, ConeSpec::Corners::List);
  ASSERT_EQ(l.corner_list.size(), 2u);
  EXPECT_EQ(*l.corner_list[0].position, Eigen::Vector3d(0, 0, 2));
  EXPECT_EQ(l.corner_list[1].valence, 3);
}

TEST(ConeSpecParse, SyntaxErrorNamesLineAndColumn) {
  const std::string e = error_of("{\n  \"cones\": [\n    {\"vertex\": 1, \"valence\": 5},,\n  ]\n}");
  EXPECT_NE(e.find("c.json"), std::string::npos) << e;
  EXPECT_NE(e.find("line 3, column 33"), std::string::npos) << e;
}

TEST(ConeSpecParse, UnknownKeysListTheAllowedOnes) {
  std::string e = error_of(R"({"cone": []})");
  EXPECT_NE(e.find("unknown key \"cone\""), std::string::npos) << e;
  EXPECT_NE(e.find("\"cones\", \"corners\""), std::string::npos) << e;
  e = error_of(R"({"cones": [{"vertex": 1, "valence": 5, "weight": 2}]})");
  EXPECT_NE(e.find("cones[0]: unknown key \"weight\""), std::string::npos) << e;
  EXPECT_NE(e.find("\"vertex\", \"position\", \"valence\""), std::string::npos) << e;
}

TEST(ConeSpecParse, RefusesBadValences) {
  EXPECT_NE(error_of(R"({"cones": [{"vertex": 1, "valence": 0}]})").find("cones[0].valence must be an integer from 1"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"cones": [{"vertex": 1, "valence": -3}]})").find("got -3"), std::string::npos);
  EXPECT_NE(error_of(R"({"cones": [{"vertex": 1, "valence": 4.5}]})").find("must be an integer, got 4.5"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"cones": [{"vertex": 1, "valence": "5"}]})").find("must be a number"), std::string::npos);
  EXPECT_NE(error_of(R"({"cones": [{"vertex": 1}]})").find("has no \"valence\""), std::string::npos);
  EXPECT_EQ(parse_cone_spec(R"({"cones": [{"vertex": 1, "valence": 5.0}]})", "c").cones[0].valence, 5);
}

TEST(ConeSpecParse, RefusesEntriesWithNeitherOrBothLocations) {
  EXPECT_NE(error_of(R"({"cones": [{"valence": 5}]})").find("cones[0] has neither \"vertex\" nor \"position\""),
            std::string::npos);
  EXPECT_NE(error_of(R"({"cones": [{"vertex": 2, "position": [0, 0], "valence": 5}]})").find("has both"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"cones": [{"vertex": -1, "valence": 5}]})").find("cones[0].vertex must be a vertex index"),
            std::string::npos);
}

TEST(ConeSpecParse, RefusesPositionsOfWrongDimension) {
  EXPECT_NE(error_of(R"({"cones": [{"position": [1], "valence": 5}]})").find("cones[0].position must be a point"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"cones": [{"position": [1, 2, 3, 4], "valence": 5}]})").find("[x, y] or [x, y, z]"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"cones": [{"position": [1, "a"], "valence": 5}]})").find("position[1] must be a number"),
            std::string::npos);
}

TEST(ConeSpecParse, RefusesBadCornerRulesAndShapes) {
  EXPECT_NE(error_of(R"({"corners": "some"})").find("corners must be \"auto\", \"none\" or a list"), std::string::npos);
  EXPECT_NE(error_of(R"({"cones": {"vertex": 1}})").find("cones must be a list"), std::string::npos);
  EXPECT_NE(error_of(R"([1, 2])").find("must be a JSON object"), std::string::npos);
  EXPECT_NE(error_of(R"({"cones": [7]})").find("cones[0] must be a JSON object"), std::string::npos);
}

TEST(ConeSpecParse, ReadsFilesAndNamesMissingOnes) {
  const std::string dir = test::temp_dir();
  test::write_text(dir + "/c.json", R"({"cones": [{"vertex": 4, "valence": 3}]})");
  EXPECT_EQ(read_cone_spec(dir + "/c.json").cones.at(0).valence, 3);
  try {
    read_cone_spec(dir + "/missing.json");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.json: cannot open"), std::string::npos) << e.what();
  }
}

TEST(ConeSpecParse, FeaturesArePolylinesOfVertexIndices) {
  const ConeSpec spec = parse_cone_spec(R"({"cones": [], "features": [[0, 1, 2], [7, 8]]})", "test");
  ASSERT_EQ(spec.features.size(), 3u);
  EXPECT_EQ(spec.features[0], std::make_pair(0, 1));
  EXPECT_EQ(spec.features[1], std::make_pair(1, 2));
  EXPECT_EQ(spec.features[2], std::make_pair(7, 8));
  EXPECT_EQ(parse_cone_spec(cone_spec_json(spec), "again").features, spec.features);
  for (const char* bad : {R"({"features": 3})", R"({"features": [[1]]})", R"({"features": [[1, -2]]})",
                          R"({"features": [[1, 2.5]]})", R"({"features": [["a", "b"]]})"})
    EXPECT_THROW(parse_cone_spec(bad, "test"), InputError) << bad;
}

}  // namespace
}  // namespace rq
