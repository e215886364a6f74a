// Automatic cones: analytic cases, the spacing rules and Gauss–Bonnet over the shared meshes.
#include <gtest/gtest.h>

#include "ricciquad/cones/auto_cones.h"
#include "ricciquad/core/error.h"
#include "ricciquad/io/read_mesh.h"
#include "ricciquad/mesh/edge_distance.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/intrinsic_geometry.h"
#include "ricciquad/mesh/topology.h"
#include "ricciquad/mesh/validate.h"
#include "cone_sets.h"
#include "test_support.h"

namespace rq {
namespace {

AutoCones place(const TriangleArrays& m, double h) {
  const Mesh mesh(static_cast<int>(m.V.rows()), m.F);
  AutoConeOptions options;
  options.target_edge = h;
  return auto_cones(mesh, m.V, options);
}

TEST(AutoCones, SquareGetsItsFourCornersAndNoInteriorCone) {
  const AutoCones a = place(grid_rectangle(10, 10, 1.0, 1.0), 0.1);
  EXPECT_TRUE(a.spec.cones.empty());
  ASSERT_EQ(a.spec.corner_list.size(), 4u);
  for (const ConeEntry& c : a.spec.corner_list) EXPECT_EQ(c.valence, 1);
  EXPECT_EQ(a.spec.corners, ConeSpec::Corners::List);
}

TEST(AutoCones, CubeGetsEightConesOfValenceThree) {
  const AutoCones a = place(cube_surface(6, false), 0.05);
  ASSERT_EQ(a.spec.cones.size(), 8u);
  for (const ConeEntry& c : a.spec.cones) EXPECT_EQ(c.valence, 3);
  EXPECT_EQ(a.added_pairs, 0);
}

TEST(AutoCones, ATetrahedronHasNoRoomToSpreadItsConesYetNoValenceBelowTwo) {
  // Four vertices, 8 quarter turns of curvature: the spacing cannot hold, so the cones stack,
  // but never beyond valence 2 (two units) at a vertex.
  TriangleArrays tet;
  tet.V.resize(4, 3);
  tet.V << 1, 1, 1, -1, -1, 1, -1, 1, -1, 1, -1, -1;
  tet.F.resize(4, 3);
  tet.F << 0, 1, 2, 0, 3, 1, 0, 2, 3, 1, 3, 2;
  const AutoCones a = place(tet, 0.5);
  int units = 0;
  for (const ConeEntry& c : a.spec.cones) {
    EXPECT_GE(c.valence, 2);
    units += 4 - c.valence;
  }
  EXPECT_EQ(units, 8);
}

TEST(AutoCones, ATriangleHasNoInteriorVertexForItsConeAndSaysSo) {
  TriangleArrays triangle;
  triangle.V.resize(3, 3);
  triangle.V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  triangle.F.resize(1, 3);
  triangle.F << 0, 1, 2;
  const std::string message = test::input_error_message([&] { place(triangle, 0.1); });
  EXPECT_NE(message.find("refine it"), std::string::npos) << message;
}

TEST(AutoCones, NonPositiveTargetEdgeIsAnInputError) {
  EXPECT_THROW(place(grid_rectangle(2, 2, 1.0, 1.0), 0.0), InputError);
  EXPECT_THROW(place(grid_rectangle(2, 2, 1.0, 1.0), -1.0), InputError);
}

TEST(AutoCones, SharedMeshesBalanceGaussBonnetAndKeepTheirDistances) {
  int checked = 0, removed = 0;
  for (const std::string& name : test::shared_mesh_names()) {
    const ValidatedMesh m = validate(read_mesh(test::shared_mesh(name)));
    if (!m.ok()) continue;
    const Mesh mesh(static_cast<int>(m.V.rows()), m.F);
    const EdgeData<double> lengths = edge_lengths(mesh, m.V);
    double mean = 0;
    for (double l : lengths.raw()) mean += l;
    mean /= static_cast<double>(lengths.size());
    AutoConeOptions options;
    options.target_edge = 3 * mean;
    const AutoCones a = auto_cones(mesh, m.V, options);
    EXPECT_EQ(test::curvature_units(a.spec), 4 * topology(mesh, m.V).euler) << name;
    std::vector<int> boundary;
    for (int v = 0; v < mesh.nVertices(); ++v)
      if (mesh.isBoundary(Vertex{v})) boundary.push_back(v);
    const VertexData<double> to_boundary = edge_distance(mesh, lengths, boundary);
    for (std::size_t i = 0; i < a.spec.cones.size(); ++i) {
      const ConeEntry& c = a.spec.cones[i];
      EXPECT_TRUE(c.valence == 3 || c.valence == 5) << name << " cone " << i;
      EXPECT_FALSE(mesh.isBoundary(Vertex{*c.vertex})) << name;
      const VertexData<double> d = edge_distance(mesh, lengths, {*c.vertex});
      // Spacing holds where the surface has room: a mesh with a cone squeezed in says so by a
      // cone at its roomiest vertex, which these meshes never need at this size.
      EXPECT_GE(to_boundary[*c.vertex], options.target_edge) << name << " cone " << i;
      for (std::size_t j = 0; j < i; ++j) EXPECT_GE(d[*a.spec.cones[j].vertex], options.target_edge) << name;
    }
    for (const ConeEntry& c : a.spec.corner_list) EXPECT_TRUE(mesh.isBoundary(Vertex{*c.vertex})) << name;
    // Pairs go only while the spread stays within budget, and pairs are added only to lower it.
    if (a.removed_pairs > 0 && a.added_pairs == 0) {
      EXPECT_LE(a.log_scale_spread, std::max(options.max_log_scale_spread, a.field_log_scale_spread) + 1e-12) << name;
    }
    removed += a.removed_pairs;
    ++checked;
  }
  EXPECT_GE(checked, 10);
  EXPECT_GT(removed, 0);   // the field's singularities include pairs that do not lower the distortion
}

}  // namespace
}  // namespace rq
