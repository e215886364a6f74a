// Cross fields: valences on analytic cases (flat square, cube, torus), the prescribed-cone field,
// and the loop rotations a field prescribes.
#include <gtest/gtest.h>

#include <cmath>

#include "ricciquad/conformal/ricci_flow.h"
#include "ricciquad/core/error.h"
#include "ricciquad/field/cross_field.h"
#include "ricciquad/field/smoothest_field.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"
#include "ricciquad/seamless/field_holonomy.h"
#include "ricciquad/seamless/holonomy_loops.h"
#include "ricciquad/seamless/seamless.h"

namespace rq {
namespace {

/// Σ_inside (4 − k) + Σ_boundary (2 − k), in quarter turns.
int curvature_units(const Mesh& mesh, const VertexData<int>& k) {
  int total = 0;
  for (int v = 0; v < mesh.nVertices(); ++v) total += (mesh.isBoundary(Vertex{v}) ? 2 : 4) - k[v];
  return total;
}

int euler(const Mesh& mesh) { return mesh.nVertices() - mesh.nEdges() + mesh.nFaces(); }

TEST(CrossField, FlatSquareIsAxisAlignedWithFourCornersOfValenceOne) {
  const TriangleArrays grid = grid_rectangle(6, 6, 1.0, 1.0);
  const Mesh mesh(static_cast<int>(grid.V.rows()), grid.F);
  const CrossField field = smoothest_cross_field(mesh, grid.V);
  // Every face's direction is a multiple of π/2 in the plane: 4·(angle of halfedge 3f + φ) ≡ 0.
  for (int f = 0; f < mesh.nFaces(); ++f) {
    const Eigen::Vector3d d = grid.V.row(grid.F(f, 1)) - grid.V.row(grid.F(f, 0));
    const double world = std::atan2(d.y(), d.x()) + field.angle[f];
    EXPECT_NEAR(std::remainder(4 * world, 2 * M_PI), 0.0, 1e-8) << "face " << f;
  }
  const VertexData<int> k = field_valences(mesh, field);
  int corners = 0;
  for (int v = 0; v < mesh.nVertices(); ++v) {
    if (!mesh.isBoundary(Vertex{v})) {
      EXPECT_EQ(k[v], 4) << v;
    } else if (k[v] != 2) {
      EXPECT_EQ(k[v], 1) << v;
      ++corners;
    }
  }
  EXPECT_EQ(corners, 4);
}

TEST(CrossField, CubeHasItsEightCornersAsValenceThreeCones) {
  const TriangleArrays cube = cube_surface(4, false);
  const Mesh mesh(static_cast<int>(cube.V.rows()), cube.F);
  const VertexData<int> k = field_valences(mesh, smoothest_cross_field(mesh, cube.V));
  int cones = 0;
  for (int v = 0; v < mesh.nVertices(); ++v) {
    if (k[v] == 4) continue;
    EXPECT_EQ(k[v], 3) << v;
    ++cones;
  }
  EXPECT_EQ(cones, 8);
}

TEST(CrossField, ValencesSatisfyGaussBonnetExactly) {
  for (const TriangleArrays& m : {cube_surface(5, true), torus(24, 10, 2.0, 0.7), grid_rectangle(5, 3, 2.0, 1.0)}) {
    const Mesh mesh(static_cast<int>(m.V.rows()), m.F);
    EXPECT_EQ(curvature_units(mesh, field_valences(mesh, smoothest_cross_field(mesh, m.V))), 4 * euler(mesh));
  }
}

TEST(CrossField, CurvatureAlignedTorusFollowsTheParallelsWithoutSingularities) {
  const TriangleArrays t = torus(40, 16, 2.0, 0.7);
  const Mesh mesh(static_cast<int>(t.V.rows()), t.F);
  SmoothestFieldOptions options;
  options.align_curvature = true;
  options.curvature_length = 0.5;
  const VertexData<int> k = field_valences(mesh, smoothest_cross_field(mesh, t.V, options));
  for (int v = 0; v < mesh.nVertices(); ++v) EXPECT_EQ(k[v], 4) << v;
}

TEST(CrossField, PrescribedValencesAreReproduced) {
  const TriangleArrays grid = grid_rectangle(12, 12, 1.0, 1.0);
  const Mesh mesh(static_cast<int>(grid.V.rows()), grid.F);
  VertexData<int> k = field_valences(mesh, smoothest_cross_field(mesh, grid.V));
  // A (3, 5) pair inside: vertices (4, 6) and (8, 6) of the 13×13 grid of vertices.
  k[6 * 13 + 4] = 3;
  k[6 * 13 + 8] = 5;
  const std::optional<CrossField> field = cross_field_with_valences(mesh, grid.V, k);
  ASSERT_TRUE(field.has_value());
  EXPECT_EQ(field_valences(mesh, *field).raw(), k.raw());
}

TEST(CrossField, ConeConnectionRefusesValencesBreakingGaussBonnet) {
  const TriangleArrays grid = grid_rectangle(4, 4, 1.0, 1.0);
  const Mesh mesh(static_cast<int>(grid.V.rows()), grid.F);
  VertexData<int> k(static_cast<std::size_t>(mesh.nVertices()), 4);
  for (int v = 0; v < mesh.nVertices(); ++v)
    if (mesh.isBoundary(Vertex{v})) k[v] = 2;   // no corners: 4 quarter turns short
  EXPECT_THROW(cone_connection(mesh, corner_angles(mesh, edge_lengths(mesh, grid.V)), k), InputError);
}

TEST(FieldHolonomy, TorusFieldGivesQuarterTurnTargetsTheSeamlessStageMeets) {
  const TriangleArrays t = torus(30, 12, 2.0, 0.7);
  const Mesh mesh(static_cast<int>(t.V.rows()), t.F);
  const VertexData<int> regular(static_cast<std::size_t>(mesh.nVertices()), 4);
  const std::optional<CrossField> field = cross_field_with_valences(mesh, t.V, regular);
  ASSERT_TRUE(field.has_value());
  const std::vector<HolonomyLoop> loops = holonomy_loops(mesh);
  ASSERT_EQ(loops.size(), 2u);
  const std::vector<double> rotations = field_loop_rotations(mesh, loops, *field);
  for (double r : rotations) EXPECT_NEAR(r, nearest_quarter_turn(r), 1e-12);
  // A metric in which that field is parallel exists: the seamless stage reaches the targets.
  SeamlessOptions options;
  options.holonomy_field = field;
  // Start from the flat metric of the Ricci flow, as the pipeline does.
  const VertexData<double> targets(static_cast<std::size_t>(mesh.nVertices()), 2 * M_PI);
  const ConeMetric flat = ricci_flow(mesh, edge_lengths(mesh, t.V), targets);
  const SeamlessMetric seamless = seamless_metric(mesh, flat.lengths, targets, options);
  const CornerData<double> angles = corner_angles(mesh, seamless.lengths);
  for (std::size_t i = 0; i < loops.size(); ++i) EXPECT_NEAR(loop_rotation(loops[i], angles), rotations[i], 1e-9);
}

TEST(FieldHolonomy, AParallelFieldOfAFlatMetricKeepsItsRotations) {
  // On the flat square the boundary-aligned field is parallel: the boundary-path rotations it
  // prescribes are the metric's own (a multiple of π/2 already).
  const TriangleArrays grid = grid_rectangle(6, 6, 1.0, 1.0);
  const Mesh mesh(static_cast<int>(grid.V.rows()), grid.F);
  const CrossField field = smoothest_cross_field(mesh, grid.V);
  const std::vector<HolonomyLoop> loops = holonomy_loops(mesh);
  const std::vector<double> rotations = field_loop_rotations(mesh, loops, field);
  for (std::size_t i = 0; i < loops.size(); ++i)
    EXPECT_NEAR(rotations[i], loop_rotation(loops[i], field.corner_angles), 1e-9);
}

}  // namespace
}  // namespace rq
