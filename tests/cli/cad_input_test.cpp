// End-to-end CAD input (docs/cli.md, "CAD input"): `info` on the example's STEP and .geo, `quad`
// of the STEP to a .msh with one physical surface per CAD surface and one physical curve per CAD
// curve (read back through the Gmsh API), the size options reaching the triangulation, and bad CAD files refused with exit 3 and
// no output file.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

#include "cli_fixtures.h"
#include "element_files.h"

namespace rq::test {
namespace {

namespace fs = std::filesystem;

TEST(CadInput, InfoCountsTheBracketsSurfacesAndCurvesOnCleanJson) {
  for (const char* name : {"bracket.step", "bracket.geo", "bracket.igs"}) {
    const CliResult r = run_cli({"info", example(name), "--json", "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);   // nothing but the JSON on stdout
    EXPECT_EQ(j.at("cad_surfaces").get<int>(), 21) << name;
    EXPECT_GE(j.at("cad_curves").get<int>(), 40) << name;
    EXPECT_LE(j.at("cad_curves").get<int>(), 51) << name;   // IGES faces sewn: no curve twice
    EXPECT_EQ(j.at("genus").get<int>(), 4) << name;
    EXPECT_EQ(j.at("boundary_loops").size(), 0u) << name;
    EXPECT_TRUE(j.at("valid").get<bool>()) << name;
    EXPECT_NEAR(j.at("faces").get<double>(), 20000, 5000) << name;   // the default size
  }
  const CliResult text = run_cli({"info", example("bracket.step"), "--quiet"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_TRUE(mentions(text.out, "CAD surfaces 21")) << text.out;
}


TEST(CadInput, QuadOfTheBracketStepGivesAPhysicalSurfacePerCadSurface) {
  const std::string dir = temp_dir();
  const std::string part = dir + "/part.msh";
  const CliResult r = run_cli({"quad", example("bracket.step"), "-o", part, "--report", dir + "/report.json", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(read_text(dir + "/report.json"));
  const int quads = report["quad_mesh"]["faces"].get<int>();
  EXPECT_GT(quads, 1000);
  EXPECT_EQ(report["quad_mesh"]["inverted"].get<int>(), 0);
  const ElementFile file = read_msh(part);
  EXPECT_EQ(file.face_types, std::set<std::string>{"3"});   // quads only
  const auto& groups = file.surface_elements;
  ASSERT_EQ(groups.count("surface"), 1u);
  EXPECT_EQ(static_cast<int>(groups.at("surface").size()), quads);
  // Every CAD surface of the bracket gets quads, and the CAD groups partition the quads.
  std::set<std::size_t> all;
  std::size_t total = 0;
  int cad_groups = 0;
  for (const auto& [name, elements] : groups) {
    if (name == "surface") continue;
    EXPECT_EQ(name.rfind("cad_surface_", 0), 0u) << name;
    EXPECT_FALSE(elements.empty()) << name;
    ++cad_groups;
    total += elements.size();
    all.insert(elements.begin(), elements.end());
  }
  EXPECT_EQ(cad_groups, 21);
  EXPECT_EQ(total, static_cast<std::size_t>(quads));
  EXPECT_EQ(all, groups.at("surface"));
  // The CAD curves between two surfaces are physical curves of quad edges: the quads follow them.
  int cad_curves = 0;
  for (const auto& [name, edges] : file.edges) {
    if (name.rfind("cad_curve_", 0) != 0) continue;
    ++cad_curves;
    EXPECT_FALSE(edges.empty()) << name;
  }
  EXPECT_GE(cad_curves, 30);
  EXPECT_LE(cad_curves, 51);
}

TEST(CadInput, TheSizeOptionsReachTheTriangulationAndATinySizeIsRefused) {
  const std::string dir = temp_dir();
  const CliResult r = run_cli({"cones", example("bracket.geo"), "-o", dir + "/cones.json", "--size", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(mentions(r.err, "at size 0.5")) << r.err;   // the triangle edge is half the quad edge
  const CliResult tiny = run_cli({"quad", example("bracket.step"), "-o", dir + "/part.msh", "--size", "0.001"});
  EXPECT_EQ(tiny.exit_code, 3) << tiny.err;
  EXPECT_TRUE(mentions(tiny.err, "more than 2000000")) << tiny.err;
  EXPECT_FALSE(fs::exists(dir + "/part.msh"));
}

TEST(CadInput, BadCadFilesExitThreeNamingTheFileAndWriteNothing) {
  const std::string step = read_text(example("bracket.step"));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"cut.step", step.substr(0, step.size() / 3)},
      {"text.stp", "solid cube\nendsolid\n"},
      {"text.igs", "not an IGES file\n"},
      {"empty.geo", "// no entities\n"},
      {"wire.geo", "Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Line(1) = {1, 2};\n"},
      {"bowtie.geo", "Point(1) = {0, 0, 0}; Point(2) = {1, 1, 0}; Point(3) = {1, 0, 0}; Point(4) = {0, 1, 0};\n"
                     "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
                     "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"}};
  for (const auto& [name, text] : cases) {
    const std::string dir = temp_dir();
    const std::string path = put_file(dir, name, text);
    const std::string out = temp_dir();
    for (const char* command : {"info", "quad"}) {
      std::vector<std::string> args{command, path};
      if (std::string(command) == "quad") args.insert(args.end(), {"-o", out + "/part.msh", "--report", out + "/r.json"});
      const CliResult r = run_cli(args);
      EXPECT_EQ(r.exit_code, 3) << command << " " << name << ": " << r.err;
      EXPECT_TRUE(mentions(r.err, name)) << r.err;
      EXPECT_FALSE(mentions(r.err, "internal error")) << r.err;
      if (std::string(command) == "info") {
        EXPECT_EQ(r.out, "") << "OpenCASCADE's parser messages must not reach stdout";
      }
    }
    EXPECT_TRUE(folder_is_empty(out)) << name;
  }
}

}  // namespace
}  // namespace rq::test
