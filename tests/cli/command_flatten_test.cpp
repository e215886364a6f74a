// End-to-end `ricciquad flatten`: outputs on a small domain and a mesh, and every bad cone spec.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_fixtures.h"

namespace rq::test {
namespace {

namespace fs = std::filesystem;

// A 4×4 grid: vertex j·5+i sits at (i, j); 12 is the centre, 6 interior, 0 a corner, 2 on the bottom side.
const std::string kGrid = grid_obj_text(4, 4);

// Square with two interior cones (valence 5 and 3) and its four corners (valence 1): Gauss–Bonnet holds.
const char* kDomain = R"({"outer": {"polygon": [[0,0],[2,0],[2,2],[0,2]]}, "mesh_size": 0.15,
  "cones": [{"position": [0.6, 1.0], "valence": 5}, {"position": [1.4, 1.0], "valence": 3}]})";

TEST(CommandFlatten, DomainSpecGivesUvMeshAndFullReport) {
  const std::string dir = temp_dir();
  const std::string spec = put_file(dir, "square.json", kDomain);
  const CliResult r = run_cli({"flatten", spec, "-o", dir + "/flat.obj", "--report", dir + "/report.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(mentions(r.err, "ricciquad flatten: conformal")) << "progress expected on stderr: " << r.err;

  const std::string obj = read_text(dir + "/flat.obj");
  const std::string text = read_text(dir + "/report.json");
  EXPECT_FALSE(mentions(obj, "nan"));
  EXPECT_FALSE(mentions(text, "nan"));
  EXPECT_FALSE(mentions(text, "null"));
  const nlohmann::json report = nlohmann::json::parse(text);
  for (const char* key : {"input", "cones", "gauss_bonnet", "conformal", "holonomy", "seconds"})
    EXPECT_TRUE(report.contains(key)) << key;
  for (const char* key : {"vertices", "faces", "euler", "genus", "boundary_loops"})
    EXPECT_TRUE(report["input"].contains(key)) << key;
  for (const char* key : {"iterations", "flips", "max_angle_error", "seconds", "residual_history"})
    EXPECT_TRUE(report["conformal"].contains(key)) << key;
  for (const char* key : {"rotation_error_before", "alignment_error_before", "segments", "chains"})
    EXPECT_TRUE(report["holonomy"].contains(key)) << key;
  EXPECT_TRUE(report["seconds"].contains("total"));
  EXPECT_EQ(report["input"]["euler"].get<int>(), 1);
  EXPECT_TRUE(report["gauss_bonnet"]["ok"].get<bool>());
  EXPECT_EQ(report["gauss_bonnet"]["prescribed"].get<int>(), 4);
  EXPECT_LE(report["conformal"]["max_angle_error"].get<double>(), 1e-10);

  // Two interior cones and four corners, each named with vertex, valence, position, boundary.
  const nlohmann::json& cones = report["cones"];
  ASSERT_EQ(cones.size(), 6u);
  int corners = 0;
  for (const auto& c : cones) {
    for (const char* key : {"vertex", "valence", "position", "boundary"}) EXPECT_TRUE(c.contains(key)) << key;
    corners += c["boundary"].get<bool>();
    if (c["boundary"].get<bool>()) { EXPECT_EQ(c["valence"].get<int>(), 1); }
  }
  EXPECT_EQ(corners, 4);

  const int faces = count_lines_starting(obj, "f ");
  EXPECT_EQ(faces, report["output"]["faces"].get<int>());
  EXPECT_EQ(count_lines_starting(obj, "v "), report["output"]["vertices"].get<int>());
  EXPECT_EQ(count_lines_starting(obj, "vt "), 3 * faces);
}

TEST(CommandFlatten, MeshWithoutConesUsesAutoCorners) {
  const std::string dir = temp_dir();
  const std::string mesh = put_file(dir, "grid.obj", kGrid);
  const CliResult r = run_cli({"flatten", mesh, "-o", dir + "/flat.obj", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");   // --quiet: no progress
  EXPECT_EQ(count_lines_starting(read_text(dir + "/flat.obj"), "vt "), 3 * 32);
}

TEST(CommandFlatten, ConeIndicesReferToTheFileEvenWhenValidationDropsVertices) {
  // File vertex 0 is unreferenced (dropped with a warning), so grid vertex k is file vertex k + 1.
  const std::string dir = temp_dir();
  const std::string mesh = put_file(dir, "grid.obj", with_extra_first_vertex(kGrid, "v 9 9 9"));
  const std::string cones = put_file(dir, "cones.json", R"({"cones": [{"vertex": 13, "valence": 5}, {"vertex": 7, "valence": 3}]})");
  const CliResult r = run_cli({"flatten", mesh, "--cones", cones, "-o", dir + "/flat.obj", "--report", dir + "/r.json", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(mentions(r.err, "ricciquad flatten: warning:")) << r.err;   // printed even with --quiet
  EXPECT_TRUE(mentions(r.err, "unreferenced")) << r.err;
  const nlohmann::json report = nlohmann::json::parse(read_text(dir + "/r.json"));
  std::vector<std::vector<double>> interior;
  for (const auto& c : report["cones"])
    if (!c["boundary"].get<bool>()) interior.push_back(c["position"].get<std::vector<double>>());
  ASSERT_EQ(interior.size(), 2u);
  EXPECT_EQ(interior[0], (std::vector<double>{1, 1, 0}));   // sorted by vertex: grid vertices 6 and 12
  EXPECT_EQ(interior[1], (std::vector<double>{2, 2, 0}));
}

/// Runs flatten with `args` (input first) and returns its report.
nlohmann::json flatten_report(std::vector<std::string> args) {
  const std::string dir = temp_dir();
  for (const std::string& extra : {std::string("-o"), dir + "/flat.obj", std::string("--report"), dir + "/r.json",
                                   std::string("--quiet")})
    args.push_back(extra);
  args.insert(args.begin(), "flatten");
  const CliResult r = run_cli(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(read_text(dir + "/r.json")) : nlohmann::json{};
}

// The paper's holonomy observations (docs/design.md §6): symmetric cones on the rectangle with
// two holes give rotations in {k·π/2}; the eight with one cone of valence 12 gives rotations far
// from them (the paper's counter-example).
TEST(CommandFlatten, PapersHolonomyObservations) {
  const nlohmann::json rect = flatten_report({example("rect-holes-1.json"), "--layout", "ricci"});
  ASSERT_FALSE(rect.empty());
  EXPECT_LT(rect["holonomy"]["rotation_error_before"].get<double>(), 1e-9);
  EXPECT_FALSE(rect["holonomy"]["segments"].empty());
  const nlohmann::json eight = flatten_report({example("eight.obj"), "--cones", example("eight-1.cones.json"), "--layout", "ricci"});
  ASSERT_FALSE(eight.empty());
  EXPECT_GT(eight["holonomy"]["rotation_error_before"].get<double>(), 0.5);   // at most π/4 ≈ 0.785
  EXPECT_LE(eight["conformal"]["max_angle_error"].get<double>(), 1e-10);
}

TEST(CommandFlatten, UnknownLayoutIsAUsageError) {
  const std::string dir = temp_dir();
  const std::string mesh = put_file(dir, "grid.obj", kGrid);
  const CliResult r = run_cli({"flatten", mesh, "-o", dir + "/flat.obj", "--layout", "harmonic"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(mentions(r.err, "harmonic")) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/flat.obj"));
}

TEST(CommandFlatten, DomainSpecRefusesASecondConeFile) {
  const std::string dir = temp_dir();
  const std::string spec = put_file(dir, "square.json", kDomain);
  const std::string cones = put_file(dir, "cones.json", R"({"cones": []})");
  const CliResult r = run_cli({"flatten", spec, "--cones", cones, "-o", dir + "/flat.obj"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_TRUE(mentions(r.err, "--cones")) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/flat.obj"));
}

TEST(CommandFlatten, InvalidMeshIsRefusedWithoutOutput) {
  const std::string dir = temp_dir();
  const std::string mesh = put_file(dir, "two.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 0 0\nv 6 0 0\nv 5 1 0\nf 1 2 3\nf 4 5 6\n");
  const CliResult r = run_cli({"flatten", mesh, "-o", dir + "/flat.obj", "--report", dir + "/r.json"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_TRUE(mentions(r.err, "component")) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/flat.obj"));
  EXPECT_FALSE(fs::exists(dir + "/r.json"));
}

struct BadCones {
  const char* name;
  const char* json;
  std::vector<std::string> words;   // the message must mention each
};

class CommandFlattenBadCones : public ::testing::TestWithParam<BadCones> {};

TEST_P(CommandFlattenBadCones, ExitsThreeSaysWhyAndWritesNothing) {
  const BadCones& bad = GetParam();
  const std::string dir = temp_dir();
  const std::string mesh = put_file(dir, "grid.obj", kGrid);
  const std::string cones = put_file(dir, "cones.json", bad.json);
  fs::create_directories(dir + "/out");
  const CliResult r = run_cli({"flatten", mesh, "--cones", cones, "-o", dir + "/out/flat.obj", "--report",
                               dir + "/out/report.json"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(count_lines_starting(r.err, "ricciquad flatten: error: "), 1) << r.err;
  for (const std::string& w : bad.words) EXPECT_TRUE(mentions(r.err, w)) << "'" << w << "' not in: " << r.err;
  EXPECT_TRUE(folder_is_empty(dir + "/out")) << "a failed run must leave no output";
}

INSTANTIATE_TEST_SUITE_P(
    ConeSpecs, CommandFlattenBadCones,
    ::testing::Values(
        BadCones{"UnknownKey", R"({"cones": [{"vertex": 12, "valance": 5}]})", {"valance"}},
        BadCones{"ValenceZero", R"({"cones": [{"vertex": 12, "valence": 0}]})", {"valence"}},
        BadCones{"VertexOutOfRange", R"({"cones": [{"vertex": 999, "valence": 5}]})", {"999"}},
        BadCones{"PositionFarFromSurface", R"({"cones": [{"position": [40, 40, 3], "valence": 5}]})", {"position"}},
        BadCones{"TwoConesOneVertex", R"({"cones": [{"vertex": 12, "valence": 5}, {"vertex": 12, "valence": 3}]})",
                 {"12"}},
        BadCones{"InteriorConeOnBoundary", R"({"cones": [{"vertex": 2, "valence": 3}, {"vertex": 12, "valence": 5}]})",
                 {"boundary", "2"}},
        BadCones{"GaussBonnetViolated", R"({"cones": [{"vertex": 12, "valence": 5}], "corners": "auto"})",
                 {"gauss", "curvature 3", "4χ = 4"}},
        BadCones{"CornerOnInteriorVertex", R"({"corners": [{"vertex": 12, "valence": 1}]})", {"12", "interior"}},
        BadCones{"NotJson", R"({"cones": [)", {"cones.json"}}),
    [](const ::testing::TestParamInfo<BadCones>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace rq::test
