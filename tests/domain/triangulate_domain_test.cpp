// Gmsh triangulation of planar domains: topology, orientation, inserted cones, vertex counts.
#include "ricciquad/domain/domain.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/topology.h"

namespace rq {
namespace {

const char* const kRectangleWithTwoHoles = R"({
  "outer": {"polygon": [[0, 0], [4, 0], [4, 2], [0, 2]]},
  "holes": [{"circle": {"center": [1, 1], "radius": 0.4}}, {"circle": {"center": [3, 1], "radius": 0.4}}],
  "target_vertices": 10500,
  "cones": [{"position": [2, 0.5], "valence": 6}, {"position": [2, 1.5], "valence": 6}],
  "corners": "none"})";

TEST(TriangulateDomain, RectangleWithTwoHoles) {
  const DomainSpec spec = parse_domain_spec(kRectangleWithTwoHoles, "test");
  std::vector<std::string> lines;
  const DomainMesh d = triangulate_domain(spec, [&](const std::string& s) { lines.push_back(s); });
  EXPECT_FALSE(lines.empty());
  EXPECT_NEAR(static_cast<double>(d.V.rows()), 10500.0, 1050.0);
  const Mesh mesh(static_cast<int>(d.V.rows()), d.F);
  const Topology t = topology(mesh, d.V);
  EXPECT_EQ(t.euler, -1);
  EXPECT_EQ(t.components, 1);
  ASSERT_EQ(t.boundary_loop_sizes.size(), 3u);
  std::vector<double> lengths = t.boundary_loop_lengths;
  std::sort(lengths.begin(), lengths.end());
  EXPECT_NEAR(lengths[2], 12.0, 1e-9);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(lengths[i], 2 * M_PI * 0.4, 1e-3);
  for (int f = 0; f < d.F.rows(); ++f) {
    const Eigen::Vector2d a = d.V.row(d.F(f, 0)).head<2>(), b = d.V.row(d.F(f, 1)).head<2>(),
                          c = d.V.row(d.F(f, 2)).head<2>();
    EXPECT_GT((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x(), 0.0) << "face " << f;
  }
  EXPECT_TRUE((d.V.col(2).array() == 0).all());
  ASSERT_EQ(d.cones.cones.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_TRUE(d.cones.cones[i].vertex.has_value());
    EXPECT_FALSE(d.cones.cones[i].position.has_value());
    const Eigen::Vector3d p = d.V.row(*d.cones.cones[i].vertex);
    EXPECT_EQ(p, Eigen::Vector3d(2, i == 0 ? 0.5 : 1.5, 0));
    EXPECT_FALSE(mesh.isBoundary(Vertex{*d.cones.cones[i].vertex}));
  }
  // Boundary vertices of the holes lie on their circles.
  for (int v = 0; v < mesh.nVertices(); ++v) {
    if (!mesh.isBoundary(Vertex{v})) continue;
    const Eigen::Vector2d p = d.V.row(v).head<2>();
    const bool on_outer = p.x() == 0 || p.x() == 4 || p.y() == 0 || p.y() == 2;
    if (!on_outer) {
      EXPECT_NEAR(std::min((p - Eigen::Vector2d(1, 1)).norm(), (p - Eigen::Vector2d(3, 1)).norm()), 0.4, 1e-12);
    }
  }
}

TEST(TriangulateDomain, ListedCornersBecomeBoundaryVerticesWhereverTheyLie) {
  const DomainSpec spec = parse_domain_spec(R"({
    "outer": {"polygon": [[0, 0], [4, 0], [4, 2], [0, 2]]},
    "holes": [{"circle": {"center": [1, 1], "radius": 0.4}},
              {"polygon": [[2.5, 0.5], [3.5, 0.5], [3.5, 1.5], [2.5, 1.5]]}],
    "mesh_size": 0.1,
    "corners": [{"position": [0, 0], "valence": 1}, {"position": [2, 0], "valence": 3},
                {"position": [1.4, 1], "valence": 1}, {"position": [1, 0.6], "valence": 3},
                {"position": [1.2828427, 1.2828427], "valence": 2}, {"position": [3, 0.5], "valence": 1}]})", "test");
  const DomainMesh d = triangulate_domain(spec);
  const Mesh mesh(static_cast<int>(d.V.rows()), d.F);
  EXPECT_EQ(mesh.nVertices() - mesh.nEdges() + mesh.nFaces(), -1);
  EXPECT_EQ(mesh.boundaryLoops().size(), 3u);
  ASSERT_EQ(d.cones.corner_list.size(), 6u);
  const double circle_tolerance = domain_tolerance(spec);
  for (std::size_t i = 0; i < d.cones.corner_list.size(); ++i) {
    const ConeEntry& c = d.cones.corner_list[i];
    ASSERT_TRUE(c.vertex.has_value());
    EXPECT_FALSE(c.position.has_value());
    EXPECT_TRUE(mesh.isBoundary(Vertex{*c.vertex})) << "corner " << i;
    EXPECT_EQ(c.valence, spec.cones.corner_list[i].valence);
    const Eigen::Vector2d p = d.V.row(*c.vertex).head<2>(), asked = spec.cones.corner_list[i].position->head<2>();
    if (i == 2 || i == 3 || i == 4) {
      EXPECT_NEAR((p - Eigen::Vector2d(1, 1)).norm(), 0.4, 1e-12) << "corner " << i;
      EXPECT_LE((p - asked).norm(), circle_tolerance) << "corner " << i;
    } else {
      EXPECT_EQ(p, asked) << "corner " << i;
    }
  }
}

TEST(TriangulateDomain, MeshSizeGivesAboutTheExpectedVertexCount) {
  const DomainSpec spec = parse_domain_spec(R"({"outer": {"polygon": [[0, 0], [3, 0], [3, 1], [0, 1]]},
                                                "mesh_size": 0.05})", "test");
  const DomainMesh d = triangulate_domain(spec);
  EXPECT_NEAR(static_cast<double>(d.V.rows()), expected_vertices(spec, 0.05), 0.1 * expected_vertices(spec, 0.05));
}

TEST(TriangulateDomain, AMeshSizeFarBeyondTheDomainGivesItsCoarsestMesh) {
  const char* const spec_text = R"({"outer": {"polygon": [[0, 0], [3, 0], [3, 1], [1, 1], [1, 3], [0, 3]]},
                                    "holes": [{"polygon": [[0.25, 0.25], [0.75, 0.25], [0.75, 0.75], [0.25, 0.75]]}],
                                    "mesh_size": 8381069655,
                                    "corners": [{"position": [0, 0], "valence": 1}, {"position": [1, 1], "valence": 3}]})";
  const DomainMesh d = triangulate_domain(parse_domain_spec(spec_text, "test"));
  const Topology t = topology(Mesh(static_cast<int>(d.V.rows()), d.F), d.V);
  EXPECT_EQ(t.vertices, 10);   // the outline's points only
  EXPECT_EQ(t.euler, 0);
  EXPECT_EQ(t.boundary_loop_sizes.size(), 2u);
}

TEST(TriangulateDomain, RefusesSpecsWithoutSizeOrWithVertexCones) {
  DomainSpec spec = parse_domain_spec(R"({"outer": {"polygon": [[0, 0], [1, 0], [0, 1]]}, "target_vertices": 50})", "t");
  spec.target_vertices = 0;
  EXPECT_THROW(triangulate_domain(spec), InputError);
  spec.target_vertices = 50;
  ConeEntry by_vertex;
  by_vertex.vertex = 3;
  spec.cones.cones.push_back(by_vertex);
  EXPECT_THROW(triangulate_domain(spec), InputError);
}

}  // namespace
}  // namespace rq
