// What the editor reuses between edits (docs/design.md §16): an edited compute, whose Ricci flow
// starts from the previous edit's metric and which skips the Hausdorff distance, gives the quad
// mesh of a fresh quad_pipeline run on the same cones; the exported report measures the distance.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "cli_fixtures.h"
#include "editor_files.h"
#include "editor_session.h"
#include "ricciquad/pipeline/report.h"

namespace rq {
namespace {

/// The two-hole rectangle of examples/rect-holes-2.json at a third of its vertices.
std::string small_rect_holes() {
  return R"({"outer": {"polygon": [[0, 0], [4, 0], [4, 2], [0, 2]]},
             "holes": [{"circle": {"center": [1, 1], "radius": 0.4}}, {"circle": {"center": [3, 1], "radius": 0.4}}],
             "target_vertices": 3500,
             "cones": [{"position": [2, 0.5], "valence": 6}, {"position": [2, 1.5], "valence": 6}],
             "corners": "none"})";
}

/// The vertices and the quads (0-based) of a quad mesh's OBJ text.
struct ObjText {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 4>> quads;
};
ObjText read_obj_text(const std::string& text) {
  ObjText out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.size() < 2) continue;
    std::istringstream row(line.substr(2));
    if (line.rfind("v ", 0) == 0) {
      Eigen::Vector3d p;
      row >> p.x() >> p.y() >> p.z();
      out.vertices.push_back(p);
    }
    if (line.rfind("f ", 0) == 0) {
      std::array<int, 4> q;
      for (int& v : q) row >> v, --v;
      out.quads.push_back(q);
    }
  }
  return out;
}

/// The quad turned to start at its smallest vertex (the same quad whatever corner is written first).
std::array<int, 4> canonical(std::array<int, 4> q) {
  std::rotate(q.begin(), std::min_element(q.begin(), q.end()), q.end());
  return q;
}

/// Expects `a` and `b` to be the same quad mesh up to the numbering of their vertices: every vertex
/// of `a` within `tolerance` of exactly one of `b`, and the same quads through that match.
void expect_same_quad_mesh(const ObjText& a, const ObjText& b, double tolerance) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.quads.size(), b.quads.size());
  std::vector<int> match(a.vertices.size(), -1);
  std::set<int> matched;
  for (std::size_t v = 0; v < a.vertices.size(); ++v) {
    for (std::size_t w = 0; w < b.vertices.size(); ++w)
      if ((a.vertices[v] - b.vertices[w]).norm() < tolerance) match[v] = static_cast<int>(w);
    ASSERT_GE(match[v], 0) << "vertex " << v << " has no counterpart within " << tolerance;
    matched.insert(match[v]);
  }
  EXPECT_EQ(matched.size(), b.vertices.size());
  std::set<std::array<int, 4>> ours, theirs;
  for (std::array<int, 4> q : a.quads) {
    for (int& v : q) v = match[static_cast<std::size_t>(v)];
    ours.insert(canonical(q));
  }
  for (const std::array<int, 4>& q : b.quads) theirs.insert(canonical(q));
  EXPECT_EQ(ours, theirs);
}

TEST(ServeReuse, AnEditedComputeIsTheQuadMeshOfAFreshRun) {
  const std::string dir = test::temp_dir();
  const std::string path = test::put_file(dir, "rect.json", small_rect_holes());
  const LoadedInput input = load_input(path);
  const Mesh mesh(static_cast<int>(input.V.rows()), input.F);
  server::EditorSession session{input, cone_spec_for(input, ""), path, {}};
  const nlohmann::json info = nlohmann::json::parse(session.input_json());
  ConeSpec spec;   // the served cones as the page posts them
  spec.corners = ConeSpec::Corners::List;
  for (const nlohmann::json& c : info["cones"])
    spec.cones.push_back(ConeEntry{c["vertex"].get<int>(), {}, c["valence"].get<int>()});
  ASSERT_EQ(spec.cones.size(), 2u);
  const nlohmann::json first = nlohmann::json::parse(session.compute_json(spec, {}));
  EXPECT_NE(first["summary"].get<std::string>().find("Hausdorff not measured"), std::string::npos);

  // The edit: the first cone one vertex over (its Ricci flow starts from the metric above).
  const Vertex cone{*spec.cones[0].vertex};
  spec.cones[0].vertex = mesh.head(mesh.halfedge(cone)).idx;
  ASSERT_FALSE(mesh.isBoundary(Vertex{*spec.cones[0].vertex}));
  const nlohmann::json edited = nlohmann::json::parse(session.compute_json(spec, {}));
  const nlohmann::json report = nlohmann::json::parse(session.report_text(spec, {}));
  const QuadResult fresh = quad_pipeline(input, spec);
  const nlohmann::json fresh_report = nlohmann::json::parse(quad_report_json(fresh));

  EXPECT_LT(report["conformal"]["iterations"].get<int>(), fresh_report["conformal"]["iterations"].get<int>());
  EXPECT_LE(report["conformal"]["max_angle_error"].get<double>(), 1e-10);
  EXPECT_EQ(edited["quads"].get<int>(), fresh.quads.Q.rows());
  EXPECT_EQ(edited["singular"].get<std::size_t>(), fresh.quads.singular_vertices.size());
  nlohmann::json fresh_cones = nlohmann::json::array();
  for (const Cone& c : fresh.flat.cones.cones) fresh_cones.push_back(c.vertex);
  for (std::size_t i = 0; i < fresh_cones.size(); ++i) EXPECT_EQ(edited["cones"][i]["vertex"], fresh_cones[i]);
  // The same quads, hence the same singular vertices, within far more than the flow's tolerance
  // (1e-10 rad) moves them. Two nodes of the skeleton may come out numbered the other way round.
  expect_same_quad_mesh(read_obj_text(session.mesh_file_text(spec, ".obj", {})),
                        read_obj_text(server::quad_mesh_text(fresh, ".obj")), 1e-6);

  // The exported report is complete: the Hausdorff distance measured now, as a fresh run's.
  ASSERT_TRUE(report["hausdorff"].is_object());
  EXPECT_NEAR(report["hausdorff"]["symmetric"].get<double>(), fresh.hausdorff->symmetric, 1e-6);
}

TEST(ServeReuse, AQuadRunWithoutHausdorffReportsItAsNotMeasured) {
  const std::string dir = test::temp_dir();
  const LoadedInput input = load_input(test::put_file(dir, "rect.json", small_rect_holes()));
  QuadOptions options;
  options.hausdorff = false;
  QuadResult r = quad_pipeline(input, cone_spec_for(input, ""), options);
  EXPECT_FALSE(r.hausdorff);
  EXPECT_TRUE(nlohmann::json::parse(quad_report_json(r))["hausdorff"].is_null());
  const double before = r.total_seconds;
  measure_hausdorff(r, input);
  ASSERT_TRUE(r.hausdorff);
  EXPECT_GT(r.hausdorff->diagonal_b, 0);
  EXPECT_GE(r.total_seconds, before);
  EXPECT_TRUE(nlohmann::json::parse(quad_report_json(r))["hausdorff"].is_object());
}

}  // namespace
}  // namespace rq
