// The flatten report's keys and its refusal of non-finite values (src/pipeline/report.cpp).
#include "ricciquad/pipeline/report.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>

#include "ricciquad/core/error.h"

namespace rq {
namespace {

/// A hand-made result: one triangle, one corner cone, one cut segment, one chain.
FlattenResult tiny_result() {
  FlattenResult r;
  r.V = Eigen::MatrixXd::Identity(3, 3);
  r.F = Eigen::MatrixXi(1, 3);
  r.F << 0, 1, 2;
  r.uv = Eigen::MatrixXd::Zero(3, 2);
  r.layout = "ricci";
  r.input.vertices = 3;
  r.input.faces = 1;
  r.input.edges = 3;
  r.input.euler = 1;
  r.input.components = 1;
  r.input.boundary_loop_sizes = {3};
  r.input.boundary_loop_lengths = {3 * std::sqrt(2.0)};
  r.cones.cones.push_back(Cone{1, 1, true, Eigen::Vector3d::Zero()});
  r.gauss_bonnet.prescribed = r.gauss_bonnet.required = 4;
  r.metric.iterations = 3;
  r.metric.residual_history = {0.5, 1e-3, 1e-11};
  r.metric.max_angle_error = 1e-11;
  r.flow_tolerance = 1e-10;
  r.holonomy.segments.resize(1);
  r.holonomy.segments[0].halfedges.resize(2);
  r.holonomy.segments[0].rotation = M_PI / 2;
  r.holonomy.chains.resize(1);
  r.holonomy.chains[0].halfedges.resize(3);
  r.seconds = {{"load", 0.1}, {"conformal", 0.2}};
  r.total_seconds = 0.3;
  return r;
}

TEST(Report, HasTheStableKeysWithTheResultsValues) {
  const nlohmann::json j = nlohmann::json::parse(flatten_report_json(tiny_result()));
  EXPECT_EQ(j["input"]["euler"], 1);
  EXPECT_EQ(j["input"]["boundary_loops"][0]["edges"], 3);
  ASSERT_EQ(j["cones"].size(), 1u);
  EXPECT_EQ(j["cones"][0]["vertex"], 1);
  EXPECT_EQ(j["cones"][0]["valence"], 1);
  EXPECT_EQ(j["cones"][0]["boundary"], true);
  EXPECT_EQ(j["cones"][0]["position"], nlohmann::json({0.0, 1.0, 0.0}));   // the vertex's own position
  EXPECT_EQ(j["gauss_bonnet"]["ok"], true);
  EXPECT_EQ(j["conformal"]["iterations"], 3);
  EXPECT_EQ(j["conformal"]["residual_history"].size(), 3u);
  EXPECT_DOUBLE_EQ(j["conformal"]["tolerance"].get<double>(), 1e-10);
  EXPECT_DOUBLE_EQ(j["holonomy"]["segments"][0]["rotation"].get<double>(), M_PI / 2);
  EXPECT_EQ(j["holonomy"]["segments"][0]["edges"], 2);
  EXPECT_EQ(j["holonomy"]["chains"][0]["edges"], 3);
  EXPECT_TRUE(j["holonomy"].contains("rotation_error_before"));
  EXPECT_TRUE(j["holonomy"].contains("alignment_error_before"));
  EXPECT_DOUBLE_EQ(j["seconds"]["conformal"].get<double>(), 0.2);
  EXPECT_DOUBLE_EQ(j["seconds"]["total"].get<double>(), 0.3);
  EXPECT_EQ(j["layout"], "ricci");
}

TEST(Report, RefusesNonFiniteValues) {
  FlattenResult r = tiny_result();
  r.holonomy.chains[0].alignment_error = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(flatten_report_json(r), NumericalError);
}

TEST(Report, SummaryTextStatesConvergence) {
  const std::string text = flatten_summary_text(tiny_result());
  EXPECT_NE(text.find("3 Newton iterations"), std::string::npos) << text;
  EXPECT_NE(text.find("1 cut segments"), std::string::npos) << text;
}

}  // namespace
}  // namespace rq
