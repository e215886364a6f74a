// The scene JSON of the 3D view (src/render/html_scene_json.cpp): shapes, counts, rounding, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"
#include "../render/picture_checks.h"
#include "ricciquad/viewer/html_view.h"
#include "test_support.h"

namespace rq {
namespace {

/// Two triangles of the unit square with a uv map, one cone, one skeleton line and one quad.
Scene square_scene() {
  Scene s;
  s.V.resize(4, 3);
  s.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  s.F.resize(2, 3);
  s.F << 0, 1, 2, 0, 2, 3;
  s.uv.resize(6, 2);
  s.uv << 0, 0, 2, 0, 2, 2, 0, 0, 2, 2, 0, 2;
  s.cross_field.resize(2, 3);
  s.cross_field << 1, 0, 0, 1, 0, 0;
  s.cones.push_back({Eigen::Vector3d(0.5, 0.5, 0), 5, false});
  s.skeleton.push_back((Eigen::MatrixXd(2, 3) << 0, 0.5, 0, 1, 0.5, 0).finished());
  s.quad_V = s.V;
  s.quad_Q.resize(1, 4);
  s.quad_Q << 0, 1, 2, 3;
  s.checker_size = 0.25;
  return s;
}

TEST(HtmlSceneJson, HoldsEveryLayerWithFlatArraysOfTheRightLength) {
  const Scene s = square_scene();
  const nlohmann::json j = nlohmann::json::parse(html_scene_json(s, SceneLayers{}));
  EXPECT_EQ(j["surface"]["vertices"].size(), 12u);
  EXPECT_EQ(j["surface"]["faces"].size(), 6u);
  EXPECT_EQ(j["surface"]["uv"].size(), 12u);
  EXPECT_EQ(j["cross_field"].size(), 6u);
  EXPECT_DOUBLE_EQ(j["checker_size"].get<double>(), 0.25);
  ASSERT_EQ(j["cones"].size(), 1u);
  EXPECT_EQ(j["cones"][0]["valence"], 5);
  EXPECT_EQ(j["cones"][0]["boundary"], false);
  EXPECT_EQ(j["cones"][0]["position"], nlohmann::json::parse("[0.5,0.5,0]"));
  ASSERT_EQ(j["skeleton"].size(), 1u);
  EXPECT_EQ(j["skeleton"][0].size(), 6u);
  EXPECT_EQ(j["quads"]["vertices"].size(), 12u);
  EXPECT_EQ(j["quads"]["faces"], nlohmann::json::parse("[0,1,2,3]"));
  // Row-major: face 1 is 0, 2, 3; corner 4 (face 1, corner 1) has uv (2, 2).
  EXPECT_EQ(j["surface"]["faces"][3], 0);
  EXPECT_EQ(j["surface"]["faces"][4], 2);
  EXPECT_EQ(j["surface"]["faces"][5], 3);
  EXPECT_EQ(j["surface"]["uv"][8], 2);
  EXPECT_EQ(j["surface"]["uv"][9], 2);
}

TEST(HtmlSceneJson, LayersSayWhatIsShownFirst) {
  SceneLayers layers;
  layers.checkerboard = false;
  layers.cross_field = true;
  layers.quads = false;
  const nlohmann::json j = nlohmann::json::parse(html_scene_json(square_scene(), layers));
  EXPECT_EQ(j["layers"], nlohmann::json::parse(
                             R"({"checkerboard":false,"cross_field":true,"cones":true,"skeleton":true,"quads":false})"));
}

TEST(HtmlSceneJson, MissingLayersAreLeftOut) {
  Scene s;
  s.V = square_scene().V;
  s.F = square_scene().F;
  const nlohmann::json j = nlohmann::json::parse(html_scene_json(s, SceneLayers{}));
  EXPECT_FALSE(j["surface"].contains("uv"));
  for (const char* key : {"checker_size", "cross_field", "cones", "skeleton", "quads"}) EXPECT_FALSE(j.contains(key)) << key;
}

TEST(HtmlSceneJson, RealsHaveSevenSignificantDigits) {
  Scene s = square_scene();
  s.V(1, 0) = 1.23456789012;
  s.V(2, 1) = -9.87654321e-5;
  const std::string text = html_scene_json(s, SceneLayers{});
  EXPECT_NE(text.find("1.234568,"), std::string::npos);
  EXPECT_NE(text.find("-9.876543e-05"), std::string::npos);
  EXPECT_EQ(text.find("1.2345679"), std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_NEAR(j["surface"]["vertices"][3].get<double>(), 1.23456789012, 1e-6);
}

TEST(HtmlSceneJson, GridSceneHasOneEntryPerVertexFaceAndCorner) {
  const TriangleArrays grid = grid_rectangle(7, 5, 3.5, 2.5);
  const Scene s = test::xy_mapped_scene(grid.V, grid.F, 0.5);
  const nlohmann::json j = nlohmann::json::parse(html_scene_json(s, SceneLayers{}));
  EXPECT_EQ(j["surface"]["vertices"].size(), static_cast<std::size_t>(3 * grid.V.rows()));
  EXPECT_EQ(j["surface"]["faces"].size(), static_cast<std::size_t>(3 * grid.F.rows()));
  EXPECT_EQ(j["surface"]["uv"].size(), static_cast<std::size_t>(6 * grid.F.rows()));
  for (std::size_t i = 0; i < j["surface"]["vertices"].size(); ++i)
    ASSERT_NEAR(j["surface"]["vertices"][i].get<double>(), grid.V(static_cast<Eigen::Index>(i / 3), static_cast<Eigen::Index>(i % 3)), 1e-6);
}

TEST(HtmlSceneJson, NonFiniteValuesAreRefusedNamingTheElement) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  Scene s = square_scene();
  s.V(2, 1) = nan;
  EXPECT_NE(test::input_error_message([&] { html_scene_json(s, {}); }).find("surface vertex 2"), std::string::npos);
  s = square_scene();
  s.uv(4, 0) = inf;
  EXPECT_NE(test::input_error_message([&] { html_scene_json(s, {}); }).find("uv corner 4"), std::string::npos);
  s = square_scene();
  s.cones[0].position.z() = nan;
  EXPECT_NE(test::input_error_message([&] { html_scene_json(s, {}); }).find("cone 0"), std::string::npos);
  s = square_scene();
  s.skeleton[0](1, 2) = -inf;
  EXPECT_NE(test::input_error_message([&] { html_scene_json(s, {}); }).find("point 1 of skeleton polyline 0"),
            std::string::npos);
  s = square_scene();
  s.quad_V(3, 0) = nan;
  EXPECT_NE(test::input_error_message([&] { html_scene_json(s, {}); }).find("quad-mesh vertex 3"), std::string::npos);
  s = square_scene();
  s.cross_field(1, 1) = nan;
  EXPECT_NE(test::input_error_message([&] { html_scene_json(s, {}); }).find("cross-field face 1"), std::string::npos);
}

TEST(HtmlSceneJson, BadShapesAndIndicesAreRefused) {
  Scene s = square_scene();
  s.F(1, 2) = 4;
  EXPECT_NE(test::input_error_message([&] { html_scene_json(s, {}); }).find("surface face 1 uses vertex 4"),
            std::string::npos);
  s = square_scene();
  s.quad_Q(0, 3) = -1;
  EXPECT_NE(test::input_error_message([&] { html_scene_json(s, {}); }).find("quad 0 uses vertex -1"), std::string::npos);
  s = square_scene();
  s.uv.conservativeResize(5, 2);
  EXPECT_NE(test::input_error_message([&] { html_scene_json(s, {}); }).find("face corner (6)"), std::string::npos);
  s = square_scene();
  s.cross_field.conservativeResize(1, 3);
  EXPECT_NE(test::input_error_message([&] { html_scene_json(s, {}); }).find("one per face (2)"), std::string::npos);
  s = square_scene();
  s.skeleton[0] = Eigen::MatrixXd::Zero(2, 2);
  EXPECT_NE(test::input_error_message([&] { html_scene_json(s, {}); }).find("needs 3 values"), std::string::npos);
  s = square_scene();
  s.checker_size = 0;
  EXPECT_NE(test::input_error_message([&] { html_scene_json(s, {}); }).find("checker_size"), std::string::npos);
  EXPECT_NE(test::input_error_message([&] { html_scene_json(Scene{}, {}); }).find("no surface"), std::string::npos);
}

}  // namespace
}  // namespace rq
