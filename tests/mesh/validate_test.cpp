// Validation: one hand-made soup per finding class, the shared meshes, and a property test that
// every accepted mesh builds an rq::Mesh.
#include "ricciquad/mesh/validate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "ricciquad/core/error.h"
#include "ricciquad/io/read_mesh.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/mesh/mesh.h"
#include "ricciquad/mesh/topology.h"
#include "test_support.h"

namespace rq {
namespace {

using Severity = Finding::Severity;

PolygonSoup soup_of(const Eigen::MatrixXd& V, const std::vector<std::vector<int>>& faces) {
  PolygonSoup s;
  s.V = V;
  s.faces = faces;
  return s;
}

PolygonSoup soup_of(const TriangleArrays& m) {
  std::vector<std::vector<int>> faces;
  for (int f = 0; f < m.F.rows(); ++f) faces.push_back({m.F(f, 0), m.F(f, 1), m.F(f, 2)});
  return soup_of(m.V, faces);
}

// Unit square in z = 0: vertices 0 (0,0), 1 (1,0), 2 (1,1), 3 (0,1).
Eigen::MatrixXd square_points() {
  Eigen::MatrixXd V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  return V;
}

// Number of findings of `severity` whose message contains every one of `words`.
int count_findings(const ValidatedMesh& m, Severity severity, std::initializer_list<std::string> words) {
  int n = 0;
  for (const Finding& f : m.findings) {
    if (f.severity != severity) continue;
    bool all = true;
    for (const std::string& w : words) all = all && f.message.find(w) != std::string::npos;
    n += all;
  }
  return n;
}

std::string all_messages(const ValidatedMesh& m) {
  std::string s;
  for (const Finding& f : m.findings) s += (f.severity == Severity::Error ? "[error] " : "[warning] ") + f.message + "\n";
  return s;
}

int euler(const ValidatedMesh& m) {
  const Mesh mesh(static_cast<int>(m.V.rows()), m.F);
  return topology(mesh, m.V).euler;
}

TEST(Validate, CleanMeshPassesUnchanged) {
  const TriangleArrays g = grid_rectangle(3, 2, 3.0, 2.0);
  const ValidatedMesh m = validate(soup_of(g));
  EXPECT_TRUE(m.ok()) << all_messages(m);
  EXPECT_TRUE(m.findings.empty()) << all_messages(m);
  EXPECT_EQ(m.V, g.V);
  EXPECT_EQ(m.F, g.F);
  ASSERT_EQ(m.input_vertex.size(), static_cast<std::size_t>(g.V.rows()));
  for (int v = 0; v < g.V.rows(); ++v) EXPECT_EQ(m.input_vertex[v], v);
  EXPECT_EQ(m.error_summary(), "");
  EXPECT_NO_THROW(require_valid(soup_of(g)));
}

TEST(Validate, EmptyMeshIsAnError) {
  const ValidatedMesh noVertices = validate(soup_of(Eigen::MatrixXd(0, 3), {}));
  EXPECT_FALSE(noVertices.ok());
  EXPECT_EQ(count_findings(noVertices, Severity::Error, {"no vertices"}), 1);
  const ValidatedMesh noFaces = validate(soup_of(square_points(), {}));
  EXPECT_FALSE(noFaces.ok());
  EXPECT_EQ(count_findings(noFaces, Severity::Error, {"no faces"}), 1);
}

TEST(Validate, IndexOutOfRangeNamesFaceIndexAndCount) {
  const ValidatedMesh m = validate(soup_of(square_points(), {{0, 1, 2}, {0, 2, 7}}));
  EXPECT_FALSE(m.ok());
  EXPECT_EQ(count_findings(m, Severity::Error, {"face 1", "vertex 7", "4 vertices"}), 1) << all_messages(m);
  const ValidatedMesh negative = validate(soup_of(square_points(), {{0, 1, 2}, {-1, 2, 3}}));
  EXPECT_EQ(count_findings(negative, Severity::Error, {"face 1", "vertex -1"}), 1) << all_messages(negative);
}

TEST(Validate, FaceWithTwoVerticesIsAnError) {
  const ValidatedMesh m = validate(soup_of(square_points(), {{0, 1, 2}, {0, 2}}));
  EXPECT_EQ(count_findings(m, Severity::Error, {"face 1", "only 2 vertices"}), 1) << all_messages(m);
}

TEST(Validate, NonFiniteCoordinateNamesTheVertexWithoutPrintingNaN) {
  Eigen::MatrixXd V = square_points();
  V(2, 1) = std::numeric_limits<double>::quiet_NaN();
  V(3, 0) = std::numeric_limits<double>::infinity();
  const ValidatedMesh m = validate(soup_of(V, {{0, 1, 2}, {0, 2, 3}}));
  EXPECT_FALSE(m.ok());
  EXPECT_EQ(count_findings(m, Severity::Error, {"vertex 2", "NaN or infinite"}), 1) << all_messages(m);
  EXPECT_EQ(count_findings(m, Severity::Error, {"vertex 3", "NaN or infinite"}), 1) << all_messages(m);
  for (const Finding& f : m.findings) {
    EXPECT_EQ(f.message.find("nan"), std::string::npos) << f.message;
    EXPECT_EQ(f.message.find("inf "), std::string::npos) << f.message;
  }
}

TEST(Validate, RepeatedVertexInAFaceIsAnError) {
  const ValidatedMesh m = validate(soup_of(square_points(), {{0, 1, 2}, {0, 2, 2}}));
  EXPECT_FALSE(m.ok());
  EXPECT_EQ(count_findings(m, Severity::Error, {"face 1", "repeats a vertex"}), 1) << all_messages(m);
}

TEST(Validate, ZeroAreaFaceIsAnErrorSuggestingRemoval) {
  Eigen::MatrixXd V(5, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, 0, 0;
  // Face 1 (1, 4, 0) lies on the x axis.
  const ValidatedMesh m = validate(soup_of(V, {{0, 1, 2}, {1, 4, 0}, {0, 2, 3}}));
  EXPECT_FALSE(m.ok());
  EXPECT_EQ(count_findings(m, Severity::Error, {"face 1", "zero area", "remove"}), 1) << all_messages(m);
  EXPECT_EQ(count_findings(m, Severity::Error, {"zero area"}), 1) << all_messages(m);
}

TEST(Validate, ConvexPolygonsAreTriangulatedWithOneSummaryWarning) {
  // A unit square (quad) and a pentagon sharing the edge (1, 2).
  Eigen::MatrixXd V(7, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 2, -0.2, 0, 2.5, 0.5, 0, 2, 1.2, 0;
  const ValidatedMesh m = validate(soup_of(V, {{0, 1, 2, 3}, {1, 4, 5, 6, 2}, {3, 2, 6}}));
  EXPECT_TRUE(m.ok()) << all_messages(m);
  EXPECT_EQ(count_findings(m, Severity::Warning, {"triangulated 1 quad and 1 polygon"}), 1) << all_messages(m);
  EXPECT_EQ(m.findings.size(), 1u) << all_messages(m);
  EXPECT_EQ(m.F.rows(), 2 + 3 + 1);
  const Mesh mesh(static_cast<int>(m.V.rows()), m.F);
  EXPECT_EQ(topology(mesh, m.V).euler, 1);
}

TEST(Validate, NonConvexPolygonIsEarClipped) {
  Eigen::MatrixXd V(4, 3);
  V << 1, 0, 0, 2, 2, 0, 1, 1.5, 0, 0, 2, 0;   // a dart, reflex at vertex 2
  const ValidatedMesh m = validate(soup_of(V, {{0, 1, 2, 3}}));
  EXPECT_TRUE(m.ok()) << all_messages(m);
  EXPECT_EQ(count_findings(m, Severity::Warning, {"triangulated 1 quad"}), 1) << all_messages(m);
  EXPECT_EQ(euler(m), 1);
}

TEST(Validate, SelfIntersectingPolygonIsAnErrorNamingTheFace) {
  Eigen::MatrixXd V(5, 3);
  for (int i = 0; i < 5; ++i) V.row(i) << std::cos(2 * M_PI * i / 5), std::sin(2 * M_PI * i / 5), 0;
  const ValidatedMesh m = validate(soup_of(V, {{0, 2, 4, 1, 3}}));   // a pentagram
  EXPECT_FALSE(m.ok());
  EXPECT_EQ(count_findings(m, Severity::Error, {"face 0", "intersects itself", "triangulate it"}), 1) << all_messages(m);
}

TEST(Validate, StlDuplicatesAreWeldedWithAWarning) {
  // Two triangles of the unit square written STL-style: six corners, two pairs coincide (one
  // pair exactly, one within 1e-14 of the diagonal).
  Eigen::MatrixXd V(6, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0, 1, 1 + 1e-14, 0, 0, 1, 0;
  PolygonSoup s = soup_of(V, {{0, 1, 2}, {3, 4, 5}});
  s.from_stl = true;
  const ValidatedMesh m = validate(s);
  EXPECT_TRUE(m.ok()) << all_messages(m);
  EXPECT_EQ(count_findings(m, Severity::Warning, {"welded 2"}), 1) << all_messages(m);
  EXPECT_EQ(m.V.rows(), 4);
  EXPECT_EQ(m.input_vertex, (std::vector<int>{0, 1, 2, 5}));
  EXPECT_EQ(euler(m), 1);
  // The same soup not from STL is not welded: two separate triangles.
  s.from_stl = false;
  const ValidatedMesh apart = validate(s);
  EXPECT_EQ(count_findings(apart, Severity::Error, {"2 connected components"}), 1) << all_messages(apart);
}

TEST(Validate, UnreferencedVerticesAreDroppedAndRenumbered) {
  Eigen::MatrixXd V(6, 3);
  V << 0, 0, 0, 9, 9, 9, 1, 0, 0, 1, 1, 0, 0, 1, 0, 8, 8, 8;   // vertices 1 and 5 unused
  const ValidatedMesh m = validate(soup_of(V, {{0, 2, 3}, {0, 3, 4}}));
  EXPECT_TRUE(m.ok()) << all_messages(m);
  EXPECT_EQ(count_findings(m, Severity::Warning, {"dropped 2 unreferenced vertices", "1, 5"}), 1) << all_messages(m);
  EXPECT_EQ(m.input_vertex, (std::vector<int>{0, 2, 3, 4}));
  ASSERT_EQ(m.F.rows(), 2);
  for (int t = 0; t < 2; ++t)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(m.V.row(m.F(t, k)), V.row(m.input_vertex[m.F(t, k)]));
  EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
}

TEST(Validate, NonManifoldEdgeNamesItsVertices) {
  Eigen::MatrixXd V(5, 3);
  V << 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -1, 0, 0.5, 0, 1;
  const ValidatedMesh m = validate(soup_of(V, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}));
  EXPECT_FALSE(m.ok());
  EXPECT_EQ(count_findings(m, Severity::Error, {"edge (0, 1)", "non-manifold", "3 faces"}), 1) << all_messages(m);
  EXPECT_EQ(count_findings(m, Severity::Error, {"non-manifold vertex"}), 0) << all_messages(m);
}

// (nx+1)×(ny+1) grid of unit squares, each split in two, leaving out the squares in `skip`.
PolygonSoup grid_without(int nx, int ny, const std::vector<std::pair<int, int>>& skip) {
  const TriangleArrays g = grid_rectangle(nx, ny, nx, ny);
  std::vector<std::vector<int>> faces;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (std::find(skip.begin(), skip.end(), std::make_pair(i, j)) != skip.end()) continue;
      const int t = 2 * (j * nx + i);
      for (int k : {t, t + 1}) faces.push_back({g.F(k, 0), g.F(k, 1), g.F(k, 2)});
    }
  return soup_of(g.V, faces);
}

TEST(Validate, BowTieVertexIsAnErrorNamingTheVertex) {
  // 3×3 squares without the centre one (an annulus) and without the corner square (0,0):
  // vertex 5 at (1,1) is then touched by squares (1,0) and (0,1) only, which meet just there.
  const ValidatedMesh m = validate(grid_without(3, 3, {{1, 1}, {0, 0}}));
  EXPECT_FALSE(m.ok());
  EXPECT_EQ(count_findings(m, Severity::Error, {"vertex 5", "non-manifold", "2 separate fans"}), 1) << all_messages(m);
  EXPECT_EQ(std::count_if(m.findings.begin(), m.findings.end(), [](const Finding& f) { return f.severity == Severity::Error; }), 1)
      << all_messages(m);
}

TEST(Validate, MoebiusStripIsNonOrientable) {
  const int n = 8;
  Eigen::MatrixXd V(2 * n, 3);
  std::vector<std::vector<int>> faces;
  for (int i = 0; i < n; ++i) {
    // The strip's centre line is a circle; the cross-section turns by half a turn overall.
    const double phi = 2 * M_PI * i / n, psi = 0.5 * phi;
    const Eigen::RowVector3d centre(std::cos(phi), std::sin(phi), 0);
    const Eigen::RowVector3d across = 0.3 * (std::cos(psi) * centre + std::sin(psi) * Eigen::RowVector3d(0, 0, 1));
    V.row(i) = centre + across;
    V.row(n + i) = centre - across;
  }
  for (int i = 0; i < n; ++i) {
    const int a = i, b = n + i;
    int c = (i + 1) % n, d = n + (i + 1) % n;
    if (i == n - 1) std::swap(c, d);
    faces.push_back({a, b, d});
    faces.push_back({a, d, c});
  }
  const ValidatedMesh m = validate(soup_of(V, faces));
  EXPECT_FALSE(m.ok());
  EXPECT_EQ(count_findings(m, Severity::Error, {"non-orientable"}), 1) << all_messages(m);
}

TEST(Validate, FlippedFaceIsReorientedWithAWarningAndBuildsAMesh) {
  TriangleArrays g = grid_rectangle(4, 3, 4.0, 3.0);
  const Eigen::MatrixXi original = g.F;
  std::swap(g.F(5, 1), g.F(5, 2));
  const ValidatedMesh m = validate(soup_of(g));
  EXPECT_TRUE(m.ok()) << all_messages(m);
  EXPECT_EQ(count_findings(m, Severity::Warning, {"re-oriented 1 face", "5"}), 1) << all_messages(m);
  EXPECT_EQ(m.F, original);
  EXPECT_NO_THROW(Mesh(static_cast<int>(m.V.rows()), m.F));
}

TEST(Validate, SeveralComponentsAreAnErrorListingTheirSizes) {
  const TriangleArrays a = grid_rectangle(2, 2, 1.0, 1.0);   // 8 faces, 9 vertices
  Eigen::MatrixXd V(9 + 4 + 3, 3);
  V.topRows(9) = a.V;
  V.bottomRows(7) << 5, 0, 0, 6, 0, 0, 6, 1, 0, 5, 1, 0, 9, 0, 0, 10, 0, 0, 9, 1, 0;
  std::vector<std::vector<int>> faces = soup_of(a).faces;
  faces.push_back({9, 10, 11});
  faces.push_back({9, 11, 12});
  faces.push_back({13, 14, 15});
  const ValidatedMesh m = validate(soup_of(V, faces));
  EXPECT_FALSE(m.ok());
  EXPECT_EQ(count_findings(m, Severity::Error, {"3 connected components (sizes 8, 2, 1 faces)", "largest"}), 1)
      << all_messages(m);
}

TEST(Validate, ManyErrorsOfOneKindAreSummarised) {
  std::vector<std::vector<int>> faces;
  for (int f = 0; f < 12; ++f) faces.push_back({0, 1, 100 + f});
  const ValidatedMesh m = validate(soup_of(square_points(), faces));
  EXPECT_EQ(count_findings(m, Severity::Error, {"references vertex"}), 5) << all_messages(m);
  EXPECT_EQ(count_findings(m, Severity::Error, {"and 7 more faces with an out-of-range vertex index"}), 1)
      << all_messages(m);
}

TEST(Validate, RequireValidThrowsWithTheSummary) {
  const PolygonSoup s = soup_of(square_points(), {{0, 1, 2}, {0, 2, 9}, {0, 0, 3}});
  try {
    require_valid(s);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("face 1 references vertex 9"), std::string::npos) << what;
    EXPECT_NE(what.find("face 2 repeats a vertex"), std::string::npos) << what;
    EXPECT_EQ(what, validate(s).error_summary());
  }
}

// Property: random damage to a closed mesh (dropped faces, reversed faces, duplicated faces,
// faces glued to far vertices) never crashes validate(), and whenever it accepts, rq::Mesh builds.
TEST(Validate, AcceptedMeshesAlwaysBuildAMesh) {
  std::mt19937 rng(2024);
  const TriangleArrays base = torus(9, 6, 2.0, 0.6);
  int accepted = 0, rejected = 0;
  for (int trial = 0; trial < 300; ++trial) {
    PolygonSoup s = soup_of(base);
    std::uniform_int_distribution<int> face(0, static_cast<int>(s.faces.size()) - 1);
    std::uniform_int_distribution<int> vertex(0, static_cast<int>(base.V.rows()) - 1), kind(0, 3);
    const int edits = trial % 6;
    for (int e = 0; e < edits; ++e) {
      const int f = face(rng);
      switch (kind(rng)) {
        case 0: s.faces.erase(s.faces.begin() + f); break;
        case 1: std::swap(s.faces[f][1], s.faces[f][2]); break;
        case 2: s.faces.push_back(s.faces[f]); break;
        default: s.faces[f][0] = vertex(rng); break;
      }
      face = std::uniform_int_distribution<int>(0, static_cast<int>(s.faces.size()) - 1);
    }
    const ValidatedMesh m = validate(s);
    if (m.ok()) {
      ++accepted;
      EXPECT_NO_THROW(Mesh(static_cast<int>(m.V.rows()), m.F)) << "trial " << trial << "\n" << all_messages(m);
    } else {
      ++rejected;
      EXPECT_FALSE(m.error_summary().empty());
    }
  }
  EXPECT_GT(accepted, 50);
  EXPECT_GT(rejected, 50);
}

// MANIFEST.tsv column `euler_chi` per file.
std::map<std::string, int> manifest_euler() {
  std::ifstream in(test::shared_mesh("MANIFEST.tsv"));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::istringstream ls(line);
    for (std::string col; std::getline(ls, col, '\t');) header.push_back(col);
  }
  const auto column = static_cast<std::size_t>(std::find(header.begin(), header.end(), "euler_chi") - header.begin());
  std::map<std::string, int> chi;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::vector<std::string> cols;
    for (std::string col; std::getline(ls, col, '\t');) cols.push_back(col);
    if (cols.size() > column) chi[cols[0]] = std::stoi(cols[column]);
  }
  return chi;
}

TEST(ValidateSharedMeshes, EveryCleanMeshIsAcceptedWithItsEulerCharacteristic) {
  const std::map<std::string, int> chi = manifest_euler();
  ASSERT_GE(chi.size(), 10u);
  for (const std::string& name : test::shared_mesh_names()) {
    if (name == "cow_nonmanifold.obj") continue;
    const ValidatedMesh m = validate(read_mesh(test::shared_mesh(name)));
    ASSERT_TRUE(m.ok()) << name << "\n" << all_messages(m);
    EXPECT_EQ(euler(m), chi.at(name)) << name;
    if (name != "double-torus-example.off") { EXPECT_TRUE(m.findings.empty()) << name << "\n" << all_messages(m); }
  }
}

// End to end through the STL reader: a closed octahedron written as an ASCII STL (every
// triangle with its own three corners) is welded back to 6 vertices, χ = 2.
TEST(ValidateStl, AsciiStlOctahedronIsWelded) {
  const Eigen::Matrix<double, 6, 3> P = (Eigen::Matrix<double, 6, 3>() << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1).finished();
  const int faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  std::ostringstream stl;
  stl << "solid octahedron\n";
  for (const auto& f : faces) {
    stl << " facet normal 0 0 0\n  outer loop\n";
    for (int v : f) stl << "   vertex " << P(v, 0) << " " << P(v, 1) << " " << P(v, 2) << "\n";
    stl << "  endloop\n endfacet\n";
  }
  stl << "endsolid octahedron\n";
  const std::string path = test::temp_dir() + "/octahedron.stl";
  test::write_text(path, stl.str());
  const PolygonSoup soup = read_mesh(path);
  ASSERT_TRUE(soup.from_stl);
  const ValidatedMesh m = validate(soup);
  EXPECT_TRUE(m.ok()) << all_messages(m);
  EXPECT_EQ(count_findings(m, Severity::Warning, {"welded 18 coincident vertices"}), 1) << all_messages(m);
  EXPECT_EQ(m.V.rows(), 6);
  EXPECT_EQ(euler(m), 2);
}

TEST(ValidateSharedMeshes, DoubleTorusPolygonsAreTriangulated) {
  const ValidatedMesh m = validate(read_mesh(test::shared_mesh("double-torus-example.off")));
  EXPECT_TRUE(m.ok()) << all_messages(m);
  EXPECT_EQ(count_findings(m, Severity::Warning, {"triangulated 202 quads and 18 polygons"}), 1) << all_messages(m);
  EXPECT_EQ(euler(m), -2);
}

TEST(ValidateSharedMeshes, PinchedCowIsRejectedAtItsNonManifoldVertex) {
  const ValidatedMesh m = validate(read_mesh(test::shared_mesh("cow_nonmanifold.obj")));
  EXPECT_FALSE(m.ok());
  EXPECT_EQ(count_findings(m, Severity::Error, {"non-manifold", "vertex"}), 1) << all_messages(m);
  EXPECT_NE(m.error_summary().find("non-manifold"), std::string::npos);
}

}  // namespace
}  // namespace rq
