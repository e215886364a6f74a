// Isotropic remeshing: a flat square keeps its area, sides and corners; a sphere stays on its
// polyhedron; a cube keeps its 12 sharp edges and 8 corners; kept vertices stay in place; shared
// meshes keep their topology; a needle fan becomes well shaped.
#include "ricciquad/mesh/isotropic_remesh.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "bad_triangulations.h"
#include "ricciquad/core/error.h"
#include "ricciquad/mesh/mesh.h"
#include "ricciquad/mesh/topology.h"
#include "ricciquad/metrics/face_arrays.h"
#include "ricciquad/metrics/point_triangle_distance.h"
#include "ricciquad/pipeline/load_input.h"
#include "test_support.h"

namespace rq {
namespace {

Mesh mesh_of(const TriangleArrays& m) { return Mesh(static_cast<int>(m.V.rows()), m.F); }

RemeshedMesh remeshed(const TriangleArrays& m, double length, std::vector<int> kept = {}) {
  RemeshOptions options;
  options.target_length = length;
  options.kept_vertices = std::move(kept);
  return isotropic_remesh(m.V, m.F, options);
}

/// Fraction of the edges whose length lies in [4/5·L, 4/3·L].
double fraction_within_bounds(const TriangleArrays& m, double length) {
  const Mesh mesh = mesh_of(m);
  int within = 0;
  for (int e = 0; e < mesh.nEdges(); ++e) {
    const Halfedge h = mesh.halfedge(Edge{e});
    const double l = (m.V.row(mesh.tail(h).idx) - m.V.row(mesh.head(h).idx)).norm();
    within += l >= 0.8 * length && l <= 4.0 / 3.0 * length ? 1 : 0;
  }
  return static_cast<double>(within) / mesh.nEdges();
}

/// Fraction of the interior vertices of valence 6.
double fraction_regular(const TriangleArrays& m) {
  const Mesh mesh = mesh_of(m);
  int interior = 0, regular = 0;
  for (int v = 0; v < mesh.nVertices(); ++v) {
    if (mesh.isBoundary(Vertex{v})) continue;
    ++interior;
    regular += mesh.degree(Vertex{v}) == 6 ? 1 : 0;
  }
  return static_cast<double>(regular) / interior;
}

/// Smallest corner angle over the triangles, in degrees.
double min_angle_degrees(const TriangleArrays& m) {
  double smallest = 180;
  for (int f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d p = m.V.row(m.F(f, k)), q = m.V.row(m.F(f, (k + 1) % 3)), r = m.V.row(m.F(f, (k + 2) % 3));
      const Eigen::Vector3d u = q - p, w = r - p;
      smallest = std::min(smallest, std::atan2(u.cross(w).norm(), u.dot(w)) * 180 / M_PI);
    }
  return smallest;
}

/// Angle in degrees between the normals of the two faces of interior edge e.
double dihedral_degrees(const Mesh& mesh, const Eigen::MatrixXd& V, Edge e) {
  auto normal = [&](Face f) {
    const Eigen::Vector3d a = V.row(mesh.vertex(f, 0).idx), b = V.row(mesh.vertex(f, 1).idx), c = V.row(mesh.vertex(f, 2).idx);
    return Eigen::Vector3d((b - a).cross(c - a).normalized());
  };
  const Halfedge h = mesh.halfedge(e);
  return std::acos(std::clamp(normal(mesh.face(h)).dot(normal(mesh.face(mesh.twin(h)))), -1.0, 1.0)) * 180 / M_PI;
}

TEST(IsotropicRemesh, FlatSquareKeepsItsAreaSidesAndCorners) {
  const TriangleArrays grid = grid_rectangle(10, 10, 1, 1);   // edges 0.1 and diagonals 0.14
  const double L = 0.05;
  const RemeshedMesh r = remeshed(grid, L);
  const TriangleArrays& m = r.mesh;
  EXPECT_GT(m.F.rows(), 4 * grid.F.rows());
  EXPECT_NEAR(surface_area(m.V, m.F), 1.0, 1e-12);
  EXPECT_EQ(m.V.col(2).cwiseAbs().maxCoeff(), 0.0);
  const Mesh mesh = mesh_of(m);
  for (int v = 0; v < mesh.nVertices(); ++v) {
    if (!mesh.isBoundary(Vertex{v})) continue;
    const double x = m.V(v, 0), y = m.V(v, 1);
    EXPECT_TRUE(x == 0 || x == 1 || y == 0 || y == 1) << "boundary vertex " << v << " at (" << x << ", " << y << ")";
  }
  for (int corner : {0, 10, 110, 120}) {   // (0,0), (1,0), (0,1), (1,1) of the 11×11 grid
    ASSERT_GE(r.new_index[corner], 0) << "corner " << corner;
    EXPECT_EQ(m.V.row(r.new_index[corner]), grid.V.row(corner));
  }
  // Botsch & Kobbelt's bounds hold for most edges after the last smoothing: 80 % at least (82 % here).
  EXPECT_GE(fraction_within_bounds(m, L), 0.8);
  EXPECT_GE(fraction_regular(m), 0.7);
}

TEST(IsotropicRemesh, SphereStaysOnItsPolyhedron) {
  const TriangleArrays sphere = cube_surface(8, true);
  double inner = 1;   // the polyhedron lies between this radius and 1
  for (int f = 0; f < sphere.F.rows(); ++f)
    inner = std::min(inner, closest_point_on_triangle(Eigen::Vector3d::Zero(), sphere.V.row(sphere.F(f, 0)),
                                                      sphere.V.row(sphere.F(f, 1)), sphere.V.row(sphere.F(f, 2)))
                                .norm());
  const RemeshedMesh r = remeshed(sphere, 0.12);
  EXPECT_EQ(r.sharp_edges, 0);
  for (int v = 0; v < r.mesh.V.rows(); ++v) {
    const double radius = r.mesh.V.row(v).norm();
    EXPECT_GE(radius, inner - 1e-12);
    EXPECT_LE(radius, 1 + 1e-12);
  }
  EXPECT_LT(1 - inner, 0.02);
  EXPECT_GE(fraction_within_bounds(r.mesh, 0.12), 0.8);
}

TEST(IsotropicRemesh, CubeKeepsItsSharpEdgesAndCorners) {
  const TriangleArrays cube = cube_surface(4, false);   // side 2, edges 0.5
  const RemeshedMesh r = remeshed(cube, 0.2);
  EXPECT_EQ(r.sharp_edges, 12 * 4);
  const TriangleArrays& m = r.mesh;
  auto on_side = [](double x) { return x == 1 || x == -1; };
  auto sides = [&](int v) { return on_side(m.V(v, 0)) + on_side(m.V(v, 1)) + on_side(m.V(v, 2)); };
  for (int v = 0; v < m.V.rows(); ++v) EXPECT_GE(sides(v), 1) << "vertex " << v << " is off the cube";
  int corners = 0;
  for (int v = 0; v < m.V.rows(); ++v) corners += sides(v) == 3 ? 1 : 0;
  EXPECT_EQ(corners, 8);
  const Mesh mesh = mesh_of(m);
  double sharp_length = 0;
  for (int e = 0; e < mesh.nEdges(); ++e) {
    if (!(dihedral_degrees(mesh, m.V, Edge{e}) > 35)) continue;
    const Halfedge h = mesh.halfedge(Edge{e});
    const int a = mesh.tail(h).idx, b = mesh.head(h).idx;
    // Both ends on one edge line of the cube: two coordinates ±1, the same two for both.
    ASSERT_GE(sides(a), 2);
    ASSERT_GE(sides(b), 2);
    int shared = 0;
    for (int k = 0; k < 3; ++k) shared += on_side(m.V(a, k)) && m.V(a, k) == m.V(b, k) ? 1 : 0;
    EXPECT_GE(shared, 2) << "sharp edge " << a << "-" << b << " leaves the cube's edge lines";
    sharp_length += (m.V.row(a) - m.V.row(b)).norm();
  }
  EXPECT_NEAR(sharp_length, 12 * 2.0, 1e-9);   // every edge of the cube is still made of edges
  EXPECT_EQ(topology(mesh, m.V).euler, 2);
}

TEST(IsotropicRemesh, KeptVerticesStayInPlace) {
  const TriangleArrays sphere = cube_surface(8, true);
  const std::vector<int> kept = {0, 17, 100, 250};
  const RemeshedMesh r = remeshed(sphere, 0.1, kept);
  for (int v : kept) {
    ASSERT_GE(r.new_index[v], 0);
    EXPECT_EQ(r.mesh.V.row(r.new_index[v]), sphere.V.row(v));
  }
  // A coarse target collapses nearly everything else, still not the kept vertices.
  const RemeshedMesh coarse = remeshed(sphere, 0.6, kept);
  for (int v : kept) EXPECT_EQ(coarse.mesh.V.row(coarse.new_index[v]), sphere.V.row(v));
  EXPECT_LT(coarse.mesh.V.rows(), sphere.V.rows() / 4);
}

TEST(IsotropicRemesh, SharedMeshesKeepTheirTopology) {
  for (const std::string name : {"nefertiti.off", "head.off", "torus.obj", "fandisk.off"}) {
    SCOPED_TRACE(name);
    const LoadedInput input = load_input(test::shared_mesh(name));
    const TriangleArrays mesh{input.V, input.F};
    const Topology before = topology(mesh_of(mesh), mesh.V);
    const int cone = static_cast<int>(input.V.rows() / 2);
    const RemeshedMesh r = remeshed(mesh, mean_edge_length(input.V, input.F), {cone});
    const Topology after = topology(mesh_of(r.mesh), r.mesh.V);
    EXPECT_EQ(after.euler, before.euler);
    EXPECT_EQ(after.boundary_loop_sizes.size(), before.boundary_loop_sizes.size());
    EXPECT_EQ(r.mesh.V.row(r.new_index[cone]), input.V.row(cone));
  }
}

TEST(IsotropicRemesh, NeedleFanBecomesWellShaped) {
  const TriangleArrays needles = test::needle_fan_square(60);
  const double before = min_angle_degrees(needles);
  const RemeshedMesh r = remeshed(needles, 0.08);
  EXPECT_LT(before, 2);
  EXPECT_GT(min_angle_degrees(r.mesh), 20);
  EXPECT_GT(test::max_aspect_ratio(needles), 20);
  EXPECT_LT(test::max_aspect_ratio(r.mesh), 4);
  EXPECT_NEAR(surface_area(r.mesh.V, r.mesh.F), 1.0, 1e-12);
}

TEST(IsotropicRemesh, RefusesBadOptions) {
  const TriangleArrays grid = grid_rectangle(2, 2, 1, 1);
  for (double bad : {-1.0, 0.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
    EXPECT_NE(test::input_error_message([&] { remeshed(grid, bad); }).find("target edge length"), std::string::npos);
  EXPECT_NE(test::input_error_message([&] { remeshed(grid, 0.5, {9}); }).find("kept vertex 9"), std::string::npos);
  RemeshOptions none;
  none.target_length = 0.5;
  none.rounds = 0;
  EXPECT_THROW(isotropic_remesh(grid.V, grid.F, none), InputError);
}

TEST(IsotropicRemesh, MeanEdgeLengthOfAGrid) {
  // 2×1 unit squares: 7 edges of length 1 and 2 diagonals of sqrt 2.
  EXPECT_NEAR(mean_edge_length(grid_rectangle(2, 1, 2, 1).V, grid_rectangle(2, 1, 2, 1).F), (7 + 2 * std::sqrt(2.0)) / 9,
              1e-15);
}

}  // namespace
}  // namespace rq
