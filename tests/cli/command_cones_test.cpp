// End-to-end tests of `ricciquad cones` and of automatic cones in `quad`.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_fixtures.h"
#include "test_support.h"

namespace rq {
namespace {

TEST(CommandCones, WritesASpecThatQuadAcceptsAndReproduces) {
  const std::string dir = test::temp_dir();
  const std::string spec = dir + "/spot.cones.json", report = dir + "/spot.report.json";
  const test::CliResult r = test::run_cli({"cones", test::shared_mesh("spot.obj"), "-o", spec, "--faces", "2000",
                                           "--report", report, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json cones = nlohmann::json::parse(test::read_text(spec));
  ASSERT_TRUE(cones.contains("cones"));
  int units = 0;
  for (const auto& c : cones["cones"]) {
    ASSERT_TRUE(c.contains("vertex"));
    units += 4 - c["valence"].get<int>();
  }
  EXPECT_EQ(units, 8);   // spot is a sphere: 4χ quarter turns
  const nlohmann::json rep = nlohmann::json::parse(test::read_text(report));
  EXPECT_EQ(rep["cones_source"], "auto");
  EXPECT_EQ(rep["interior_cones"].get<std::size_t>(), cones["cones"].size());

  // Passed back with --cones the spec is used as given: the quad report lists the same cones.
  const std::string quad_report = dir + "/spot.quad.json";
  const test::CliResult q = test::run_cli({"flatten", test::shared_mesh("spot.obj"), "--cones", spec, "-o",
                                           dir + "/spot.flat.obj", "--report", quad_report, "--quiet"});
  ASSERT_EQ(q.exit_code, 0) << q.err;
  const nlohmann::json flat = nlohmann::json::parse(test::read_text(quad_report));
  EXPECT_EQ(flat["cones_source"], spec);
  EXPECT_EQ(flat["cones"].size(), cones["cones"].size());
}

TEST(CommandCones, QuadWithoutConeFileUsesAutomaticConesExactly) {
  const std::string dir = test::temp_dir();
  const std::string report = dir + "/torus.json";
  const test::CliResult r = test::run_cli({"quad", test::shared_mesh("torus.obj"), "-o", dir + "/torus.obj",
                                           "--faces", "3000", "--report", report, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json rep = nlohmann::json::parse(test::read_text(report));
  EXPECT_EQ(rep["cones_source"], "auto");
  EXPECT_EQ(rep["seamless"]["holonomy_source"], "field");
  // The quad mesh's singular vertices are the automatic cones, valence for valence.
  std::map<std::string, int> expected;
  for (const auto& c : rep["cones"]) expected[std::to_string(c["valence"].get<int>())] += 1;
  std::map<std::string, int> got;
  for (const auto& [valence, count] : rep["quad_mesh"]["singularities"].items()) got[valence] = count.get<int>();
  EXPECT_EQ(got, expected);
}

TEST(CommandCones, ASquareDomainWithoutConesGetsItsCorners) {
  const std::string dir = test::temp_dir();
  const std::string domain = test::put_file(dir, "square.json", R"({"outer": {"polygon": [[0,0],[1,0],[1,1],[0,1]]}, "mesh_size": 0.08})");
  const std::string spec = dir + "/square.cones.json";
  const test::CliResult r = test::run_cli({"cones", domain, "-o", spec, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json cones = nlohmann::json::parse(test::read_text(spec));
  EXPECT_TRUE(cones["cones"].empty());
  ASSERT_EQ(cones["corners"].size(), 4u);
  for (const auto& c : cones["corners"]) {
    EXPECT_EQ(c["valence"], 1);
    EXPECT_TRUE(c.contains("position"));   // a domain is re-triangulated: positions, not indices
  }
}

TEST(CommandCones, BadInputsFailCleanlyWithoutOutput) {
  const std::string dir = test::temp_dir();
  const std::string out = dir + "/c.json";
  const test::CliResult missing = test::run_cli({"cones", dir + "/nothing.obj", "-o", out});
  EXPECT_EQ(missing.exit_code, 3);
  EXPECT_TRUE(test::mentions(missing.err, "ricciquad cones: error:")) << missing.err;
  const test::CliResult both = test::run_cli({"cones", test::shared_mesh("spot.obj"), "-o", out, "--faces", "10", "--size", "0.1"});
  EXPECT_EQ(both.exit_code, 2);
  const test::CliResult zero = test::run_cli({"cones", test::shared_mesh("spot.obj"), "-o", out, "--faces", "0"});
  EXPECT_EQ(zero.exit_code, 2);
  const test::CliResult align = test::run_cli({"cones", test::shared_mesh("spot.obj"), "-o", out, "--align", "sideways"});
  EXPECT_EQ(align.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace rq
