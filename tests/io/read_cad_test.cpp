// CAD models read and triangulated by Gmsh (src/io/read_cad.cpp, cad_mesh_size.cpp): analytic
// models re-measured from the triangles, the entity bookkeeping, the size rule and every refusal.
#include "ricciquad/io/read_cad.h"

#include <gmsh.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "ricciquad/domain/domain.h"
#include "ricciquad/mesh/mesh.h"
#include "test_support.h"

namespace rq::test {
namespace {

const char* const kUnitBoxGeo = "SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, 1, 1, 1};\n";

/// A tube: a cylinder of radius 1 and height 2 with a coaxial hole of radius 0.5.
const char* const kTubeGeo =
    "SetFactory(\"OpenCASCADE\");\nCylinder(1) = {0, 0, 0, 0, 0, 2, 1};\nCylinder(2) = {0, 0, -1, 0, 0, 4, 0.5};\n"
    "BooleanDifference{ Volume{1}; Delete; }{ Volume{2}; Delete; }\n";

/// A unit square in Gmsh's own kernel (no SetFactory): its area comes from a coarse mesh.
const char* const kBuiltInSquareGeo =
    "Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 1, 0}; Point(4) = {0, 1, 0};\n"
    "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};\n"
    "Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n";

/// Whether `message` contains every one of `words`, ignoring case (and is not empty).
bool mentions_all(std::string message, const std::vector<std::string>& words) {
  auto lower = [](std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  message = lower(message);
  if (message.empty()) return false;
  for (const std::string& w : words)
    if (message.find(lower(w)) == std::string::npos) {
      ADD_FAILURE() << "\"" << message << "\" does not mention \"" << w << "\"";
      return false;
    }
  return true;
}

std::string write_model(const std::string& name, const std::string& text) {
  const std::string path = temp_dir() + "/" + name;
  write_text(path, text);
  return path;
}

double triangle_area(const CadMesh& m, int f) {
  const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
  return 0.5 * (b - a).cross(c - a).norm();
}

double total_area(const CadMesh& m) {
  double area = 0;
  for (int f = 0; f < m.F.rows(); ++f) area += triangle_area(m, f);
  return area;
}

/// Euler characteristic of the triangles; throws InputError unless they are a manifold.
int euler_characteristic(const CadMesh& m) {
  const Mesh mesh(static_cast<int>(m.V.rows()), m.F);
  return mesh.nVertices() - mesh.nEdges() + mesh.nFaces();
}

/// Each undirected mesh edge → the CAD surfaces of the triangles on it.
std::map<std::pair<int, int>, std::set<int>> edge_surfaces(const CadMesh& m) {
  std::map<std::pair<int, int>, std::set<int>> out;
  for (int f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
      out[{std::min(a, b), std::max(a, b)}].insert(m.face_surface[static_cast<std::size_t>(f)]);
    }
  return out;
}

TEST(ReadCad, UnitBoxHasSixFacesTwelveCurvesAreaSixAndIsASphere) {
  const CadMesh box = read_cad(write_model("box.geo", kUnitBoxGeo));
  EXPECT_EQ(box.surfaces, (std::vector<int>{1, 2, 3, 4, 5, 6}));
  ASSERT_EQ(box.curves.size(), 12u);
  EXPECT_NEAR(total_area(box), 6.0, 1e-9);   // planar faces: the triangles cover them exactly
  EXPECT_EQ(euler_characteristic(box), 2);
  const Mesh mesh(static_cast<int>(box.V.rows()), box.F);
  EXPECT_TRUE(mesh.boundaryLoops().empty());
  // Every face of the box is one CAD surface of area 1 and the default size gives ~20k triangles.
  ASSERT_EQ(box.face_surface.size(), static_cast<std::size_t>(box.F.rows()));
  std::map<int, double> area_of;
  for (int f = 0; f < box.F.rows(); ++f) area_of[box.face_surface[static_cast<std::size_t>(f)]] += triangle_area(box, f);
  for (int s : box.surfaces) EXPECT_NEAR(area_of[s], 1.0, 1e-9) << "surface " << s;
  EXPECT_NEAR(static_cast<double>(box.F.rows()), kDefaultCadTriangles, 0.25 * kDefaultCadTriangles);
}

TEST(ReadCad, EveryCurveIsAChainOfMeshEdgesBetweenItsTwoSurfaces) {
  const CadMesh box = read_cad(write_model("box.geo", kUnitBoxGeo));
  const auto surfaces_on = edge_surfaces(box);
  std::set<int> tags;
  for (const CadCurve& curve : box.curves) {
    tags.insert(curve.tag);
    ASSERT_EQ(curve.surfaces.size(), 2u) << "curve " << curve.tag;
    double length = 0;
    std::map<int, int> degree;
    for (const auto& [a, b] : curve.edges) {
      const auto it = surfaces_on.find({std::min(a, b), std::max(a, b)});
      ASSERT_NE(it, surfaces_on.end()) << "curve " << curve.tag << " edge " << a << "-" << b << " is not a mesh edge";
      EXPECT_EQ(it->second, std::set<int>(curve.surfaces.begin(), curve.surfaces.end())) << "curve " << curve.tag;
      length += (box.V.row(a) - box.V.row(b)).norm();
      ++degree[a], ++degree[b];
    }
    EXPECT_NEAR(length, 1.0, 1e-9) << "curve " << curve.tag;   // a box edge
    int ends = 0;
    for (const auto& [v, d] : degree) {
      EXPECT_LE(d, 2) << "curve " << curve.tag;
      ends += d == 1 ? 1 : 0;
    }
    EXPECT_EQ(ends, 2) << "curve " << curve.tag << " is not one open chain";
  }
  EXPECT_EQ(tags.size(), 12u);
  // No other mesh edge lies between two CAD surfaces.
  std::size_t between = 0, on_curves = 0;
  for (const auto& [edge, s] : surfaces_on) between += s.size() == 2 ? 1 : 0;
  for (const CadCurve& curve : box.curves) on_curves += curve.edges.size();
  EXPECT_EQ(between, on_curves);
}

TEST(ReadCad, TubeIsATorusWithItsFourFacesAndCurvedArea) {
  const CadMesh tube = read_cad(write_model("tube.geo", kTubeGeo));
  EXPECT_EQ(tube.surfaces.size(), 4u);   // outer wall, inner wall, two annuli
  EXPECT_EQ(euler_characteristic(tube), 0);
  const double area = 2 * M_PI * 1 * 2 + 2 * M_PI * 0.5 * 2 + 2 * M_PI * (1 - 0.25);
  EXPECT_NEAR(total_area(tube), area, 0.005 * area);   // chords inside the walls
  for (const CadCurve& curve : tube.curves) EXPECT_FALSE(curve.edges.empty()) << curve.tag;
}

TEST(ReadCad, BrepAndStepWrittenByGmshReadTheSame) {
  const std::string dir = temp_dir();
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::model::add("box");
  gmsh::model::occ::addBox(0, 0, 0, 1, 1, 1);
  gmsh::model::occ::synchronize();
  gmsh::write(dir + "/box.brep");
  gmsh::write(dir + "/box.step");
  gmsh::finalize();
  for (const char* name : {"box.brep", "box.step"}) {
    const CadMesh box = read_cad(dir + "/" + name);
    EXPECT_EQ(box.surfaces.size(), 6u) << name;
    EXPECT_EQ(box.curves.size(), 12u) << name;
    EXPECT_NEAR(total_area(box), 6.0, 1e-9) << name;
    EXPECT_EQ(euler_characteristic(box), 2) << name;
  }
}

TEST(ReadCad, BuiltInKernelModelIsMeasuredByACoarseMesh) {
  const CadMesh square = read_cad(write_model("square.geo", kBuiltInSquareGeo));
  EXPECT_EQ(square.surfaces, std::vector<int>{1});
  EXPECT_EQ(square.curves.size(), 4u);
  EXPECT_NEAR(total_area(square), 1.0, 1e-9);
  EXPECT_EQ(euler_characteristic(square), 1);
  EXPECT_NEAR(square.triangle_size, cad_triangle_size(1.0, {}), 1e-9);
  for (const CadCurve& curve : square.curves) EXPECT_EQ(curve.surfaces, std::vector<int>{1});
}

TEST(ReadCad, TheQuadSizeSetsTheTriangleSize) {
  const std::string path = write_model("box.geo", kUnitBoxGeo);
  const CadMesh coarse = read_cad(path), fine = read_cad(path, {0.03, 0});
  EXPECT_NEAR(fine.triangle_size, 0.015, 1e-12);
  // Triangle counts go with 1/h²: (0.0263 / 0.015)² ≈ 3.1 times as many.
  const double expected = std::pow(coarse.triangle_size / fine.triangle_size, 2);
  EXPECT_NEAR(static_cast<double>(fine.F.rows()) / coarse.F.rows(), expected, 0.2 * expected);
}

TEST(CadTriangleSize, FollowsTheQuadEdgeNeverCoarserThanTheDefault) {
  const double area = 6;
  const double default_edge = std::sqrt(4 * area / (std::sqrt(3.0) * kDefaultCadTriangles));
  EXPECT_NEAR(cad_triangle_size(area, {}), default_edge, 1e-12);
  EXPECT_NEAR(area / (std::sqrt(3.0) / 4 * default_edge * default_edge), kDefaultCadTriangles, 1e-6);
  EXPECT_NEAR(cad_triangle_size(area, {1.0, 0}), default_edge, 1e-12);   // coarse quads: still the default
  EXPECT_NEAR(cad_triangle_size(area, {0.02, 0}), 0.02 / kCadTrianglesPerQuadEdge, 1e-12);
  EXPECT_NEAR(cad_triangle_size(area, {0, 60000}), std::sqrt(area / 60000) / kCadTrianglesPerQuadEdge, 1e-12);
  EXPECT_NEAR(cad_triangle_size(area, {0, 100}), default_edge, 1e-12);
}

TEST(CadTriangleSize, RefusesTooManyTrianglesAndBadSizes) {
  EXPECT_TRUE(mentions_all(input_error_message([] { cad_triangle_size(6, {1e-4, 0}); }),
                           {"more than 2000000", "--size"}));
  EXPECT_NO_THROW(cad_triangle_size(6, {0, 100000}));
  EXPECT_THROW(cad_triangle_size(6, {0, 10000000}), InputError);
  EXPECT_THROW(cad_triangle_size(6, {0.1, 10}), InputError);
  EXPECT_THROW(cad_triangle_size(6, {-1, 0}), InputError);
  EXPECT_THROW(cad_triangle_size(0, {}), InputError);
  EXPECT_THROW(cad_triangle_size(std::nan(""), {}), InputError);
}

TEST(ReadCad, RecognizesCadExtensions) {
  for (const char* p : {"a.step", "a.STP", "a.iges", "a.igs", "a.brep", "a.geo", "dir.x/A.Step"}) EXPECT_TRUE(is_cad_path(p)) << p;
  for (const char* p : {"a.obj", "a.msh", "a.json", "step", "a.geo.obj"}) EXPECT_FALSE(is_cad_path(p)) << p;
}

/// The InputError message of reading `text` saved as `name`, "" when none is thrown.
std::string refusal(const std::string& name, const std::string& text) {
  const std::string path = write_model(name, text);
  return input_error_message([&] { read_cad(path); });
}

TEST(ReadCad, RefusesBadFilesNamingTheFileAndTheEntity) {
  const std::string step = read_text(example("bracket.step"));
  EXPECT_TRUE(mentions_all(refusal("cut.step", step.substr(0, step.size() / 2)), {"cut.step", "truncated"}));
  EXPECT_TRUE(mentions_all(refusal("text.step", "hello, not a model\n"), {"text.step", "not a STEP file"}));
  EXPECT_TRUE(mentions_all(refusal("text.iges", "hello\n"), {"text.iges", "IGES"}));
  EXPECT_TRUE(mentions_all(refusal("text.brep", "hello\n"), {"text.brep", "BRep"}));
  EXPECT_TRUE(mentions_all(refusal("syntax.geo", "Point(1) = {0, 0, 0};\nx = ;\n"), {"syntax.geo", "line 2"}));
  EXPECT_TRUE(mentions_all(refusal("empty.geo", "// nothing\n"), {"empty.geo", "empty"}));
  EXPECT_TRUE(mentions_all(refusal("empty.step", ""), {"empty.step"}));
  EXPECT_TRUE(mentions_all(refusal("wire.geo", "Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Line(1) = {1, 2};\n"),
                           {"wire.geo", "no surfaces"}));
  // A self-intersecting boundary (a bow tie): Gmsh cannot mesh surface 1.
  EXPECT_TRUE(mentions_all(refusal("bowtie.geo", "Point(1) = {0, 0, 0}; Point(2) = {1, 1, 0}; Point(3) = {1, 0, 0};\n"
                                                 "Point(4) = {0, 1, 0}; Line(1) = {1, 2}; Line(2) = {2, 3};\n"
                                                 "Line(3) = {3, 4}; Line(4) = {4, 1}; Curve Loop(1) = {1, 2, 3, 4};\n"
                                                 "Plane Surface(1) = {1};\n"),
                           {"bowtie.geo", "could not mesh", "surface 1"}));
  EXPECT_TRUE(mentions_all(input_error_message([] { read_cad("/nonexistent/part.step"); }), {"/nonexistent/part.step"}));
}

TEST(ReadCad, GmshIsUsableAfterEveryRefusal) {
  EXPECT_FALSE(refusal("text.step", "hello\n").empty());
  EXPECT_FALSE(refusal("syntax.geo", "x = ;\n").empty());
  const CadMesh box = read_cad(write_model("box.geo", kUnitBoxGeo));
  EXPECT_EQ(box.surfaces.size(), 6u);   // no model left over from the failed reads
  DomainSpec square;
  square.outer.resize(4, 2);
  square.outer << 0, 0, 1, 0, 1, 1, 0, 1;
  square.target_vertices = 200;
  EXPECT_GT(triangulate_domain(square).F.rows(), 100);   // the domain triangulation shares the session
}

}  // namespace
}  // namespace rq::test
