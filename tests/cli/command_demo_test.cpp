// End-to-end `ricciquad demo --out DIR`: the default domain's files, from any working directory.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_fixtures.h"

namespace rq::test {
namespace {

namespace fs = std::filesystem;

TEST(CommandDemo, WritesSpecMeshFlatMeshQuadMeshSkeletonAndReport) {
  const std::string dir = temp_dir() + "/nested/demo";   // created by the demo
  const CliResult r = run_cli({"demo", "--out", dir});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"rect-holes-4.json", "rect-holes-4.obj", "rect-holes-4.flat.obj", "rect-holes-4.quad.obj",
                           "rect-holes-4.skeleton.obj", "rect-holes-4.report.json", "rect-holes-4.svg",
                           "rect-holes-4.png", "rect-holes-4.html"})
    EXPECT_TRUE(fs::is_regular_file(dir + "/" + name)) << name;
  EXPECT_TRUE(mentions(r.out, "euler characteristic -1")) << r.out;
  EXPECT_TRUE(mentions(r.out, "boundary loops 3")) << r.out;

  // The mesh is the paper's size, and the written spec reproduces it.
  const CliResult info = run_cli({"info", dir + "/rect-holes-4.obj", "--json"});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const int vertices = nlohmann::json::parse(info.out)["vertices"].get<int>();
  EXPECT_GT(vertices, 9000);
  EXPECT_LT(vertices, 12000);

  const nlohmann::json report = nlohmann::json::parse(read_text(dir + "/rect-holes-4.report.json"));
  EXPECT_EQ(report["cones"].size(), 4u);
  EXPECT_TRUE(report["gauss_bonnet"]["ok"].get<bool>());
  EXPECT_FALSE(mentions(read_text(dir + "/rect-holes-4.flat.obj"), "nan"));
  const std::string quads = read_text(dir + "/rect-holes-4.quad.obj");
  EXPECT_FALSE(mentions(quads, "nan"));
  const int faces = count_lines_starting(quads, "f ");
  EXPECT_EQ(faces, report["quad_mesh"]["faces"].get<int>());
  EXPECT_TRUE(mentions(r.out, std::to_string(faces) + " quads")) << r.out;
  EXPECT_EQ(report["quad_mesh"]["singularities"]["5"].get<int>(), 4);
  EXPECT_EQ(report["quad_mesh"]["inverted"].get<int>(), 0);
  EXPECT_TRUE(mentions(r.out, "drew " + dir + "/rect-holes-4.svg")) << r.out;
  EXPECT_TRUE(mentions(read_text(dir + "/rect-holes-4.svg"), "<svg"));
  EXPECT_TRUE(mentions(read_text(dir + "/rect-holes-4.html"), "id=\"scene\""));
}

TEST(CommandDemo, DefaultFolderIsInTheWorkingDirectory) {
  const std::string cwd = temp_dir();
  const std::string cmd = "cd '" + cwd + "' && '" + std::string(RQ_CLI) + "' demo --quiet >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_TRUE(fs::is_regular_file(cwd + "/ricciquad-demo/rect-holes-4.obj"));
  EXPECT_TRUE(fs::is_regular_file(cwd + "/ricciquad-demo/rect-holes-4.report.json"));
}

TEST(CommandDemo, UnwritableFolderIsBadInput) {
  const std::string dir = temp_dir();
  write_text(dir + "/file", "not a folder");
  const CliResult r = run_cli({"demo", "--out", dir + "/file/demo"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_TRUE(mentions(r.err, "--out")) << r.err;
}

}  // namespace
}  // namespace rq::test
