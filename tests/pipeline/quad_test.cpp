// The quad mesh `quad_pipeline` writes for the paper's experiments, read back
// from the OBJ and counted here (independently of the report): all quads, manifold, conforming,
// the input's χ and boundary loops, singular vertices exactly the prescribed cones with their
// valences, no inverted quad, Hausdorff distance below 1% of the diagonal; --faces and --size.
#include "ricciquad/pipeline/quad.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/io/read_mesh.h"
#include "ricciquad/metrics/triangle_tree.h"
#include "test_support.h"

namespace rq {
namespace {

/// The quads of an OBJ read back; fails the test when a face is not a quad.
Eigen::MatrixXi quads_of(const PolygonSoup& soup) {
  Eigen::MatrixXi Q(static_cast<Eigen::Index>(soup.faces.size()), 4);
  for (std::size_t f = 0; f < soup.faces.size(); ++f) {
    EXPECT_EQ(soup.faces[f].size(), 4u) << "face " << f << " is not a quad";
    for (int j = 0; j < 4 && j < static_cast<int>(soup.faces[f].size()); ++j) Q(static_cast<Eigen::Index>(f), j) = soup.faces[f][j];
  }
  return Q;
}

/// Unit normal of the input surface at the nearest input triangle to each quad's centroid.
Eigen::MatrixXd input_normals(const Eigen::MatrixXd& QV, const Eigen::MatrixXi& Q, const LoadedInput& input) {
  const TriangleTree tree(input.V, input.F);
  Eigen::MatrixXd n(Q.rows(), 3);
  for (int q = 0; q < Q.rows(); ++q) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int j = 0; j < 4; ++j) c += QV.row(Q(q, j)).transpose() / 4.0;
    const int t = tree.closest_point(c).triangle;
    const Eigen::Vector3d a = input.V.row(input.F(t, 0)), b = input.V.row(input.F(t, 1)), d = input.V.row(input.F(t, 2));
    n.row(q) = (b - a).cross(d - a).normalized().transpose();
  }
  return n;
}

/// Edges per vertex and the vertices on a boundary edge, counted from the quads.
void count_valences(const Eigen::MatrixXi& Q, std::map<int, int>& valence, std::set<int>& boundary) {
  std::map<std::pair<int, int>, int> edges;
  for (int f = 0; f < Q.rows(); ++f)
    for (int k = 0; k < 4; ++k) {
      const int a = Q(f, k), b = Q(f, (k + 1) % 4);
      ++edges[{std::min(a, b), std::max(a, b)}];
    }
  for (const auto& [e, quads] : edges) {
    ++valence[e.first];
    ++valence[e.second];
    if (quads == 1) boundary.insert({e.first, e.second});
  }
}

/// Runs the pipeline, writes the OBJ, reads it back and checks every property the quad pipeline promises (docs/design.md §10).
QuadResult expect_valid_quad_mesh(const LoadedInput& input, const ConeSpec& spec, const QuadOptions& options = {}) {
  const QuadResult r = quad_pipeline(input, spec, options);
  const std::string path = test::temp_dir() + "/quad.obj";
  write_quad_outputs(r, path, "", "");
  const PolygonSoup soup = read_mesh(path);
  const Eigen::MatrixXi Q = quads_of(soup);
  const Eigen::MatrixXd& V = soup.V;

  const Topology in = r.flat.input;
  const QuadTopology t = quad_topology(V, Q);
  EXPECT_TRUE(t.manifold);
  EXPECT_TRUE(t.conforming) << t.duplicated_vertices << " duplicated vertices, " << t.t_junctions << " T-junctions";
  EXPECT_EQ(t.unreferenced_vertices, 0);
  EXPECT_EQ(t.euler, in.euler);
  EXPECT_EQ(t.boundary_loops, static_cast<int>(in.boundary_loop_sizes.size()));

  // Singular vertices: exactly the prescribed cones and corners, at their positions, with their valences.
  std::map<int, int> valence;
  std::set<int> boundary;
  count_valences(Q, valence, boundary);
  const ConeSet cones = resolve_cones(spec, Mesh(static_cast<int>(input.V.rows()), input.F), input.V);
  std::map<int, int> expected;   // quad vertex → prescribed valence
  const double diagonal = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
  for (const Cone& c : cones.cones) {
    if (c.valence == (c.boundary ? 2 : 4)) continue;
    Eigen::Index nearest = 0;
    const double d = (V.rowwise() - input.V.row(c.vertex)).rowwise().norm().minCoeff(&nearest);
    EXPECT_LT(d, 1e-9 * diagonal) << "no quad vertex at cone " << c.vertex;
    expected[static_cast<int>(nearest)] = c.valence;
  }
  int irregular = 0;
  for (const auto& [v, k] : valence) {
    const bool on_boundary = boundary.count(v) > 0;
    const auto it = expected.find(v);
    const int want = it != expected.end() ? it->second : (on_boundary ? 2 : 4);
    // valence k = k quads at the vertex: k edges inside, k + 1 on the boundary
    const int edges_wanted = on_boundary ? want + 1 : want;
    if (valence[v] != edges_wanted) ++irregular;
  }
  EXPECT_EQ(irregular, 0) << "vertices whose valence is not the prescribed one";

  const QuadQuality quality = quad_quality(V, Q, input_normals(V, Q, input));
  EXPECT_EQ(quality.inverted, 0);
  EXPECT_GT(quality.min_scaled_jacobian, 0);
  const Hausdorff h = hausdorff_distance(V, Q, input.V, input.F);
  EXPECT_LT(h.symmetric_percent, 1.0);
  return r;
}

/// A 2×2 square with two interior cones (valence 5 and 3) and its four corners (valence 1).
LoadedInput square_with_two_cones(double mesh_size) {
  const std::string path = test::temp_dir() + "/square.json";
  test::write_text(path, R"({"outer": {"polygon": [[0,0],[2,0],[2,2],[0,2]]}, "mesh_size": )" +
                             std::to_string(mesh_size) +
                             R"(, "cones": [{"position": [0.6, 1.0], "valence": 5}, {"position": [1.4, 1.0], "valence": 3}]})");
  return load_input(path);
}

TEST(QuadPipeline, SquareWithTwoConesIsAValidQuadMesh) {
  const LoadedInput input = square_with_two_cones(0.05);
  expect_valid_quad_mesh(input, input.cones);
}

class QuadDomainExample : public testing::TestWithParam<const char*> {};

TEST_P(QuadDomainExample, IsAValidQuadMeshWithThePrescribedSingularities) {
  const LoadedInput input = load_input(test::example(GetParam()));
  expect_valid_quad_mesh(input, input.cones);
}

INSTANTIATE_TEST_SUITE_P(Paper, QuadDomainExample,
                         testing::Values("rect-holes-1.json", "rect-holes-2.json", "rect-holes-4.json",
                                         "rect-holes-12.json"));

TEST(QuadPipeline, QuadsFoldedNextToARandomlyPlacedConeAreUntangled) {
  // The rectangle with holes, its four corners and 8 valence-5 cones at random points (from
  // bench/cone_sweep): the seamless map distorts squares by σ1/σ2 up to 11 next to the cone at
  // (0.74, 1.72), and as extracted 6 quads fold there.
  const char* spec = R"({"outer": {"polygon": [[0, 0], [4, 0], [4, 2], [0, 2]]},
    "holes": [{"circle": {"center": [1, 1], "radius": 0.4}}, {"circle": {"center": [3, 1], "radius": 0.4}}],
    "target_vertices": 10500, "corners": "auto", "cones": [
    {"position": [1.8883337024739189, 0.6683704414531195], "valence": 5},
    {"position": [3.4552071986788517, 0.4974003999650834], "valence": 5},
    {"position": [2.307615856564233, 0.7988305830764905], "valence": 5},
    {"position": [3.14464894866269, 1.735034909565189], "valence": 5},
    {"position": [0.3290196340286951, 0.5094054948429485], "valence": 5},
    {"position": [0.8379715241760443, 0.3155119929484632], "valence": 5},
    {"position": [3.602114189134964, 1.578799683020954], "valence": 5},
    {"position": [0.7404572114368538, 1.7197671390733285], "valence": 5}]})";
  const LoadedInput input = load_domain(parse_domain_spec(spec, "test"));
  QuadOptions options;
  options.faces = 2000;
  const QuadResult r = expect_valid_quad_mesh(input, input.cones, options);
  EXPECT_GT(r.untangling.inverted_before, 0);
  EXPECT_EQ(r.untangling.inverted_after, 0);
  EXPECT_GT(r.untangling.moved_vertices, 0);
  EXPECT_EQ(r.density_raise, 1);
}

TEST(QuadPipeline, SeparatricesMeetingBelowTheMapsResolutionAreMerged) {
  // Two valence-6 cones at random points of the rectangle with holes (from bench/cone_sweep):
  // separatrices of the first meet it again 1e-11 map edges away, and a trail passes the second
  // as closely. Merged (the tiny arcs contracted, the trails that then run along each other
  // shortened and deduplicated), the skeleton quantizes into a valid mesh (quad_pipeline
  // checks it). Not within expect_valid_quad_mesh's 1 % Hausdorff distance: with no corners the
  // metric straightens the rectangle's corners and shrinks the boundary there, and the quad
  // mesh cuts across them (11 % of the diagonal).
  const char* spec = R"({"outer": {"polygon": [[0, 0], [4, 0], [4, 2], [0, 2]]},
    "holes": [{"circle": {"center": [1, 1], "radius": 0.4}}, {"circle": {"center": [3, 1], "radius": 0.4}}],
    "target_vertices": 10500, "corners": "none", "cones": [
    {"position": [1.7227942809077816, 0.9144096185533818], "valence": 6},
    {"position": [3.3165876435997026, 1.7300404910353893], "valence": 6}]})";
  const LoadedInput input = load_domain(parse_domain_spec(spec, "test"));
  QuadOptions options;
  options.faces = 2000;
  const QuadResult r = quad_pipeline(input, input.cones, options);
  EXPECT_GT(r.skeleton.merged_nodes, 0);
  EXPECT_GT(r.skeleton.duplicate_arcs, 0);
}

class QuadEightExample : public testing::TestWithParam<const char*> {};

TEST_P(QuadEightExample, IsAValidQuadMeshWithThePrescribedSingularities) {
  const LoadedInput input = load_input(test::example("eight.obj"));
  expect_valid_quad_mesh(input, cone_spec_for(input, test::example(GetParam())));
}

INSTANTIATE_TEST_SUITE_P(Paper, QuadEightExample, testing::Values("eight-4.cones.json", "eight-8.cones.json"));

TEST(QuadPipeline, ATorusWithoutConesIsSeededIntoOneRectangle) {
  // No cone, no boundary: no separatrix at all, so one regular vertex sends out four prongs.
  const LoadedInput input = load_input(test::shared_mesh("torus.obj"));
  const QuadResult r = expect_valid_quad_mesh(input, cone_spec_for(input, "none"));
  EXPECT_EQ(r.skeleton.seeds, 1);
}

TEST(QuadPipeline, AnAnnulusWithoutConesIsSeededOnItsLoops) {
  // A 48-gon with a round hole and straight boundaries: both loops are closed geodesics, so a
  // seed prong on each loop cuts the annulus open into rectangles.
  std::string outer;
  for (int i = 0; i < 48; ++i)
    outer += (i ? "," : "") + std::string("[") + std::to_string(std::cos(2 * M_PI * i / 48)) + "," +
             std::to_string(std::sin(2 * M_PI * i / 48)) + "]";
  const std::string path = test::temp_dir() + "/annulus.json";
  test::write_text(path, R"({"outer": {"polygon": [)" + outer +
                             R"(]}, "holes": [{"circle": {"center": [0.2, 0.1], "radius": 0.35}}], "mesh_size": 0.06,
                             "corners": "none"})");
  const LoadedInput input = load_input(path);
  const QuadResult r = expect_valid_quad_mesh(input, input.cones);
  EXPECT_GE(r.skeleton.seeds, 1);
  // Each loop is split into two arcs between the same two nodes: however coarse the target,
  // the two together get the three quad edges a polygon needs.
  const Quantization coarse = quantize_skeleton(r.skeleton, 1e3 * r.quantization.target_size);
  std::map<std::pair<int, int>, std::vector<int>> between;
  for (int a = 0; a < static_cast<int>(r.skeleton.arcs.size()); ++a) {
    const SkeletonArc& arc = r.skeleton.arcs[static_cast<std::size_t>(a)];
    if (arc.from != arc.to) between[{std::min(arc.from, arc.to), std::max(arc.from, arc.to)}].push_back(a);
  }
  int bigons = 0;
  for (const auto& [ends, arcs] : between) {
    if (arcs.size() < 2) continue;
    ++bigons;
    int total = 0;
    for (int a : arcs) total += coarse.segments[static_cast<std::size_t>(a)];
    EXPECT_GE(total, 3);
  }
  EXPECT_GE(bigons, 2);
}

TEST(QuadPipeline, MergesOnAGenusThreeMeshKeepItsThinPatches) {
  // Genus 3 with eight farthest-point cones of valence 6: one thin patch is only a few map
  // edges wide. Contracting its short sides would pinch it into a bigon; they run across more
  // faces than a node the map cannot resolve would, so they stay, and the merged skeleton (two
  // other near nodes merged) is rectangular, as is the exactly traced one.
  const LoadedInput input = load_input(test::shared_mesh("3holes.off"));
  const std::string cones = test::temp_dir() + "/3holes.cones.json";
  test::write_text(cones, R"({"cones": [{"vertex": 3254, "valence": 6}, {"vertex": 1671, "valence": 6},
    {"vertex": 2773, "valence": 6}, {"vertex": 3554, "valence": 6}, {"vertex": 2338, "valence": 6},
    {"vertex": 1534, "valence": 6}, {"vertex": 3335, "valence": 6}, {"vertex": 3385, "valence": 6}]})");
  const FlattenResult flat = flatten(input, cone_spec_for(input, cones));
  ASSERT_TRUE(flat.map);
  const Skeleton s = trace_skeleton(*flat.map, flat.cones.valence);
  EXPECT_TRUE(s.all_rectangles);
  EXPECT_EQ(s.merged_nodes, 2);
  TraceOptions exact;
  exact.merge_fraction = 0;
  EXPECT_TRUE(trace_skeleton(*flat.map, flat.cones.valence, exact).all_rectangles);
}

TEST(QuadPipeline, FaceCountLandsWithinTwentyPercent) {
  const LoadedInput input = square_with_two_cones(0.05);
  for (int n : {300, 1200}) {
    QuadOptions options;
    options.faces = n;
    const QuadResult r = expect_valid_quad_mesh(input, input.cones, options);
    EXPECT_NEAR(static_cast<double>(r.quads.Q.rows()), n, 0.2 * n);
  }
}

TEST(QuadPipeline, FaceCountLandsWithinTwentyPercentOnAPaperExample) {
  const LoadedInput input = load_input(test::example("rect-holes-4.json"));
  QuadOptions options;
  options.faces = 3000;
  const QuadResult r = expect_valid_quad_mesh(input, input.cones, options);
  EXPECT_NEAR(static_cast<double>(r.quads.Q.rows()), 3000.0, 600.0);
}

TEST(QuadPipeline, HalvingTheSizeRoughlyQuadruplesTheFaceCount) {
  const LoadedInput input = square_with_two_cones(0.05);
  QuadOptions coarse, fine;
  coarse.size = 0.1;
  fine.size = 0.05;
  const double ratio = static_cast<double>(expect_valid_quad_mesh(input, input.cones, fine).quads.Q.rows()) /
                       static_cast<double>(expect_valid_quad_mesh(input, input.cones, coarse).quads.Q.rows());
  EXPECT_GE(ratio, 3.0);
  EXPECT_LE(ratio, 5.0);
}

TEST(QuadPipeline, SizeIsInInputUnits) {
  const LoadedInput input = square_with_two_cones(0.05);
  QuadOptions options;
  options.size = 0.1;   // area 4 → about 400 quads of 0.1 × 0.1
  const QuadResult r = quad_pipeline(input, input.cones, options);
  EXPECT_NEAR(static_cast<double>(r.quads.Q.rows()), 400.0, 80.0);
}

TEST(QuadPipeline, BadSizeOptionsAreInputErrors) {
  const LoadedInput input = square_with_two_cones(0.25);
  QuadOptions both, negative, nonfinite, faces;
  both.size = 0.1;
  both.faces = 100;
  negative.size = -1;
  nonfinite.size = std::numeric_limits<double>::infinity();
  faces.faces = -3;
  for (const QuadOptions& o : {both, negative, nonfinite, faces}) EXPECT_THROW(quad_pipeline(input, input.cones, o), InputError);
}

TEST(QuadPipeline, UvScaleOfAScaledCopyIsTheScale) {
  Eigen::MatrixXd uv(3, 2);   // the triangle (0,0), (2,0), (0,2) of area 2, scaled 3×
  uv << 0, 0, 6, 0, 0, 6;
  EXPECT_NEAR(uv_scale(uv, 2.0), 3.0, 1e-12);
  EXPECT_THROW(uv_scale(Eigen::MatrixXd::Zero(3, 2), 2.0), NumericalError);
  EXPECT_THROW(uv_scale(uv, 0.0), NumericalError);
}

}  // namespace
}  // namespace rq
