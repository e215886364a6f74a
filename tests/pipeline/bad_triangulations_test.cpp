// The pipeline on valid but ugly triangulations (tests/support/bad_triangulations.h): the
// generators make what they promise, and the cases handled today — on the input triangulation
// or with intrinsic Delaunay flips — flatten with no refinement to 1e-10 and give valid quads on
// the input's own triangles. bench/bad_triangulation_sweep runs every case, including those that
// still fail (bench/RESULTS.md).
#include <gtest/gtest.h>

#include "bad_triangulations.h"
#include "cone_sets.h"
#include "ricciquad/mesh/mesh.h"
#include "ricciquad/mesh/topology.h"
#include "ricciquad/pipeline/load_input.h"
#include "ricciquad/pipeline/quad.h"
#include "test_support.h"

namespace rq {
namespace {

Topology topology_of(const TriangleArrays& m) { return topology(Mesh(static_cast<int>(m.V.rows()), m.F), m.V); }

TEST(BadTriangulations, GeneratorsMakeNeedlesHighValencesAndTheRightTopology) {
  const TriangleArrays fan = test::needle_fan_square(400);
  EXPECT_GT(test::max_aspect_ratio(fan), 300);
  EXPECT_EQ(topology_of(fan).euler, 1);
  EXPECT_EQ(topology_of(fan).boundary_loop_sizes.size(), 1u);

  const TriangleArrays sphere = test::uv_sphere(200, 6);
  EXPECT_EQ(test::max_valence(sphere), 200);
  EXPECT_GT(test::max_aspect_ratio(sphere), 20);
  EXPECT_EQ(topology_of(sphere).euler, 2);
  for (Eigen::Index v = 0; v < sphere.V.rows(); ++v) EXPECT_NEAR(sphere.V.row(v).norm(), 1.0, 1e-12);

  const TriangleArrays cylinder = test::cad_cylinder(64, 1.0, 3.0);
  EXPECT_EQ(test::max_valence(cylinder), 65);   // a cap fan's apex: 62 cap and 3 side triangles
  EXPECT_GT(test::max_aspect_ratio(cylinder), 30);
  EXPECT_EQ(topology_of(cylinder).euler, 2);
  EXPECT_TRUE(topology_of(cylinder).boundary_loop_sizes.empty());
}

TEST(BadTriangulations, RandomFlipsMakeAValidMeshFurtherFromDelaunay) {
  const LoadedInput input = load_input(test::shared_mesh("bunny.off"));
  const TriangleArrays original{input.V, input.F};
  int flipped = 0;
  const TriangleArrays mesh = test::randomly_flipped(original, 0.2, 1, &flipped);
  EXPECT_GT(flipped, input.F.rows() / 20);
  EXPECT_GT(test::non_delaunay_edges(mesh), test::non_delaunay_edges(original) + flipped / 2);
  const Topology before = topology_of(original), after = topology_of(mesh);
  EXPECT_EQ(after.euler, before.euler);
  EXPECT_EQ(after.boundary_loop_sizes, before.boundary_loop_sizes);
  EXPECT_NO_THROW(Mesh(static_cast<int>(mesh.V.rows()), mesh.F));   // still manifold and oriented
  EXPECT_EQ(test::randomly_flipped(original, 0.2, 1).F, mesh.F);     // deterministic per seed
}

class HandledToday : public ::testing::TestWithParam<const char*> {};

TriangleArrays handled_case(const std::string& name) {
  if (name == "needle-fan-400") return test::needle_fan_square(400);
  if (name == "uv-sphere-64x8") return test::uv_sphere(64, 8);
  if (name == "uv-sphere-200x6") return test::uv_sphere(200, 6);
  if (name == "cad-cylinder-24-flat") return test::cad_cylinder(24, 1.0, 0.2);
  const std::string flipped = "-flipped";
  if (name.size() > flipped.size() && name.compare(name.size() - flipped.size(), flipped.size(), flipped) == 0) {
    const LoadedInput shared = load_input(test::shared_mesh(name.substr(0, name.size() - flipped.size())));
    return test::randomly_flipped({shared.V, shared.F}, 0.2, 1);
  }
  return test::cad_cylinder(64, 1.0, 3.0);
}

/// Every quad vertex lies on a triangle of the input itself, at its barycentric position there.
void expect_on_input_triangles(const QuadResult& q, const LoadedInput& input) {
  ASSERT_EQ(q.quads.points.size(), static_cast<std::size_t>(q.quads.V.rows()));
  double worst = 0;
  for (std::size_t v = 0; v < q.quads.points.size(); ++v) {
    const SurfacePoint& p = q.quads.points[v];
    if (p.vertex >= 0) {
      worst = std::max(worst, (q.quads.V.row(static_cast<Eigen::Index>(v)) - input.V.row(p.vertex)).norm());
      continue;
    }
    ASSERT_GE(p.face, 0);
    ASSERT_LT(p.face, input.F.rows());
    EXPECT_EQ(p.corners, input.F.row(p.face).transpose()) << v;
    EXPECT_GE(p.bary.minCoeff(), -1e-9);
    Eigen::RowVector3d x = Eigen::RowVector3d::Zero();
    for (int k = 0; k < 3; ++k) x += p.bary[k] * input.V.row(input.F(p.face, k));
    worst = std::max(worst, (q.quads.V.row(static_cast<Eigen::Index>(v)) - x).norm());
  }
  EXPECT_LE(worst, 1e-9);
}

TEST_P(HandledToday, FlattenNeedsNoRefinementAndQuadIsValid) {
  const LoadedInput input = test::input_of(handled_case(GetParam()));
  ConeSpec automatic;
  automatic.automatic = true;
  for (const ConeSpec& cones : {test::farthest_point_cones(input), automatic}) {
    const FlattenResult flat = flatten(input, cones);
    EXPECT_EQ(flat.refinement_vertices, 0);
    EXPECT_LT(flat.metric.max_angle_error, 1e-10);
    // The flipped shared meshes and the flat cylinder need the flips; the others do not.
    const std::string name = GetParam();
    EXPECT_EQ(flat.metric.flips > 0, name.find("flipped") != std::string::npos || name.find("flat") != std::string::npos);
    QuadOptions options;
    options.faces = 2000;
    const QuadResult q = quad_pipeline(input, cones, options);   // throws unless valid
    EXPECT_TRUE(q.topology.conforming);
    EXPECT_EQ(q.quality.inverted, 0);
    expect_on_input_triangles(q, input);
  }
}

INSTANTIATE_TEST_SUITE_P(BadTriangulations, HandledToday,
                         ::testing::Values("needle-fan-400", "uv-sphere-64x8", "uv-sphere-200x6", "cad-cylinder-64",
                                           "cad-cylinder-24-flat", "eight.off-flipped", "bunny.off-flipped",
                                           "fandisk.off-flipped", "3holes.off-flipped"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-' || c == '.') c = '_';
                           return name;
                         });

}  // namespace
}  // namespace rq
