// JSON pieces shared by info and the report (src/pipeline/json_support.cpp).
#include "../../src/pipeline/json_support.h"

#include <gtest/gtest.h>

#include <limits>

#include "ricciquad/core/error.h"

namespace rq {
namespace {

TEST(JsonSupport, TopologyHasTheStableKeys) {
  Topology t;
  t.vertices = 10;
  t.edges = 20;
  t.faces = 9;
  t.euler = -1;
  t.genus = 0;
  t.components = 1;
  t.boundary_loop_sizes = {8, 5, 5};
  t.boundary_loop_lengths = {12.0, 2.5, 2.5};
  const nlohmann::json j = topology_json(t);
  EXPECT_EQ(j["vertices"], 10);
  EXPECT_EQ(j["faces"], 9);
  EXPECT_EQ(j["edges"], 20);
  EXPECT_EQ(j["euler"], -1);
  EXPECT_EQ(j["genus"], 0);
  EXPECT_EQ(j["components"], 1);
  ASSERT_EQ(j["boundary_loops"].size(), 3u);
  EXPECT_EQ(j["boundary_loops"][0]["edges"], 8);
  EXPECT_DOUBLE_EQ(j["boundary_loops"][1]["length"].get<double>(), 2.5);
}

TEST(JsonSupport, FiniteValuesPass) {
  EXPECT_NO_THROW(require_finite_json({{"a", 1.5}, {"b", {1, 2, 3}}, {"c", "text"}}, "report"));
}

TEST(JsonSupport, NonFiniteValueIsANumericalErrorNamingItsKey) {
  const nlohmann::json j = {{"conformal", {{"residual_history", {1.0, std::numeric_limits<double>::quiet_NaN()}}}}};
  try {
    require_finite_json(j, "report");
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("report.conformal.residual_history[1]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(require_finite_json({{"x", std::numeric_limits<double>::infinity()}}, "info"), NumericalError);
}

}  // namespace
}  // namespace rq
