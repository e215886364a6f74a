// End-to-end `ricciquad info`: topology of every shared mesh, and every bad input the validator names.
#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "cli_fixtures.h"

namespace rq::test {
namespace {

/// MANIFEST.tsv rows as column name → value.
std::map<std::string, std::map<std::string, std::string>> manifest() {
  std::ifstream in(shared_mesh("MANIFEST.tsv"));
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, '\t');) cells.push_back(cell);
    return cells;
  };
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  std::map<std::string, std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    for (std::size_t i = 0; i < cells.size() && i < header.size(); ++i) rows[cells[0]][header[i]] = cells[i];
  }
  return rows;
}

TEST(CommandInfo, JsonMatchesTheManifestOnEverySharedMesh) {
  const auto rows = manifest();
  for (const std::string& name : shared_mesh_names()) {
    if (name == "cow_nonmanifold.obj") continue;   // refused: see the next test
    const CliResult r = run_cli({"info", shared_mesh(name), "--json"});
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    const auto& row = rows.at(name);
    EXPECT_EQ(j.at("euler").get<int>(), std::stoi(row.at("euler_chi"))) << name;
    EXPECT_EQ(j.at("genus").get<int>(), std::stoi(row.at("genus"))) << name;
    EXPECT_EQ(j.at("boundary_loops").size(), std::stoul(row.at("bnd_loops"))) << name;
    EXPECT_TRUE(j.at("valid").get<bool>()) << name;
    for (const auto& loop : j.at("boundary_loops")) {
      EXPECT_GT(loop.at("edges").get<int>(), 2) << name;
      EXPECT_GT(loop.at("length").get<double>(), 0) << name;
    }
    EXPECT_FALSE(mentions(r.out, "nan")) << name;
  }
}

TEST(CommandInfo, NonManifoldCowIsRefusedAfterPrintingItsFindings) {
  const CliResult r = run_cli({"info", shared_mesh("cow_nonmanifold.obj"), "--json"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_TRUE(mentions(r.err, "non-manifold")) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("vertices").get<int>(), 2903);
  EXPECT_EQ(j.at("faces").get<int>(), 5804);
  EXPECT_FALSE(j.at("valid").get<bool>());
  bool error_listed = false;
  for (const auto& f : j.at("findings")) error_listed |= f.at("severity") == "error";
  EXPECT_TRUE(error_listed) << r.out;
}

TEST(CommandInfo, PolygonalDoubleTorusIsTriangulatedWithAWarning) {
  const CliResult r = run_cli({"info", shared_mesh("double-torus-example.off"), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("euler").get<int>(), -2);
  EXPECT_EQ(j.at("genus").get<int>(), 2);
  bool warned = false;
  for (const auto& f : j.at("findings")) warned |= f.at("severity") == "warning";
  EXPECT_TRUE(warned) << r.out;
}

TEST(CommandInfo, EscapeSequencesInTheFileNeverReachTheTerminal) {
  const std::string dir = temp_dir();
  const std::string path = put_file(dir, "garbage.obj", "v 0 0 0\n\x1b[31mBAD\x07 x\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const CliResult r = run_cli({"info", path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string all = r.out + r.err;
  EXPECT_EQ(all.find('\x1b'), std::string::npos) << all;
  EXPECT_EQ(all.find('\x07'), std::string::npos) << all;
  EXPECT_TRUE(mentions(all, "\\x1b[31mBAD\\x07")) << all;
}

TEST(CommandInfo, TextOutputNamesTheFacts) {
  const CliResult r = run_cli({"info", shared_mesh("head.off")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(mentions(r.out, "euler characteristic -1")) << r.out;
  EXPECT_TRUE(mentions(r.out, "boundary loops 3")) << r.out;
}

TEST(CommandInfo, AcceptsADomainSpec) {
  const std::string dir = temp_dir();
  const std::string spec = put_file(dir, "square.json", R"({"outer": {"polygon": [[0,0],[1,0],[1,1],[0,1]]},
      "holes": [{"circle": {"center": [0.5, 0.5], "radius": 0.2}}], "mesh_size": 0.1})");
  const CliResult r = run_cli({"info", spec, "--json", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("euler").get<int>(), 0);
  EXPECT_EQ(j.at("boundary_loops").size(), 2u);
  EXPECT_GT(j.at("vertices").get<int>(), 50);
}

struct BadMesh {
  const char* name;
  const char* file;
  const char* text;
  std::vector<std::string> words;   // the message must mention each
};

class CommandInfoBadInput : public ::testing::TestWithParam<BadMesh> {};

TEST_P(CommandInfoBadInput, ExitsThreeAndSaysWhy) {
  const BadMesh& bad = GetParam();
  const std::string dir = temp_dir();
  const std::string path = put_file(dir, bad.file, bad.text);
  const CliResult r = run_cli({"info", path});
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_EQ(count_lines_starting(r.err, "ricciquad info: error: "), 1) << r.err;
  for (const std::string& w : bad.words) EXPECT_TRUE(mentions(r.err, w)) << "'" << w << "' not in: " << r.err;
  EXPECT_FALSE(mentions(r.out + r.err, "nan") && std::string(bad.name) != "NanCoordinate") << r.out << r.err;
}

// Two triangles glued along an edge, plus the variations the validator refuses.
INSTANTIATE_TEST_SUITE_P(
    Validation, CommandInfoBadInput,
    ::testing::Values(
        BadMesh{"MalformedObjLine", "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 zero\nf 1 2 3\n", {"line 3"}},
        BadMesh{"NanCoordinate", "nan.obj", "v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n", {"vertex"}},
        BadMesh{"IndexOutOfRange", "range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n", {"face 0", "range"}},
        BadMesh{"RepeatedVertex", "repeat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2\n", {"face 0"}},
        BadMesh{"ZeroAreaFace", "flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 4\nf 2 3 4\nf 1 3 2\n",
                {"area"}},
        BadMesh{"NonManifoldEdge", "fin.obj",
                "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n", {"non-manifold"}},
        BadMesh{"BowTie", "bowtie.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv -1 0 0\nv -1 -1 0\nf 1 2 3\nf 1 4 5\n",
                {"non-manifold", "vertex 0"}},
        BadMesh{"TwoComponents", "two.obj",
                "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 0 0\nv 6 0 0\nv 5 1 0\nf 1 2 3\nf 4 5 6\n", {"component"}},
        BadMesh{"Moebius", "moebius.obj",
                // Three squares of a twisted band (two triangles each), the last glued to the first reversed.
                "v 1.5 0 0\nv -0.875 1.5155 -0.433\nv -1.125 -1.9486 -0.433\n"
                "v 2.5 0 0\nv -1.125 1.9486 0.433\nv -0.875 -1.5155 0.433\n"
                "f 1 2 5\nf 1 5 4\nf 2 3 6\nf 2 6 5\nf 3 4 1\nf 3 1 6\n",
                {"orient"}},
        BadMesh{"EmptyFile", "empty.obj", "", {"empty"}}),
    [](const ::testing::TestParamInfo<BadMesh>& info) { return std::string(info.param.name); });

struct RepairedMesh {
  const char* name;
  const char* file;
  const char* text;
  int vertices, faces;
  std::string warning;   // the warning finding must mention it
};

class CommandInfoRepairs : public ::testing::TestWithParam<RepairedMesh> {};

TEST_P(CommandInfoRepairs, AcceptsWithAWarning) {
  const RepairedMesh& m = GetParam();
  const std::string dir = temp_dir();
  const CliResult r = run_cli({"info", put_file(dir, m.file, m.text), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("vertices").get<int>(), m.vertices);
  EXPECT_EQ(j.at("faces").get<int>(), m.faces);
  bool warned = false;
  for (const auto& f : j.at("findings")) warned |= f.at("severity") == "warning" && mentions(f.at("message"), m.warning);
  EXPECT_TRUE(warned) << r.out;
}

// The validator's repairs: each keeps the mesh and says what it changed.
INSTANTIATE_TEST_SUITE_P(
    Validation, CommandInfoRepairs,
    ::testing::Values(
        RepairedMesh{"UnreferencedVertexDropped", "extra.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 9 9 9\nf 1 2 3\n", 3, 1,
                     "unreferenced"},
        RepairedMesh{"InconsistentOrientationFixed", "flip.obj",
                     "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 4 3\n", 4, 2, "orient"},
        RepairedMesh{"StlDuplicatesWelded", "two.stl",
                     "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nendloop\nendfacet\n"
                     "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n",
                     4, 2, "welded"},
        RepairedMesh{"QuadTriangulated", "quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n", 4, 2,
                     "triangulated"}),
    [](const ::testing::TestParamInfo<RepairedMesh>& info) { return std::string(info.param.name); });

TEST(CommandInfo, MissingFileIsBadInput) {
  const CliResult r = run_cli({"info", "/nonexistent/eight.off"});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_TRUE(mentions(r.err, "/nonexistent/eight.off")) << r.err;
}

}  // namespace
}  // namespace rq::test
