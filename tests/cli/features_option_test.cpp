// End-to-end feature curves (docs/cli.md, --features; formats.md, "features"): a box's edges on
// quad edges with its corners the only singularities, the spec's "features" and `cones` writing
// them, and bad values refused with exit 3 and no output file.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_fixtures.h"
#include "ricciquad/io/write_mesh.h"

namespace rq::test {
namespace {

namespace fs = std::filesystem;

/// A box [−1, 1]³ with 4×4 squares per side, written as OBJ in `dir`.
std::string box_file(const std::string& dir) {
  const TriangleArrays box = cube_surface(4, false);
  const std::string path = dir + "/box.obj";
  write_mesh(path, box.V, box.F);
  return path;
}

TEST(FeaturesOption, TheBoxQuadsFollowItsEdgesWithItsEightCornersSingular) {
  const std::string dir = temp_dir();
  const CliResult r = run_cli({"quad", box_file(dir), "--features", "35", "-o", dir + "/q.obj", "--report",
                               dir + "/r.json", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(read_text(dir + "/r.json"));
  EXPECT_EQ(report["features"]["edges"].get<int>(), 48);
  EXPECT_EQ(report["features"]["sectors"].get<int>(), 8 * 3 + 12 * 3 * 2);   // 8 corners of 3, 3 vertices per box edge of 2
  EXPECT_EQ(report["quad_mesh"]["singularities"]["3"].get<int>(), 8);
  EXPECT_EQ(report["quad_mesh"]["inverted"].get<int>(), 0);
  EXPECT_TRUE(mentions(r.out, "features: 48 feature edges")) << r.out;
}

TEST(FeaturesOption, TheSpecListsFeaturesAndConesWritesThemBack) {
  const std::string dir = temp_dir();
  const std::string box = box_file(dir);
  const CliResult cones = run_cli({"cones", box, "--features", "35", "-o", dir + "/c.json", "--quiet"});
  ASSERT_EQ(cones.exit_code, 0) << cones.err;
  const nlohmann::json spec = nlohmann::json::parse(read_text(dir + "/c.json"));
  ASSERT_TRUE(spec.contains("features"));
  EXPECT_EQ(spec["features"].size(), 48u);
  // The written spec reproduces the feature-aligned quads without --features.
  const CliResult q = run_cli({"quad", box, "--cones", dir + "/c.json", "-o", dir + "/q.obj", "--report",
                               dir + "/r.json", "--quiet"});
  ASSERT_EQ(q.exit_code, 0) << q.err;
  EXPECT_EQ(nlohmann::json::parse(read_text(dir + "/r.json"))["features"]["edges"].get<int>(), 48);
}

TEST(FeaturesOption, BadValuesAndFeaturesThatAreNotEdgesAreRefusedWithoutOutput) {
  const std::string dir = temp_dir();
  const std::string box = box_file(dir);
  for (const char* bad : {"bogus", "0", "180", "-3", "nan", "35deg"}) {
    const CliResult r = run_cli({"quad", box, "--features", bad, "-o", dir + "/q.obj", "--quiet"});
    EXPECT_EQ(r.exit_code, 3) << bad << ": " << r.err;
    EXPECT_TRUE(mentions(r.err, "--features")) << r.err;
    EXPECT_FALSE(fs::exists(dir + "/q.obj")) << bad;
  }
  const std::string spec = put_file(dir, "far.json", R"({"cones": [], "features": [[0, 999]]})");
  const CliResult far = run_cli({"flatten", box, "--cones", spec, "-o", dir + "/f.obj", "--quiet"});
  EXPECT_EQ(far.exit_code, 3) << far.err;
  EXPECT_FALSE(fs::exists(dir + "/f.obj"));
  const std::string malformed = put_file(dir, "bad.json", R"({"features": [[1]]})");
  const CliResult m = run_cli({"flatten", box, "--cones", malformed, "-o", dir + "/f.obj", "--quiet"});
  EXPECT_EQ(m.exit_code, 3) << m.err;
  EXPECT_TRUE(mentions(m.err, "features[0]")) << m.err;
}

}  // namespace
}  // namespace rq::test
