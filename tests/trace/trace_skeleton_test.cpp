// Tests of trace_skeleton over synthetic seamless maps.
#include "ricciquad/trace/skeleton.h"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include "ricciquad/core/error.h"
#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/conformal/ricci_flow.h"
#include "ricciquad/domain/domain.h"
#include "ricciquad/io/read_mesh.h"
#include "test_support.h"
#include "ricciquad/seamless/seamless.h"
#include "ricciquad/layout/layout.h"
#include "ricciquad/mesh/intrinsic_geometry.h"
#include "synthetic_maps.h"

namespace rq {
namespace {

using test::SeamlessCase;

Skeleton trace(const SeamlessCase& c, double merge_fraction = TraceOptions().merge_fraction) {
  TraceOptions options;
  options.merge_fraction = merge_fraction;
  return trace_skeleton(map_of(c), c.valence, options);
}

/// How far merge_near_nodes may have changed a patch side: each merged node moved by at most
/// the merge distance.
double merge_slack(const Skeleton& s, const SeamlessCase& c) {
  return 2 * s.merged_nodes * TraceOptions().merge_fraction * median_uv_edge_length(c.mesh, c.uv.uv);
}

int count_kind(const Skeleton& s, NodeKind kind) {
  int n = 0;
  for (const SkeletonNode& node : s.nodes) n += node.kind == kind;
  return n;
}

/// Properties every skeleton must have: arcs between valid nodes, polylines that start and end
/// at their nodes, every patch a rectangle whose opposite sides have equal uv length (up to
/// `side_tolerance`, relative, plus `merged_slack` in uv units; the maps are exactly seamless
/// unless a test perturbs them), Euler characteristic of the graph = the surface's.
void expect_valid(const Skeleton& s, const SeamlessCase& c, double side_tolerance = 1e-9, double merged_slack = 0) {
  for (const std::string& w : s.warnings.messages) ADD_FAILURE() << w;
  EXPECT_TRUE(s.all_rectangles);
  for (const SkeletonPatch& p : s.patches) {
    EXPECT_TRUE(p.rectangle);
    EXPECT_EQ(p.corners, 4);
  }
  const std::vector<Eigen::MatrixXd> lines = skeleton_polylines(s, c.V);
  ASSERT_EQ(lines.size(), s.arcs.size());
  for (std::size_t a = 0; a < s.arcs.size(); ++a) {
    const SkeletonArc& arc = s.arcs[a];
    ASSERT_GE(arc.from, 0);
    ASSERT_GE(arc.to, 0);
    ASSERT_LT(arc.from, static_cast<int>(s.nodes.size()));
    ASSERT_LT(arc.to, static_cast<int>(s.nodes.size()));
    EXPECT_GT(arc.uv_length, 0);
    ASSERT_GE(lines[a].rows(), 2);
    const Eigen::Vector3d from = surface_position(s.nodes[static_cast<std::size_t>(arc.from)].point, c.V);
    const Eigen::Vector3d to = surface_position(s.nodes[static_cast<std::size_t>(arc.to)].point, c.V);
    EXPECT_LT((lines[a].row(0).transpose() - from).norm(), 1e-12);
    EXPECT_LT((lines[a].row(lines[a].rows() - 1).transpose() - to).norm(), 1e-12);
    EXPECT_TRUE(lines[a].allFinite());
  }
  for (const SkeletonPatch& p : s.patches) {   // a flat rectangle: opposite sides equally long in uv
    ASSERT_EQ(p.sides.size(), 4u);
    double side[4] = {0, 0, 0, 0};
    for (int k = 0; k < 4; ++k)
      for (int i : p.sides[static_cast<std::size_t>(k)])
        side[k] += s.arcs[static_cast<std::size_t>(p.arcs[static_cast<std::size_t>(i)])].uv_length;
    EXPECT_NEAR(side[0], side[2], side_tolerance * (1 + side[0]) + merged_slack);
    EXPECT_NEAR(side[1], side[3], side_tolerance * (1 + side[1]) + merged_slack);
  }
  const int euler = c.mesh.nVertices() - c.mesh.nEdges() + c.mesh.nFaces();
  EXPECT_EQ(static_cast<int>(s.nodes.size()) - static_cast<int>(s.arcs.size()) + static_cast<int>(s.patches.size()),
            euler);
  int degree_sum = 0;
  for (const SkeletonNode& node : s.nodes) degree_sum += node.degree;
  EXPECT_EQ(degree_sum, 2 * static_cast<int>(s.arcs.size()));
}

TEST(TraceSkeleton, RectangleWithFourCornersIsOnePatch) {
  const SeamlessCase c = test::cell_domain(3, 2, 4, [](int, int) { return true; });
  const Skeleton s = trace(c);
  EXPECT_EQ(s.prongs, 0);
  EXPECT_EQ(count_kind(s, NodeKind::Corner), 4);
  EXPECT_EQ(s.arcs.size(), 4u);
  ASSERT_EQ(s.patches.size(), 1u);
  EXPECT_EQ(s.t_junctions, 0);
  expect_valid(s, c);
}

TEST(TraceSkeleton, LShapeConcaveCornerGivesTwoProngsAlongMeshEdges) {
  // uv = xy and prongs along grid lines: every step runs exactly along an edge or through a vertex.
  const SeamlessCase c = test::cell_domain(2, 2, 5, [](int i, int j) { return !(i == 1 && j == 1); });
  const Skeleton s = trace(c);
  EXPECT_EQ(s.prongs, 2);
  EXPECT_EQ(s.patches.size(), 3u);
  EXPECT_EQ(count_kind(s, NodeKind::BoundaryHit), 2);
  EXPECT_EQ(s.t_junctions, 0);
  expect_valid(s, c);
  for (const SkeletonArc& arc : s.arcs)
    if (arc.kind == ArcKind::Separatrix) { EXPECT_NEAR(arc.uv_length, 1.0, 1e-15); }
}

TEST(TraceSkeleton, LShapeWithJitteredInteriorCrossesTrianglesObliquely) {
  const SeamlessCase c = test::cell_domain(2, 2, 6, [](int i, int j) { return !(i == 1 && j == 1); }, 0.25);
  const Skeleton s = trace(c);
  EXPECT_EQ(s.prongs, 2);
  EXPECT_EQ(s.patches.size(), 3u);
  expect_valid(s, c);
}

TEST(TraceSkeleton, MapTiltedByRoundingErrorsIsTracedConsistently) {
  // A seamless map whose axes are off the mesh edges by ±1e-13 rad (what a numerical solver
  // delivers): the prongs now graze along the grid lines through thin slivers of triangles.
  for (double tilt : {1e-13, -1e-13, 3e-9}) {
    SeamlessCase c = test::cell_domain(2, 2, 4, [](int i, int j) { return !(i == 1 && j == 1); });
    for (Eigen::Vector2d& p : c.uv.uv.raw()) p = Eigen::Rotation2Dd(tilt) * p;
    const Skeleton s = trace(c);
    EXPECT_EQ(s.prongs, 2);
    EXPECT_EQ(s.patches.size(), 3u);
    expect_valid(s, c, 1e-9 + 2 * std::fabs(tilt));   // the tilted boundary skews sides by ~tilt
    for (const SkeletonArc& arc : s.arcs)
      if (arc.kind == ArcKind::Separatrix) { EXPECT_NEAR(arc.uv_length, 1.0, 1e-8); }
  }
}

class ConeDisk : public ::testing::TestWithParam<int> {};

TEST_P(ConeDisk, ValenceKConeHasKProngsAndKPatches) {
  const int k = GetParam();
  for (double jitter : {0.0, 0.25}) {
    const SeamlessCase c = test::cone_disk(k, 4, 0.0, jitter);
    const Skeleton s = trace(c);
    EXPECT_EQ(s.prongs, k);
    EXPECT_EQ(count_kind(s, NodeKind::Cone), 1);
    EXPECT_EQ(count_kind(s, NodeKind::Corner), k);
    EXPECT_EQ(count_kind(s, NodeKind::BoundaryHit), k);
    EXPECT_EQ(s.patches.size(), static_cast<std::size_t>(k));
    EXPECT_EQ(s.t_junctions, 0);
    expect_valid(s, c);
  }
}

TEST_P(ConeDisk, RotatedFrameSendsProngsObliquelyThroughTriangles) {
  const int k = GetParam();
  const SeamlessCase c = test::cone_disk(k, 5, 0.3, 0.2);
  TraceOptions options;
  const Skeleton s = trace_skeleton(map_of(c), c.valence, options);
  EXPECT_EQ(s.prongs, k);
  EXPECT_EQ(s.patches.size(), static_cast<std::size_t>(k));
  for (const SkeletonNode& node : s.nodes)
    if (node.kind == NodeKind::BoundaryHit) { EXPECT_EQ(node.point.vertex, -1); }   // hits inside boundary edges
  for (const SkeletonArc& arc : s.arcs)
    if (arc.kind == ArcKind::Separatrix) { EXPECT_GT(arc.points.size(), 5u); }
  for (const SkeletonPatch& p : s.patches) EXPECT_EQ(p.corners, 4);
}

INSTANTIATE_TEST_SUITE_P(Valences, ConeDisk, ::testing::Values(3, 5, 6));

TEST(TraceSkeleton, StaircaseProngsStopOnEarlierTrails) {
  // 4×4 cells without (0,3), (1,3), (3,0): concave corners (2,3) and (3,1). The prong of (2,3)
  // going +u reaches (3,3) at uv length 1, before the prong of (3,1) going +v (length 2): the
  // latter stops there; likewise (3,1) −u reaches (2,1) first. Two T-junctions, five patches.
  auto keep = [](int i, int j) { return !((j == 3 && i <= 1) || (i == 3 && j == 0)); };
  for (double jitter : {0.0, 0.25}) {
    const SeamlessCase c = test::cell_domain(4, 4, 3, keep, jitter);
    const Skeleton s = trace(c);
    EXPECT_EQ(s.prongs, 4);
    EXPECT_EQ(s.t_junctions, 2);
    EXPECT_EQ(count_kind(s, NodeKind::BoundaryHit), 2);
    EXPECT_EQ(s.patches.size(), 5u);
    expect_valid(s, c);
    std::multiset<double> lengths;
    for (const SkeletonArc& arc : s.arcs)
      if (arc.kind != ArcKind::Boundary) lengths.insert(std::round(arc.uv_length * 1e9) / 1e9);
    // Surviving trails: 2 → split at 1 and 1 (+u of (2,3)), 3 → split 1 and 2 (−u of (3,1));
    // stopped ones: +v of (3,1) length 2, −v of (2,3) length 2.
    EXPECT_EQ(lengths, (std::multiset<double>{1, 1, 1, 2, 2, 2}));
  }
}

TEST(TraceSkeleton, FlatCubeHasTwelveCriticalArcsAndSixPatches) {
  const SeamlessCase c = test::flat_cube(3);
  const Skeleton s = trace(c);
  EXPECT_EQ(s.prongs, 24);
  EXPECT_EQ(count_kind(s, NodeKind::Cone), 8);
  EXPECT_EQ(s.arcs.size(), 12u);
  EXPECT_EQ(s.critical_arcs, 12);
  EXPECT_EQ(s.patches.size(), 6u);
  for (const SkeletonArc& arc : s.arcs) EXPECT_NEAR(arc.uv_length, 2.0, 1e-12);
  expect_valid(s, c);
}

class TurnedCube : public ::testing::TestWithParam<double> {};

TEST_P(TurnedCube, ObliqueProngsFormAMotorcycleGraphOfRectangles) {
  // The cross field turned against the cube's edges: the 24 prongs spiral over the sides and
  // every one of them stops on an earlier trail (no boundary, no head-on pair).
  for (double jitter : {0.0, 0.2}) {   // jitter: the sides' inner vertices moved off the grid
    const SeamlessCase c = test::flat_cube(5, GetParam(), jitter);
    const Skeleton s = trace(c);
    EXPECT_EQ(s.prongs, 24);
    EXPECT_EQ(s.critical_arcs, 0);
    EXPECT_EQ(s.t_junctions + 2 * count_kind(s, NodeKind::Crossing), 24);
    EXPECT_EQ(static_cast<int>(s.patches.size()), 2 - 8 + 24);   // χ − cones + prongs
    expect_valid(s, c);
  }
}

INSTANTIATE_TEST_SUITE_P(Frames, TurnedCube, ::testing::Values(0.1, 0.35, 0.7, 1.2, -0.4));

TEST(TraceSkeleton, RandomPolyominoesGiveRectangularSkeletons) {
  // Random rectilinear domains (grown from one cell; pinched ones are rejected by the mesh):
  // with uv = xy every prong runs along mesh edges and through vertices, and many meet in exact
  // ties — head-on pairs of concave corners, crossings of two critical arcs, triple meetings.
  // With jitter the same domains are crossed obliquely. Every patch must be a rectangle.
  int traced = 0, crossings = 0, critical = 0;
  for (unsigned seed = 1; seed <= 240; ++seed) {
    std::mt19937 rng(seed);
    std::set<std::pair<int, int>> cells{{3, 3}};
    const std::size_t target = 8 + seed % 20;
    while (cells.size() < target) {
      auto it = cells.begin();
      std::advance(it, static_cast<long>(rng() % cells.size()));
      const int d = static_cast<int>(rng() % 4);
      const int i = it->first + (d == 0) - (d == 1), j = it->second + (d == 2) - (d == 3);
      if (i >= 0 && j >= 0 && i < 6 && j < 6) cells.insert({i, j});
    }
    SeamlessCase c;
    try {
      c = test::cell_domain(6, 6, 1 + static_cast<int>(seed % 3), [&](int i, int j) { return cells.count({i, j}) > 0; },
                            seed % 3 == 0 ? 0.0 : 0.2, seed);
    } catch (const InputError&) {
      continue;   // two cells touching only at a corner: not a manifold
    }
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Skeleton s = trace(c);
    expect_valid(s, c);
    ++traced;
    crossings += count_kind(s, NodeKind::Crossing);
    critical += s.critical_arcs;
  }
  EXPECT_GT(traced, 200);
  EXPECT_GT(crossings, 20);   // the sweep does exercise the tie cases
  EXPECT_GT(critical, 200);
}

TEST(TraceSkeleton, GmshTriangulatedDomainWithASquareHole) {
  // An unstructured Frontal-Delaunay mesh of [0,4]×[0,3] minus [1,2]×[1,2] with uv = xy: the
  // hole's corners are concave (valence 3); their 8 prongs run through arbitrary triangles to the
  // outer boundary, cutting the annulus into 8 rectangles.
  const DomainSpec spec = parse_domain_spec(
      R"({"outer": {"polygon": [[0,0],[4,0],[4,3],[0,3]]},
          "holes": [{"polygon": [[1,1],[2,1],[2,2],[1,2]]}], "mesh_size": 0.15})",
      "test");
  const DomainMesh dm = triangulate_domain(spec);
  const SeamlessCase c = test::planar_map(dm.V, dm.F);
  const Skeleton s = trace(c);
  EXPECT_EQ(s.prongs, 8);
  EXPECT_EQ(count_kind(s, NodeKind::Corner), 8);
  EXPECT_EQ(count_kind(s, NodeKind::BoundaryHit), 8);
  EXPECT_EQ(s.patches.size(), 8u);
  expect_valid(s, c);
  std::multiset<double> lengths;   // to x=0, y=0, y=3: 1 each; to x=4: 2
  for (const SkeletonArc& arc : s.arcs)
    if (arc.kind == ArcKind::Separatrix) lengths.insert(std::round(arc.uv_length * 1e9) / 1e9);
  EXPECT_EQ(lengths, (std::multiset<double>{1, 1, 1, 1, 1, 1, 2, 2}));
}

TEST(TraceSkeleton, GmshTriangulatedStaircaseHasTwoTJunctions) {
  // The staircase of StaircaseProngsStopOnEarlierTrails, meshed by Gmsh instead of a grid.
  const DomainSpec spec = parse_domain_spec(
      R"({"outer": {"polygon": [[0,0],[3,0],[3,1],[4,1],[4,4],[2,4],[2,3],[0,3]]}, "mesh_size": 0.2})", "test");
  const DomainMesh dm = triangulate_domain(spec);
  const SeamlessCase c = test::planar_map(dm.V, dm.F);
  const Skeleton s = trace(c);
  EXPECT_EQ(s.prongs, 4);
  EXPECT_EQ(s.t_junctions, 2);
  EXPECT_EQ(s.patches.size(), 5u);
  expect_valid(s, c);
}

TEST(TraceSkeleton, TracesTheLayoutStageOutputOfAFlatDomain) {
  // Pipeline check: the layout stage lays the staircase out from its edge lengths alone (a
  // rigid motion of the plane, rounded), and the tracer runs on that uv.
  const DomainSpec spec = parse_domain_spec(
      R"({"outer": {"polygon": [[0,0],[3,0],[3,1],[4,1],[4,4],[2,4],[2,3],[0,3]]}, "mesh_size": 0.25})", "test");
  const DomainMesh dm = triangulate_domain(spec);
  SeamlessCase c = test::planar_map(dm.V, dm.F);
  const EdgeData<double> lengths = edge_lengths(c.mesh, c.V);
  c.cut = cut_graph(c.mesh, lengths, {});
  c.uv = layout(c.mesh, lengths, c.cut);
  const Skeleton s = trace_skeleton(map_of(c), c.valence);
  EXPECT_EQ(s.prongs, 4);
  EXPECT_EQ(s.t_junctions, 2);
  EXPECT_EQ(s.patches.size(), 5u);
  expect_valid(s, c);
}

/// Fills c's seamless map from its mesh (c.V, c.F, c.mesh) and cones by the stages before the
/// tracer: Ricci flow, seamless metric, cut graph, layout.
void flatten_case(SeamlessCase& c, const ConeSet& cones) {
  const ConeMetric flat = ricci_flow(c.mesh, edge_lengths(c.mesh, c.V), cones.target_angle);
  const SeamlessMetric seamless = seamless_metric(c.mesh, flat.lengths, cones.target_angle);
  std::vector<int> cone_vertices;
  for (const Cone& cone : cones.cones) cone_vertices.push_back(cone.vertex);
  c.cut = cut_graph(c.mesh, seamless.lengths, cone_vertices);
  c.uv = layout(c.mesh, seamless.lengths, c.cut);
  c.valence = cones.valence;
}

/// The skeleton of a domain spec after the whole pipeline before this stage (Gmsh, cone
/// resolution, then flatten_case).
Skeleton pipeline_skeleton(const DomainSpec& spec, SeamlessCase& c) {
  const DomainMesh dm = triangulate_domain(spec);
  c.V = dm.V;
  c.F = dm.F;
  c.mesh = Mesh(static_cast<int>(dm.V.rows()), dm.F);
  flatten_case(c, resolve_cones(dm.cones, c.mesh, dm.V));
  return trace(c);
}

TEST(TraceSkeleton, PaperRectangleWithHolesExamplesGiveRectangularSkeletons) {
  // examples/rect-holes-*.json (the paper's first experiment), at 3000 instead of 10500 vertices.
  const std::vector<std::pair<std::string, int>> examples = {
      {"rect-holes-1.json", 8}, {"rect-holes-2.json", 12}, {"rect-holes-4.json", 20}, {"rect-holes-12.json", 40}};
  for (const auto& [name, prongs] : examples) {
    SCOPED_TRACE(name);
    DomainSpec spec = read_domain_spec(test::example(name));
    spec.target_vertices = 3000;
    spec.mesh_size = 0;
    SeamlessCase c;
    const Skeleton s = pipeline_skeleton(spec, c);
    EXPECT_EQ(s.prongs, prongs);
    // The paper: "the red curves are geodesics through the singularity, they are perpendicular
    // to the boundaries, or form geodesic loops" — loops the exact tracer misses by round-off.
    EXPECT_GT(s.critical_arcs, 0);
    EXPECT_GT(s.merged_nodes, 0);
    expect_valid(s, c, 1e-8, merge_slack(s, c));
    expect_valid(trace(c, 0), c, 1e-8);   // exact tracing: the seamless constraints hold to ~1e-12 rad
  }
}

TEST(TraceSkeleton, GenusTwoEightWithPaperConesGivesRectangularSkeletons) {
  // The coarse shared eight.off (genus 2, 315 vertices) with examples/eight-{4,8}.cones.json:
  // handle loops in the cut graph, so prongs cross cuts with quarter-turn transitions.
  const PolygonSoup soup = read_mesh(test::shared_mesh("eight.off"));
  Eigen::MatrixXi F(static_cast<Eigen::Index>(soup.faces.size()), 3);
  for (std::size_t f = 0; f < soup.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) F(static_cast<Eigen::Index>(f), k) = soup.faces[f].at(static_cast<std::size_t>(k));
  for (const auto& [name, prongs] : std::vector<std::pair<std::string, int>>{{"eight-4.cones.json", 24},
                                                                             {"eight-8.cones.json", 40}}) {
    SCOPED_TRACE(name);
    SeamlessCase c;
    c.V = soup.V;
    c.F = F;
    c.mesh = Mesh(static_cast<int>(soup.V.rows()), F);
    flatten_case(c, resolve_cones(read_cone_spec(test::example(name)), c.mesh, c.V));
    const Skeleton s = trace(c);
    EXPECT_EQ(s.prongs, prongs);
    expect_valid(s, c, 1e-8, merge_slack(s, c));
    expect_valid(trace(c, 0), c, 1e-8);
  }
}

TEST(TraceSkeleton, TracesTheSeamlessStageOutputWithTwoCones) {
  // The pipeline up to here: Gmsh domain with a valence-5 and a valence-3 cone, Ricci flow,
  // seamless metric (Penner-coordinate Newton), cut graph and layout, all from the other stages.
  const DomainSpec spec = parse_domain_spec(
      R"({"outer": {"polygon": [[0,0],[4,0],[4,2],[0,2]]}, "mesh_size": 0.12,
          "cones": [{"position": [1.3, 0.8], "valence": 5}, {"position": [2.6, 1.3], "valence": 3}],
          "corners": "auto"})",
      "test");
  SeamlessCase c;
  const Skeleton s = pipeline_skeleton(spec, c);
  EXPECT_EQ(s.prongs, 5 + 3);
  EXPECT_EQ(count_kind(s, NodeKind::Cone), 2);
  EXPECT_EQ(count_kind(s, NodeKind::Corner), 4);
  expect_valid(s, c, 1e-8);   // the seamless constraints hold to ~1e-12 rad, lengths to ~1e-9
}

TEST(TraceSkeleton, FaceCrossingCapStopsTheTracerWithANumericalError) {
  const SeamlessCase c = test::flat_cube(5, 0.35);
  TraceOptions options;
  options.max_face_crossings = 20;
  EXPECT_THROW(trace_skeleton(map_of(c), c.valence, options), NumericalError);
}

TEST(TraceSkeleton, SurfaceWithoutConesOrBoundaryIsSeededIntoOneRectangle) {
  // The flat torus has no separatrix; a seed at vertex 0 sends four prongs around its two
  // loops, which meet head-on on the way round: one node, two loop arcs, one rectangle.
  const SeamlessCase c = test::flat_torus(8, 5);
  const Skeleton s = trace(c);
  EXPECT_EQ(s.seeds, 1);
  EXPECT_EQ(s.prongs, 4);
  ASSERT_EQ(s.nodes.size(), 1u);
  EXPECT_EQ(s.nodes[0].kind, NodeKind::Seed);
  EXPECT_EQ(s.arcs.size(), 2u);
  expect_valid(s, c);
  // Without merging, the exact tracer gives the same single rectangle.
  EXPECT_TRUE(trace(c, 0).all_rectangles);
}

TEST(TraceSkeleton, RejectsMismatchedInputsAndNonSeamlessMaps) {
  SeamlessCase c = test::cell_domain(2, 2, 2, [](int, int) { return true; });
  VertexData<int> short_valence(3, 4);
  EXPECT_THROW(trace_skeleton(map_of(c), short_valence), InputError);
  SeamlessMap no_transitions = map_of(c);
  no_transitions.quarter_turns = HalfedgeData<int>(2, 0);
  EXPECT_THROW(trace_skeleton(no_transitions, c.valence), InputError);
  c.valence[0] = 2;   // a corner of angle π/2 declared straight
  EXPECT_THROW(trace_skeleton(map_of(c), c.valence), NumericalError);
  c.valence[0] = 1;
  c.uv.uv[4].x() = std::nan("");
  EXPECT_THROW(trace_skeleton(map_of(c), c.valence), InputError);
  c.uv.uv[4] = c.uv.uv[3];   // a degenerate (zero-area) uv triangle
  EXPECT_THROW(trace_skeleton(map_of(c), c.valence), NumericalError);
}

}  // namespace
}  // namespace rq
