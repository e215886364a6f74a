// Writers: bit-exact round trips through the readers (OBJ/OFF/PLY, triangles and quads), uv and
// polyline OBJ, and refusals (non-finite values, bad shapes, unknown extension, missing folder).
#include "ricciquad/io/write_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>

#include "ricciquad/core/error.h"
#include "ricciquad/io/read_mesh.h"
#include "test_support.h"

namespace rq {
namespace {

namespace fs = std::filesystem;

/// Positions that stress printing: random doubles over many magnitudes, -0, subnormals, extremes.
Eigen::MatrixXd awkward_positions(int n) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-300, 300);
  Eigen::MatrixXd V(n, 3);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) V(i, k) = std::ldexp(mantissa(rng), exponent(rng) / 10);
  V.row(0) << -0.0, 0.1, 1.0 / 3.0;
  V.row(1) << std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max(),
      -std::numeric_limits<double>::min();
  return V;
}

Eigen::MatrixXi faces_of(int n_vertices, int k) {
  Eigen::MatrixXi F(n_vertices - k + 1, k);
  for (int f = 0; f < F.rows(); ++f)
    for (int j = 0; j < k; ++j) F(f, j) = (f + j * 3) % n_vertices;
  return F;
}

void expect_bit_exact(const Eigen::MatrixXd& expected, const Eigen::MatrixXd& got) {
  ASSERT_EQ(got.rows(), expected.rows());
  ASSERT_EQ(got.cols(), expected.cols());
  for (Eigen::Index i = 0; i < expected.size(); ++i)
    ASSERT_EQ(std::memcmp(&expected.data()[i], &got.data()[i], sizeof(double)), 0)
        << "entry " << i << ": " << expected.data()[i];
}

void expect_same_faces(const Eigen::MatrixXi& F, const PolygonSoup& soup) {
  ASSERT_EQ(static_cast<Eigen::Index>(soup.faces.size()), F.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    ASSERT_EQ(static_cast<Eigen::Index>(soup.faces[f].size()), F.cols());
    for (Eigen::Index j = 0; j < F.cols(); ++j) ASSERT_EQ(soup.faces[f][j], F(f, j));
  }
}

std::string write_error(const std::string& path, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) { return test::input_error_message([&] { write_mesh(path, V, F); }); }

TEST(WriteMesh, RoundTripsAreBitExactForTrianglesAndQuads) {
  const std::string dir = test::temp_dir();
  const Eigen::MatrixXd V = awkward_positions(200);
  for (int k : {3, 4})
    for (const char* extension : {".obj", ".off", ".ply"}) {
      SCOPED_TRACE(std::string(extension) + " k=" + std::to_string(k));
      const std::string path = dir + "/mesh" + std::to_string(k) + extension;
      const Eigen::MatrixXi F = faces_of(200, k);
      write_mesh(path, V, F);
      const PolygonSoup soup = read_mesh(path);
      expect_bit_exact(V, soup.V);
      expect_same_faces(F, soup);
    }
}

TEST(WriteMesh, EverySharedTriangleMeshRoundTrips) {
  const std::string dir = test::temp_dir();
  int tested = 0;
  for (const std::string& name : test::shared_mesh_names()) {
    const PolygonSoup original = read_mesh(test::shared_mesh(name));
    bool triangles = true;
    for (const auto& face : original.faces) triangles = triangles && face.size() == 3;
    if (!triangles) continue;  // double-torus-example.off has quads and n-gons
    Eigen::MatrixXi F(original.faces.size(), 3);
    for (std::size_t f = 0; f < original.faces.size(); ++f)
      for (int j = 0; j < 3; ++j) F(f, j) = original.faces[f][j];
    for (const char* extension : {".obj", ".off", ".ply"}) {
      SCOPED_TRACE(name + " as " + extension);
      const std::string path = dir + "/again" + extension;
      write_mesh(path, original.V, F);
      const PolygonSoup again = read_mesh(path);
      expect_bit_exact(original.V, again.V);
      expect_same_faces(F, again);
    }
    ++tested;
  }
  EXPECT_EQ(tested, static_cast<int>(test::shared_mesh_names().size()) - 1);
}

TEST(WriteMesh, RefusesNonFiniteValuesBeforeWritingAnything) {
  const std::string dir = test::temp_dir(), path = dir + "/m.obj";
  Eigen::MatrixXd V = awkward_positions(10);
  V(4, 1) = std::nan("");
  EXPECT_EQ(write_error(path, V, faces_of(10, 3)),
            "cannot write " + path + ": vertex 4 has a non-finite value; nothing was written");
  V(4, 1) = std::numeric_limits<double>::infinity();
  test::write_text(path, "previous");
  EXPECT_THROW(write_mesh(path, V, faces_of(10, 3)), InputError);
  EXPECT_EQ(test::read_text(path), "previous");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(WriteMesh, RefusesBadShapesAndExtensions) {
  const std::string dir = test::temp_dir();
  const Eigen::MatrixXd V = awkward_positions(5);
  EXPECT_EQ(write_error(dir + "/m.stl", V, faces_of(5, 3)),
            "cannot write " + dir + "/m.stl: unknown extension .stl (use .obj .off .ply .msh .vtk .vtu .inp)");
  EXPECT_EQ(write_error(dir + "/m.obj", V, faces_of(5, 5)),
            "cannot write " + dir + "/m.obj: faces must be triangles or quads (#F×3 or #F×4), got #F×5");
  Eigen::MatrixXi F = faces_of(5, 3);
  F(1, 2) = 5;
  EXPECT_EQ(write_error(dir + "/m.off", V, F),
            "cannot write " + dir + "/m.off: face 1 refers to vertex 5, but there are 5 vertices");
  EXPECT_EQ(write_error(dir + "/m.off", Eigen::MatrixXd::Zero(5, 2), faces_of(5, 3)),
            "cannot write " + dir + "/m.off: vertex values must have 3 columns, got 2");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 0);
}

TEST(WriteMesh, MissingFolderIsAnInputError) {
  const std::string path = test::temp_dir() + "/absent/m.obj";
  EXPECT_THROW(write_mesh(path, awkward_positions(5), faces_of(5, 3)), InputError);
}

TEST(WriteObjWithUv, WritesOneTextureCoordinatePerCorner) {
  Eigen::MatrixXd V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  Eigen::MatrixXd uv(6, 2);
  uv << 0, 0, 1, 0, 1, 1, 0, 0, 1, 1, 0, 1;
  uv(5, 0) = 0.1;
  const std::string path = test::temp_dir() + "/uv.obj";
  write_obj_with_uv(path, V, F, uv);
  EXPECT_EQ(test::read_text(path),
            "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 0\nvt 1 1\nvt 0.10000000000000001 1\n"
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
            "f 1/1 2/2 3/3\nf 1/4 3/5 4/6\n");
  const PolygonSoup soup = read_mesh(path);
  expect_bit_exact(V, soup.V);
  expect_same_faces(F, soup);
}

TEST(WriteObjWithUv, RefusesMismatchedOrNonFiniteUv) {
  const std::string path = test::temp_dir() + "/uv.obj";
  const Eigen::MatrixXd V = awkward_positions(5);
  const Eigen::MatrixXi F = faces_of(5, 3);
  Eigen::MatrixXd uv = Eigen::MatrixXd::Zero(F.rows() * 3, 2);
  uv(2, 1) = std::nan("");
  EXPECT_THROW(write_obj_with_uv(path, V, F, uv), InputError);
  EXPECT_THROW(write_obj_with_uv(path, V, F, Eigen::MatrixXd::Zero(4, 2)), InputError);
  EXPECT_FALSE(fs::exists(path));
}

TEST(WritePolylinesObj, WritesPointsThenLines) {
  Eigen::MatrixXd a(3, 3), b(2, 3);
  a << 0, 0, 0, 1, 0, 0, 1, 1, 0;
  b << 0, 0, 1, 0, 0, 2.5;
  const std::string path = test::temp_dir() + "/lines.obj";
  write_polylines_obj(path, {a, b});
  EXPECT_EQ(test::read_text(path), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 0 1\nv 0 0 2.5\nl 1 2 3\nl 4 5\n");
}

TEST(WritePolylinesObj, RefusesShortOrNonFinitePolylines) {
  const std::string path = test::temp_dir() + "/lines.obj";
  EXPECT_THROW(write_polylines_obj(path, {Eigen::MatrixXd::Zero(1, 3)}), InputError);
  Eigen::MatrixXd bad = Eigen::MatrixXd::Zero(2, 3);
  bad(1, 1) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(write_polylines_obj(path, {bad}), InputError);
  EXPECT_FALSE(fs::exists(path));
}

}  // namespace
}  // namespace rq
