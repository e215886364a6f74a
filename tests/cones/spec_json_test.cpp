// JSON helpers of the spec parsers: numbers, points, key checks, formatting.
#include "../../src/cones/spec_json.h"

#include <gtest/gtest.h>

#include "ricciquad/core/error.h"
#include "test_support.h"

namespace rq {
namespace {

TEST(SpecJson, PointsAcceptTwoOrThreeFiniteCoordinates) {
  EXPECT_EQ(spec_json::point(nlohmann::json::parse("[1, 2]"), "p"), Eigen::Vector3d(1, 2, 0));
  EXPECT_EQ(spec_json::point(nlohmann::json::parse("[1, 2, -3.5]"), "p"), Eigen::Vector3d(1, 2, -3.5));
  EXPECT_THROW(spec_json::point(nlohmann::json::parse("[1]"), "p"), InputError);
  EXPECT_THROW(spec_json::point(nlohmann::json::parse("{\"x\": 1}"), "p"), InputError);
  EXPECT_THROW(spec_json::number(nlohmann::json::parse("null"), "n"), InputError);
  EXPECT_DOUBLE_EQ(spec_json::number(nlohmann::json::parse("1e-3"), "n"), 1e-3);
}

TEST(SpecJson, UnknownKeyNamesContextAndAllowedKeys) {
  try {
    spec_json::require_known_keys(nlohmann::json::parse(R"({"a": 1, "b": 2})"), "spec x", {"a", "c"});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "spec x: unknown key \"b\" (allowed: \"a\", \"c\")");
  }
  EXPECT_NO_THROW(spec_json::require_known_keys(nlohmann::json::parse(R"({"c": 1})"), "s", {"a", "c"}));
}

TEST(SpecJson, SyntaxErrorsCountLinesFromOne) {
  try {
    spec_json::parse_text("{\"a\": 1,\n\"b\" 2}", "f.json");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("f.json: JSON syntax error at line 2, column 5"), std::string::npos)
        << e.what();
  }
}

TEST(SpecJson, NumbersBeyondTheDoubleRangeAreInputErrors) {
  const std::string message =
      test::input_error_message([] { spec_json::parse_text("{\"a\": [1,\n 1e309]}", "f.json"); });
  EXPECT_NE(message.find("f.json: JSON number out of range: number overflow parsing '1e309'"), std::string::npos)
      << message;
}

TEST(SpecJson, FormatsNumbersShortly) {
  EXPECT_EQ(spec_json::format(0.1 + 0.2), "0.3");
  EXPECT_EQ(spec_json::format(Eigen::Vector3d(1, -2.5, 0)), "(1, -2.5, 0)");
}

}  // namespace
}  // namespace rq
