// Tests of extract_quads over the synthetic seamless maps: conforming, manifold, all-quad,
// right singularities, χ preserved, no inverted quad, face count scaling with the size.
#include "ricciquad/extract/extract_quads.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include <cmath>

#include "../quantize/quantize_cases.h"
#include "quad_checks.h"
#include "ricciquad/core/error.h"
#include "ricciquad/quantize/patch_sides.h"

namespace rq {
namespace {

QuadMesh extract(const test::TracedCase& c, double h) {
  const Quantization q = quantize_skeleton(c.skeleton, h);
  return extract_quads(map_of(c.map), c.map.V, c.skeleton, q);
}

/// Σ over patches of the product of two adjacent integer side lengths.
int expected_quads(const Skeleton& s, const Quantization& q) {
  int total = 0;
  for (int p = 0; p < static_cast<int>(s.patches.size()); ++p) {
    const PatchSides sides = patch_sides(s.patches[static_cast<std::size_t>(p)], p);
    int a = 0, b = 0;
    for (const SideDart& d : sides[0]) a += q.segments[static_cast<std::size_t>(d.arc)];
    for (const SideDart& d : sides[1]) b += q.segments[static_cast<std::size_t>(d.arc)];
    total += a * b;
  }
  return total;
}

bool planar(const test::TracedCase& c) { return c.map.V.col(2).cwiseAbs().maxCoeff() == 0; }

/// Area-weighted normal of the input surface at its vertex nearest to p.
Eigen::Vector3d surface_normal_near(const test::TracedCase& c, const Eigen::Vector3d& p) {
  Eigen::Index nearest = 0;
  (c.map.V.rowwise() - p.transpose()).rowwise().squaredNorm().minCoeff(&nearest);
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (Halfedge h : c.map.mesh.outgoingHalfedges(Vertex{static_cast<int>(nearest)})) {
    if (c.map.mesh.isBoundary(h)) continue;
    const int f = c.map.mesh.face(h).idx;
    const Eigen::Vector3d a = c.map.V.row(c.map.F(f, 0)), b = c.map.V.row(c.map.F(f, 1)), d = c.map.V.row(c.map.F(f, 2));
    n += (b - a).cross(d - a);
  }
  return n;
}

void expect_valid_quad_mesh(const test::TracedCase& c, const QuadMesh& q) {
  ASSERT_EQ(q.Q.cols(), 4);
  ASSERT_TRUE(q.V.allFinite());
  const test::QuadTopology t = test::check_quad_topology(q);
  const Mesh& m = c.map.mesh;
  EXPECT_EQ(t.euler(), m.nVertices() - m.nEdges() + m.nFaces());
  EXPECT_EQ(t.boundary_loops, static_cast<int>(m.boundaryLoops().size()));
  // Singular vertices: exactly the skeleton's cones and corners, with their valences.
  std::map<int, int> prescribed;   // quad vertex → valence
  std::size_t next = 0;
  for (const SkeletonNode& node : c.skeleton.nodes)
    if (node.kind == NodeKind::Cone || node.kind == NodeKind::Corner) {
      ASSERT_LT(next, q.singular_vertices.size());
      prescribed[q.singular_vertices[next++]] = node.valence;
    }
  EXPECT_EQ(next, q.singular_vertices.size());
  for (const auto& [v, valence] : t.valence) {
    const bool boundary = t.boundary_vertices.count(v) > 0;
    auto it = prescribed.find(v);
    // valence = quads at the vertex (docs/design.md §4: angle sum k·π/2): k edges inside, k + 1 on the boundary
    const int quads = it != prescribed.end() ? it->second : (boundary ? 2 : 4);
    const int expected = boundary ? quads + 1 : quads;
    EXPECT_EQ(valence, expected) << "vertex " << v << (boundary ? " (boundary)" : "");
  }
  // No duplicated vertex: distinct positions.
  for (int i = 0; i < q.V.rows(); ++i)
    for (int j = i + 1; j < q.V.rows(); ++j)
      ASSERT_GT((q.V.row(i) - q.V.row(j)).norm(), 1e-9) << "vertices " << i << " and " << j << " coincide";
  for (int f = 0; f < q.Q.rows(); ++f) {
    const Eigen::Vector3d p0 = q.V.row(q.Q(f, 0)), p1 = q.V.row(q.Q(f, 1)), p2 = q.V.row(q.Q(f, 2)), p3 = q.V.row(q.Q(f, 3));
    if (planar(c)) {
      // every corner of the quad turns left: no inverted or degenerate quad
      const Eigen::Vector3d pts[4] = {p0, p1, p2, p3};
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector3d e0 = pts[(k + 1) % 4] - pts[k], e1 = pts[(k + 2) % 4] - pts[(k + 1) % 4];
        EXPECT_GT(e0.x() * e1.y() - e0.y() * e1.x(), 0) << "quad " << f << " corner " << (k + 1) % 4;
      }
    } else {
      const Eigen::Vector3d normal = (p2 - p0).cross(p3 - p1), centroid = (p0 + p1 + p2 + p3) / 4;
      EXPECT_GT(normal.dot(surface_normal_near(c, centroid)), 0) << "quad " << f << " faces inwards";
    }
  }
}

TEST(ExtractQuads, RectangleBecomesItsIntegerGrid) {
  const test::TracedCase c = test::traced("rectangle", test::cell_domain(3, 2, 4, [](int, int) { return true; }));
  const QuadMesh q = extract(c, 0.25);
  EXPECT_EQ(q.Q.rows(), 12 * 8);
  EXPECT_EQ(q.V.rows(), 13 * 9);
  expect_valid_quad_mesh(c, q);
  // uv = xy: the grid points are the lattice points of spacing 1/4 (up to round-off)
  for (int v = 0; v < q.V.rows(); ++v) {
    EXPECT_NEAR(q.V(v, 0) * 4, std::round(q.V(v, 0) * 4), 1e-9);
    EXPECT_NEAR(q.V(v, 1) * 4, std::round(q.V(v, 1) * 4), 1e-9);
  }
}

TEST(ExtractQuads, EveryCaseGivesAConformingQuadMeshWithTheRightSingularities) {
  for (const test::TracedCase& c : test::traced_cases())
    for (double h : {0.3, 0.11}) {
      SCOPED_TRACE(c.name + " h=" + std::to_string(h));
      const Quantization quant = quantize_skeleton(c.skeleton, h);
      const QuadMesh q = extract_quads(map_of(c.map), c.map.V, c.skeleton, quant);
      EXPECT_EQ(q.Q.rows(), expected_quads(c.skeleton, quant));
      expect_valid_quad_mesh(c, q);
    }
}

TEST(ExtractQuads, VerticesLieOnTheInputSurface) {
  for (const test::TracedCase& c : test::traced_cases()) {
    SCOPED_TRACE(c.name);
    const QuadMesh q = extract(c, 0.15);
    if (planar(c)) {
      EXPECT_EQ(q.V.col(2).cwiseAbs().maxCoeff(), 0);
    } else {   // the cube [−1,1]³: every point has one coordinate ±1 and none beyond
      for (int v = 0; v < q.V.rows(); ++v) {
        EXPECT_NEAR(q.V.row(v).cwiseAbs().maxCoeff(), 1.0, 1e-12);
      }
    }
  }
}

TEST(ExtractQuads, HalvingTheSizeRoughlyQuadruplesTheFaces) {
  for (const test::TracedCase& c : test::traced_cases()) {
    SCOPED_TRACE(c.name);
    const double coarse = static_cast<double>(extract(c, 0.2).Q.rows());
    const double fine = static_cast<double>(extract(c, 0.1).Q.rows());
    EXPECT_NEAR(fine / coarse, 4.0, 0.8);
  }
}

TEST(ExtractQuads, RejectsQuantizationsThatDoNotFit) {
  const test::TracedCase c = test::traced("l", test::cell_domain(2, 2, 5, [](int i, int j) { return !(i == 1 && j == 1); }));
  Quantization q = quantize_skeleton(c.skeleton, 0.2);
  Quantization short_list = q;
  short_list.segments.pop_back();
  EXPECT_THROW(extract_quads(map_of(c.map), c.map.V, c.skeleton, short_list), std::logic_error);
  Quantization zero = q;
  zero.segments[0] = 0;
  EXPECT_THROW(extract_quads(map_of(c.map), c.map.V, c.skeleton, zero), std::logic_error);
  Quantization unequal = q;
  unequal.segments[0] += 1;
  EXPECT_THROW(extract_quads(map_of(c.map), c.map.V, c.skeleton, unequal), std::logic_error);
}

TEST(ExtractQuads, CoarseGridOnAFineMeshLocatesEveryPoint) {
  // Grid cells many triangles wide: the corner faces of a patch lie far from every grid point,
  // so the development must not stop there (regression: it once stopped at the seed face).
  auto stair = [](int i, int j) { return !((j == 3 && i <= 1) || (i == 3 && j == 0)); };
  for (const test::TracedCase& c : {test::traced("fine_staircase", test::cell_domain(4, 4, 12, stair, 0.2)),
                                     test::traced("fine_turned_cube", test::flat_cube(16, 0.35, 0.2))}) {
    SCOPED_TRACE(c.name);
    const QuadMesh q = extract(c, 0.4);
    expect_valid_quad_mesh(c, q);
  }
}

TEST(ExtractQuads, RejectsAnEmptySkeleton) {
  const test::TracedCase c = test::traced("square", test::cell_domain(1, 1, 4, [](int, int) { return true; }));
  const Skeleton empty;
  EXPECT_THROW(extract_quads(map_of(c.map), c.map.V, empty, Quantization()), InputError);
}

TEST(ExtractQuads, VanishedArcsAtBoundaryFeaturesShareOneVertex) {
  // Features a quarter quad apart: their short boundary arcs get 0 segments and their nodes
  // share the corner's quad vertex; the mesh stays the conforming 3×2 grid.
  const test::TracedCase c = test::rectangle_with_features_near_a_corner();
  const Quantization q = quantize_skeleton(c.skeleton, 1.0);
  const QuadMesh quads = extract_quads(map_of(c.map), c.map.V, c.skeleton, q);
  EXPECT_EQ(quads.Q.rows(), 6);
  EXPECT_EQ(quads.V.rows(), 12);
  expect_valid_quad_mesh(c, quads);
}

TEST(ExtractQuads, SeededTorusWithoutConesIsAGrid) {
  // No cone: the tracer seeds one regular vertex, whose loops cut the torus into one rectangle.
  const test::TracedCase c = test::traced("torus", test::flat_torus(8, 5));
  EXPECT_EQ(c.skeleton.seeds, 1);
  const QuadMesh q = extract(c, 0.5);
  expect_valid_quad_mesh(c, q);
}

}  // namespace
}  // namespace rq
