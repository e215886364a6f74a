// End-to-end `ricciquad quad`: quad mesh, skeleton and report on a small domain; bad options and inputs.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_fixtures.h"

namespace rq::test {
namespace {

namespace fs = std::filesystem;

// Square with two interior cones (valence 5 and 3) and its four corners (valence 1): Gauss–Bonnet holds.
const char* kDomain = R"({"outer": {"polygon": [[0,0],[2,0],[2,2],[0,2]]}, "mesh_size": 0.15,
  "cones": [{"position": [0.6, 1.0], "valence": 5}, {"position": [1.4, 1.0], "valence": 3}]})";

TEST(CommandQuad, DomainSpecGivesQuadMeshSkeletonAndReport) {
  const std::string dir = temp_dir();
  const std::string spec = put_file(dir, "square.json", kDomain);
  const CliResult r = run_cli({"quad", spec, "-o", dir + "/quad.obj", "--faces", "200", "--report",
                               dir + "/report.json", "--skeleton", dir + "/skeleton.obj"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* stage : {"conformal", "skeleton", "quantize", "extract", "metrics"})
    EXPECT_TRUE(mentions(r.err, std::string("ricciquad quad: ") + stage)) << "progress expected on stderr: " << r.err;

  const std::string obj = read_text(dir + "/quad.obj");
  const std::string skeleton = read_text(dir + "/skeleton.obj");
  const std::string text = read_text(dir + "/report.json");
  for (const std::string* s : {&obj, &skeleton, &text, &r.out}) EXPECT_FALSE(mentions(*s, "nan"));
  EXPECT_FALSE(mentions(text, "null"));
  const nlohmann::json report = nlohmann::json::parse(text);
  for (const char* key : {"input", "cones", "gauss_bonnet", "conformal", "holonomy", "skeleton", "quantization",
                          "quad_mesh", "hausdorff", "seconds"})
    EXPECT_TRUE(report.contains(key)) << key;
  for (const char* key : {"patches", "arcs", "t_junctions", "critical_arcs", "prongs"})
    EXPECT_TRUE(report["skeleton"].contains(key)) << key;
  for (const char* key : {"target_size", "objective", "max_relative_error", "proven_optimal", "seconds"})
    EXPECT_TRUE(report["quantization"].contains(key)) << key;
  for (const char* key : {"vertices", "faces", "singularities", "min_scaled_jacobian", "mean_scaled_jacobian",
                          "inverted", "angle_deviation", "edge_ratio", "valence_interior", "valence_boundary"})
    EXPECT_TRUE(report["quad_mesh"].contains(key)) << key;
  for (const char* key : {"one_sided_to_input", "one_sided_from_input", "symmetric", "percent_of_diagonal"})
    EXPECT_TRUE(report["hausdorff"].contains(key)) << key;
  for (const char* key : {"skeleton", "quantize", "extract", "metrics", "total"})
    EXPECT_TRUE(report["seconds"].contains(key)) << key;

  // The written quads, counted from the file: every face a quad, as many as the report says.
  const int faces = count_lines_starting(obj, "f ");
  EXPECT_EQ(faces, report["quad_mesh"]["faces"].get<int>());
  std::istringstream in(obj);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("f ", 0) == 0) {
      std::istringstream fields(line.substr(2));
      int corners = 0;
      for (std::string c; fields >> c;) ++corners;
      EXPECT_EQ(corners, 4) << line;
    }
  EXPECT_EQ(report["quad_mesh"]["inverted"].get<int>(), 0);
  EXPECT_EQ(report["quad_mesh"]["singularities"]["5"].get<int>(), 1);
  EXPECT_EQ(report["quad_mesh"]["singularities"]["3"].get<int>(), 1);
  EXPECT_EQ(count_lines_starting(skeleton, "l "), report["skeleton"]["arcs"].get<int>());
  EXPECT_GT(count_lines_starting(skeleton, "v "), 0);
}

TEST(CommandQuad, SizeAndFacesTogetherIsAUsageError) {
  const std::string dir = temp_dir();
  const std::string spec = put_file(dir, "square.json", kDomain);
  const CliResult r = run_cli({"quad", spec, "-o", dir + "/quad.obj", "--size", "0.1", "--faces", "100"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(mentions(r.err, "--faces")) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/quad.obj"));
}

TEST(CommandQuad, NonPositiveSizeOrFacesIsRefusedWithAMessage) {
  const std::string dir = temp_dir();
  const std::string spec = put_file(dir, "square.json", kDomain);
  for (const std::vector<std::string>& option : {std::vector<std::string>{"--size", "-0.1"},
                                                 std::vector<std::string>{"--size", "0"},
                                                 std::vector<std::string>{"--faces", "-5"}}) {
    std::vector<std::string> args = {"quad", spec, "-o", dir + "/quad.obj"};
    args.insert(args.end(), option.begin(), option.end());
    const CliResult r = run_cli(args);
    EXPECT_TRUE(r.exit_code == 2 || r.exit_code == 3) << option[0] << " " << option[1] << ": " << r.err;
    EXPECT_TRUE(mentions(r.err, option[0].substr(2))) << r.err;
    EXPECT_FALSE(fs::exists(dir + "/quad.obj"));
  }
}

TEST(CommandQuad, ASizeGivingTooManyQuadsIsRefusedBeforeExtraction) {
  const std::string dir = temp_dir();
  const std::string spec = put_file(dir, "square.json", kDomain);
  const CliResult r = run_cli({"quad", spec, "-o", dir + "/quad.obj", "--size", "1e-5", "-q"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_TRUE(mentions(r.err, "more than 20000000")) << r.err;
  EXPECT_TRUE(mentions(r.err, "larger --size")) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/quad.obj"));
}

TEST(CommandQuad, MissingInputFileIsABadInputAndLeavesNoFile) {
  const std::string dir = temp_dir();
  const CliResult r = run_cli({"quad", dir + "/missing.obj", "-o", dir + "/quad.obj", "--report", dir + "/r.json"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_TRUE(mentions(r.err, "missing.obj")) << r.err;
  EXPECT_TRUE(folder_is_empty(dir));
}

TEST(CommandQuad, ConeSpecThatBreaksGaussBonnetIsABadInputAndLeavesNoFile) {
  const std::string dir = temp_dir();
  const std::string spec = put_file(dir, "square.json", R"({"outer": {"polygon": [[0,0],[2,0],[2,2],[0,2]]},
    "mesh_size": 0.25, "cones": [{"position": [1.0, 1.0], "valence": 5}]})");
  const CliResult r = run_cli({"quad", spec, "-o", dir + "/quad.obj"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_FALSE(mentions(r.err, "nan"));
  EXPECT_FALSE(fs::exists(dir + "/quad.obj"));
}

}  // namespace
}  // namespace rq::test
