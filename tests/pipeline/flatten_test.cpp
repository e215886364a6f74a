// The flatten pipeline on analytic cases and shared meshes (src/pipeline/flatten.cpp).
#include "ricciquad/pipeline/flatten.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"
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
  EXPECT_GT(r.flips.flips.size(), 0u);
  EXPECT_EQ(r.metric.flips, static_cast<int>(r.flips.flips.size()));
  EXPECT_EQ(r.V, grid.V);
  EXPECT_EQ(r.input_F, grid.F);
  EXPECT_NE(r.F, grid.F);
  EXPECT_EQ(&input_surface_faces(r), &r.input_F);
  EXPECT_NEAR(r.cones.target_angle[11], 4 * M_PI, 1e-15);
  EXPECT_NEAR(r.cones.target_angle[7], 3 * M_PI / 2, 1e-15);
  EXPECT_LE(r.metric.max_angle_error, 1e-10);
  expect_angle_sums_match_targets(r);
  expect_no_inverted_triangle(r);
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
