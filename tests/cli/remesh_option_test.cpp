// End-to-end: `quad --remesh` and `flatten --remesh` on shared meshes and CAD-like STL exports, cones by
// vertex index following their vertices, and the refusals (exit 3, no file).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bad_triangulations.h"
#include "cli_fixtures.h"

namespace rq::test {
namespace {

/// ASCII STL text of a triangle mesh (three fresh vertices per facet, as CAD exports it).
std::string stl_text(const TriangleArrays& mesh) {
  std::ostringstream out;
  out.precision(17);
  out << "solid remesh\n";
  for (int f = 0; f < mesh.F.rows(); ++f) {
    out << "facet normal 0 0 0\nouter loop\n";
    for (int k = 0; k < 3; ++k)
      out << "vertex " << mesh.V(mesh.F(f, k), 0) << " " << mesh.V(mesh.F(f, k), 1) << " " << mesh.V(mesh.F(f, k), 2) << "\n";
    out << "endloop\nendfacet\n";
  }
  out << "endsolid remesh\n";
  return out.str();
}

/// Runs `quad INPUT --remesh` with a report and returns it (exit 0 expected: the quad mesh passed
/// require_valid_quad_mesh).
nlohmann::json remeshed_quad_report(const std::string& input) {
  const std::string dir = temp_dir();
  const CliResult r = run_cli({"quad", input, "--remesh", "-o", dir + "/q.obj", "--report", dir + "/r.json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (r.exit_code != 0) return {};
  EXPECT_TRUE(mentions(r.out, "remeshed the input:")) << r.out;
  EXPECT_TRUE(mentions(r.err, "ricciquad quad: remesh:")) << r.err;   // progress on stderr
  EXPECT_TRUE(std::filesystem::exists(dir + "/q.obj"));
  return nlohmann::json::parse(read_text(dir + "/r.json"));
}

TEST(RemeshOption, QuadOnASharedMeshGivesAValidQuadMesh) {
  const nlohmann::json report = remeshed_quad_report(shared_mesh("nefertiti.off"));
  ASSERT_FALSE(report.is_null());
  const nlohmann::json& remesh = report["remesh"];
  EXPECT_EQ(remesh["vertices_before"], 299);
  EXPECT_EQ(report["input"]["vertices"], 299);                      // the file's mesh, not the remeshed one
  EXPECT_EQ(report["output"]["vertices"], remesh["vertices_after"]);   // flattened: the remeshed one
  EXPECT_GT(remesh["faces_after"].get<int>(), remesh["faces_before"].get<int>());
  EXPECT_EQ(report["quad_mesh"]["euler"], report["input"]["euler"]);
  EXPECT_EQ(report["quad_mesh"]["inverted"], 0);
  EXPECT_LT(report["hausdorff"]["percent_of_diagonal"].get<double>(), 5);
  EXPECT_TRUE(report["seconds"].contains("remesh"));
}

TEST(RemeshOption, QuadOnCadLikeAndNeedleStlExports) {
  const std::string dir = temp_dir();
  for (const auto& [name, mesh] : {std::pair{"cylinder.stl", cad_cylinder(24, 1.0, 0.2)},
                                   std::pair{"needles.stl", needle_fan_square(400)}}) {
    SCOPED_TRACE(name);
    const nlohmann::json report = remeshed_quad_report(put_file(dir, name, stl_text(mesh)));
    ASSERT_FALSE(report.is_null());
    EXPECT_EQ(report["quad_mesh"]["euler"], report["input"]["euler"]);
    EXPECT_EQ(report["quad_mesh"]["boundary_loops"], report["input"]["boundary_loops"].size());
  }
}

TEST(RemeshOption, ConesByVertexIndexKeepTheirPositions) {
  const std::string dir = temp_dir();
  const std::string mesh = put_file(dir, "grid.obj", grid_obj_text(6, 6));   // vertex 3·7 + 3 = 24 at (3, 3)
  const std::string cones = put_file(dir, "cones.json", R"({"cones": [{"vertex": 24, "valence": 5}, {"vertex": 8, "valence": 3}]})");
  const CliResult r = run_cli({"flatten", mesh, "--cones", cones, "--remesh", "--remesh-length", "0.4", "-o",
                               dir + "/flat.obj", "--report", dir + "/r.json", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(read_text(dir + "/r.json"));
  EXPECT_EQ(report["remesh"]["target_length"], 0.4);
  EXPECT_GT(report["output"]["vertices"].get<int>(), 49);
  std::vector<std::vector<double>> interior;
  for (const auto& c : report["cones"])
    if (!c["boundary"].get<bool>()) interior.push_back(c["position"].get<std::vector<double>>());
  ASSERT_EQ(interior.size(), 2u);
  std::sort(interior.begin(), interior.end());
  EXPECT_EQ(interior[0], (std::vector<double>{1, 1, 0}));   // file vertex 8
  EXPECT_EQ(interior[1], (std::vector<double>{3, 3, 0}));   // file vertex 24
}

TEST(RemeshOption, BadLengthsAndDomainSpecsAreRefusedWithoutOutput) {
  const std::string dir = temp_dir();
  const std::string mesh = put_file(dir, "grid.obj", grid_obj_text(4, 4));
  for (const char* bad : {"-1", "0", "nan"}) {
    SCOPED_TRACE(bad);
    const CliResult r = run_cli({"quad", mesh, "--remesh", "--remesh-length", bad, "-o", dir + "/q.obj"});
    EXPECT_EQ(r.exit_code, 3) << r.err;
    EXPECT_TRUE(mentions(r.err, "target edge length must be a positive number")) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/q.obj"));
  }
  const CliResult domain = run_cli({"quad", example("rect-holes-1.json"), "--remesh", "-o", dir + "/q.obj"});
  EXPECT_EQ(domain.exit_code, 3) << domain.err;
  EXPECT_TRUE(mentions(domain.err, "--remesh is for mesh files")) << domain.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/q.obj"));
  const CliResult alone = run_cli({"flatten", mesh, "--remesh-length", "1", "-o", dir + "/f.obj"});
  EXPECT_EQ(alone.exit_code, 2) << alone.err;   // --remesh-length needs --remesh (a usage error)
}

}  // namespace
}  // namespace rq::test
