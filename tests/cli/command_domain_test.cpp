// End-to-end `ricciquad domain`: triangulating a spec into any writable mesh format.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_fixtures.h"

namespace rq::test {
namespace {

const char* kAnnulus = R"({"outer": {"polygon": [[0,0],[2,0],[2,1],[0,1]]},
  "holes": [{"circle": {"center": [1, 0.5], "radius": 0.25}}], "mesh_size": 0.1})";

TEST(CommandDomain, WritesTheMeshAndPrintsItsCounts) {
  const std::string dir = temp_dir();
  const std::string spec = put_file(dir, "annulus.json", kAnnulus);
  for (const char* ext : {"obj", "off", "ply"}) {
    const std::string out = dir + "/annulus." + ext;
    const CliResult r = run_cli({"domain", spec, "-o", out});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(mentions(r.out, "vertices")) << r.out;
    EXPECT_TRUE(mentions(r.err, "ricciquad domain:")) << "progress expected: " << r.err;
    // The written mesh is valid, an annulus, with the printed counts.
    const CliResult info = run_cli({"info", out, "--json"});
    ASSERT_EQ(info.exit_code, 0) << info.err;
    const nlohmann::json j = nlohmann::json::parse(info.out);
    EXPECT_EQ(j["euler"].get<int>(), 0);
    EXPECT_EQ(j["boundary_loops"].size(), 2u);
    EXPECT_TRUE(mentions(r.out, std::to_string(j["vertices"].get<int>()) + " vertices")) << r.out;
    EXPECT_TRUE(mentions(r.out, std::to_string(j["faces"].get<int>()) + " faces")) << r.out;
  }
}

TEST(CommandDomain, BadSpecIsExit3AndWritesNothing) {
  const std::string dir = temp_dir();
  const std::string spec = put_file(dir, "bad.json", R"({"outer": {"polygon": [[0,0],[1,1],[1,0],[0,1]]}, "mesh_size": 0.1})");
  const CliResult r = run_cli({"domain", spec, "-o", dir + "/out.obj"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_TRUE(mentions(r.err, "intersect")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out.obj"));
}

TEST(CommandDomain, UnwritableOutputIsExit3) {
  const std::string dir = temp_dir();
  const std::string spec = put_file(dir, "annulus.json", kAnnulus);
  const CliResult r = run_cli({"domain", spec, "-o", "/nonexistent/folder/out.obj", "--quiet"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_TRUE(mentions(r.err, "/nonexistent/folder")) << r.err;
}

}  // namespace
}  // namespace rq::test
