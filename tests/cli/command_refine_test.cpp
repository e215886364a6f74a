// End-to-end `ricciquad refine`: Loop subdivision multiplies faces by 4 and keeps the input's vertices first.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>

#include "cli_fixtures.h"

namespace rq::test {
namespace {

nlohmann::json info_json(const std::string& path) {
  const CliResult r = run_cli({"info", path, "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

TEST(CommandRefine, EachRoundMultipliesFacesByFourAndKeepsTopology) {
  const std::string dir = temp_dir();
  const std::string out = dir + "/eight2.off";
  const CliResult r = run_cli({"refine", shared_mesh("eight.off"), "-o", out, "--times", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = info_json(out);
  EXPECT_EQ(j["faces"].get<int>(), 634 * 16);
  EXPECT_EQ(j["vertices"].get<int>(), 315 + 951 + (951 * 2 + 634 * 3));   // V + E, then V' + E'
  EXPECT_EQ(j["euler"].get<int>(), -2);
  EXPECT_TRUE(mentions(r.out, std::to_string(634 * 16) + " faces")) << r.out;
}

TEST(CommandRefine, KeepsBoundariesAndTheInputVertexOrder) {
  const std::string dir = temp_dir();
  const std::string grid = put_file(dir, "grid.obj", grid_obj_text(3, 2));
  const std::string out = dir + "/grid1.obj";
  const CliResult r = run_cli({"refine", grid, "-o", out});   // default: one round
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = info_json(out);
  EXPECT_EQ(j["faces"].get<int>(), 12 * 4);
  EXPECT_EQ(j["vertices"].get<int>(), 12 + 23);
  ASSERT_EQ(j["boundary_loops"].size(), 1u);
  EXPECT_EQ(j["boundary_loops"][0]["edges"].get<int>(), 2 * 10);
  // Corners stay put, and the first 12 vertices are the input's, in order: vertex 0 is the
  // corner (0,0) and vertex 3 the corner (3,0).
  const std::string obj = read_text(out);
  std::istringstream in(obj);
  std::vector<std::array<double, 3>> v;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("v ", 0) == 0) {
      std::istringstream ls(line.substr(2));
      std::array<double, 3> p{};
      ls >> p[0] >> p[1] >> p[2];
      v.push_back(p);
    }
  ASSERT_EQ(v.size(), 35u);
  EXPECT_NEAR(v[0][0], 0, 1e-12);
  EXPECT_NEAR(v[0][1], 0, 1e-12);
  EXPECT_NEAR(v[3][0], 3, 1e-12);
  EXPECT_NEAR(v[3][1], 0, 1e-12);
  EXPECT_NEAR(v[11][0], 3, 1e-12);
  EXPECT_NEAR(v[11][1], 2, 1e-12);
}

TEST(CommandRefine, RefusesAnExplodingOutputWithoutWriting) {
  const std::string dir = temp_dir();
  const CliResult r = run_cli({"refine", shared_mesh("eight.off"), "-o", dir + "/huge.obj", "--times", "12"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_TRUE(mentions(r.err, "--times 8")) << r.err;   // 634·4^8 ≈ 41.5M faces fit, 634·4^9 ≈ 166M do not
  EXPECT_FALSE(std::filesystem::exists(dir + "/huge.obj"));
}

TEST(CommandRefine, TimesMustBePositive) {
  const std::string dir = temp_dir();
  EXPECT_EQ(run_cli({"refine", shared_mesh("eight.off"), "-o", dir + "/x.obj", "--times", "0"}).exit_code, 2);
  EXPECT_EQ(run_cli({"refine", shared_mesh("eight.off"), "-o", dir + "/x.obj", "--times", "two"}).exit_code, 2);
}

}  // namespace
}  // namespace rq::test
