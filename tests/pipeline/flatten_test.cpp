// The flatten pipeline on analytic cases and shared meshes (src/pipeline/flatten.cpp).
#include "ricciquad/pipeline/flatten.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"
#include "cone_sets.h"
#include "test_support.h"
#include "uv_checks.h"

namespace rq {
namespace {

using test::input_of;

TEST(Flatten, RectangleWithAutoCornersLaysOutAsItself) {
  const TriangleArrays grid = grid_rectangle(6, 3, 2.0, 1.0);
  const FlattenResult r = flatten(input_of(grid), ConeSpec{});
  ASSERT_EQ(r.cones.cones.size(), 4u);   // the four corners, valence 1
  for (const Cone& c : r.cones.cones) {
    EXPECT_TRUE(c.boundary);
    EXPECT_EQ(c.valence, 1);
  }
  EXPECT_TRUE(r.gauss_bonnet.ok());
  // The input is already flat with these targets: nothing is refined.
  EXPECT_EQ(r.refinement_vertices, 0);
  EXPECT_TRUE(r.V.topRows(grid.V.rows()).isApprox(grid.V));
  ASSERT_EQ(r.uv.rows(), 3 * r.F.rows());
  // The flat metric is the plane's own: every uv triangle is congruent to its 3D triangle.
  for (int f = 0; f < r.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const double uv_length = (r.uv.row(3 * f + k) - r.uv.row(3 * f + (k + 1) % 3)).norm();
      const double length = (r.V.row(r.F(f, k)) - r.V.row(r.F(f, (k + 1) % 3))).norm();
      EXPECT_NEAR(uv_length, length, 1e-9);
    }
  EXPECT_LT(r.holonomy.max_alignment_error, 1e-9);   // a rectangle: every side on an axis
  expect_angle_sums_match_targets(r);
  expect_no_inverted_triangle(r);
  for (const char* stage : {"load", "cones", "conformal", "cut", "layout", "holonomy"}) {
    bool found = false;
    for (const auto& [name, s] : r.seconds) found |= name == stage && s >= 0;
    EXPECT_TRUE(found) << stage;
  }
}

TEST(Flatten, ConesTheTriangulationCannotCarryAreReachedWithFlips) {
  // Vertex 11 = (1,2) of a 4×4 grid has 4 faces: a cone angle of 4π would need a mean corner
  // angle of π there, so the flow on the input degenerates; intrinsic Delaunay flips reach it
  // on the input's own vertices.
  const TriangleArrays grid = grid_rectangle(4, 4, 4.0, 4.0);
  ConeSpec spec;
  spec.cones = {ConeEntry{11, std::nullopt, 8}, ConeEntry{7, std::nullopt, 3}, ConeEntry{8, std::nullopt, 3},
                ConeEntry{17, std::nullopt, 3}, ConeEntry{18, std::nullopt, 3}};
  const FlattenResult r = flatten(input_of(grid), spec);
  EXPECT_EQ(r.refinement_vertices, 0);
  EXPECT_GT(r.retriangulation.ricci.flips.size(), 0u);
  EXPECT_EQ(r.metric.flips, static_cast<int>(r.retriangulation.ricci.flips.size()));
  EXPECT_EQ(r.V, grid.V);
  EXPECT_EQ(r.retriangulation.input_F, grid.F);
  EXPECT_NE(r.F, grid.F);
  EXPECT_EQ(&input_surface_faces(r), &r.retriangulation.input_F);
  EXPECT_NEAR(r.cones.target_angle[11], 4 * M_PI, 1e-15);
  EXPECT_NEAR(r.cones.target_angle[7], 3 * M_PI / 2, 1e-15);
  EXPECT_LE(r.metric.max_angle_error, 1e-10);
  expect_angle_sums_match_targets(r);
  expect_no_inverted_triangle(r);
}

// Farthest-point cones on the head: on its own triangulation the seamless deformation would
// degenerate triangles; it flips to the intrinsic Delaunay triangulation of its metric, and the
// result is a seamless layout of that triangulation whose corners map back onto the input.
TEST(Flatten, TheSeamlessStageFlipsWhereAStepWouldDegenerateATriangle) {
  const LoadedInput input = load_input(test::shared_mesh("head.off"));
  const FlattenResult r = flatten(input, test::farthest_point_cones(input));
  const Retriangulation& t = r.retriangulation;
  EXPECT_TRUE(t.ricci.flips.empty());
  ASSERT_GT(t.seamless.flips.size(), 0u);
  EXPECT_EQ(t.seamless.flips.size(), r.seamless_metric.flips.flips.size());
  EXPECT_EQ(t.input_F, input.F);
  EXPECT_EQ(t.ricci_F, input.F);
  EXPECT_NE(r.F, input.F);
  EXPECT_LT(r.holonomy_after.max_rotation_error, 1e-9);
  EXPECT_LT(r.holonomy_after.max_alignment_error, 1e-9);
  EXPECT_EQ(r.distortion.inverted, 0);
  expect_angle_sums_match_targets(r);
  // Every corner of the flipped triangulation maps back onto its own vertex of the input.
  std::vector<SurfacePoint> corners;
  for (int f = 0; f < r.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) corners.push_back(face_point(f, r.F.row(f).transpose(), Eigen::Vector3d::Unit(k)));
  const std::vector<SurfacePoint> mapped = input_surface_points(r, corners);
  double worst = 0;
  for (std::size_t c = 0; c < corners.size(); ++c)
    worst = std::max(worst, (surface_position(mapped[c], input.V) - input.V.row(r.F(c / 3, c % 3)).transpose()).norm());
  EXPECT_LE(worst, 1e-9);
}

TEST(Flatten, GaussBonnetViolationIsAnInputError) {
  ConeSpec spec;
  spec.corners = ConeSpec::Corners::None;   // a disk needs 4 units of corner curvature
  EXPECT_THROW(flatten(input_of(grid_rectangle(3, 3, 1.0, 1.0)), spec), InputError);
}

TEST(Flatten, UnknownLayoutIsAnInputError) {
  FlattenOptions options;
  options.layout = "harmonic";
  EXPECT_THROW(flatten(input_of(grid_rectangle(2, 2, 1.0, 1.0)), ConeSpec{}, options), InputError);
}

TEST(Flatten, SharedGenusOneMeshesBecomeFlatTori) {
  for (const char* name : {"torus.obj", "kitten.off"}) {
    const FlattenResult r = flatten(load_input(test::shared_mesh(name)), ConeSpec{});
    EXPECT_TRUE(r.cones.cones.empty()) << name;
    EXPECT_LE(r.metric.max_angle_error, 1e-10) << name;
    expect_angle_sums_match_targets(r);
    expect_no_inverted_triangle(r);
  }
}

TEST(Flatten, WritesNothingWhenTheReportCannotBeWritten) {
  const FlattenResult r = flatten(input_of(grid_rectangle(2, 2, 1.0, 1.0)), ConeSpec{});
  const std::string dir = test::temp_dir();
  EXPECT_THROW(write_flatten_outputs(r, dir + "/flat.obj", "/nonexistent/folder/report.json"), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir + "/flat.obj"));
  write_flatten_outputs(r, dir + "/flat.obj", dir + "/report.json");
  EXPECT_TRUE(std::filesystem::exists(dir + "/flat.obj"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/report.json"));
}

}  // namespace
}  // namespace rq
