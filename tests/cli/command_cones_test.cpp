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

/// A regular hexagon (120° corners) and a trapezoid (60° and 120° corners): corner valences
/// come from rounding the turning, interior cones make up the balance, and the quads are valid.
TEST(CommandCones, PolygonsWithCornersFarFromRightAnglesGiveValidQuads) {
  const std::string dir = test::temp_dir();
  const std::string hexagon = R"({"outer": {"polygon": [[1,0],[0.5,0.8660254],[-0.5,0.8660254],[-1,0],[-0.5,-0.8660254],[0.5,-0.8660254]]}, "mesh_size": 0.05})";
  const std::string trapezoid = R"({"outer": {"polygon": [[0,0],[2,0],[1.5,0.8660254],[0.5,0.8660254]]}, "mesh_size": 0.04})";
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"hexagon", hexagon}, {"trapezoid", trapezoid}}) {
    const std::string domain = test::put_file(dir, name + ".json", text);
    const std::string report = dir + "/" + name + ".report.json";
    const test::CliResult r = test::run_cli({"quad", domain, "-o", dir + "/" + name + ".obj", "--faces", "1500",
                                             "--report", report, "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    const nlohmann::json rep = nlohmann::json::parse(test::read_text(report));
    int corners = 0, units = 0;
    for (const auto& c : rep["cones"]) {
      const int k = c["valence"].get<int>();
      if (c["boundary"].get<bool>()) {
        EXPECT_EQ(k, 1) << name;   // 120° and 60° both round to one quarter turn
        ++corners;
        units += 2 - k;
      } else {
        units += 4 - k;
      }
    }
    EXPECT_EQ(corners, name == "hexagon" ? 6 : 4);
    EXPECT_EQ(units, 4) << name;   // a disk: 4χ quarter turns
    EXPECT_EQ(rep["quad_mesh"]["inverted"], 0) << name;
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
