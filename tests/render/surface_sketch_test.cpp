// PNG sketches of 3D meshes: decoded size, faces where the view puts them, shading, painter's
// order, red marks, and refusals that leave no file. Pixel positions are re-derived here from
// kSketchView alone.
#include "ricciquad/render/surface_sketch.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>

#include "picture_checks.h"
#include "ricciquad/core/error.h"
#include "ricciquad/mesh/generators.h"
#include "ricciquad/render/planar_picture.h"
#include "test_support.h"

namespace rq::test {
namespace {

namespace fs = std::filesystem;

/// The pixel of p in a sketch of V `width` pixels wide, and the sketch's height, re-derived:
/// orthographic along kSketchView with +z up, the projected bounding box centred and spanning
/// the width less kMargin on each side.
Eigen::Vector2d expected_pixel(const Eigen::MatrixXd& V, const Eigen::Vector3d& p, int width, int* height = nullptr) {
  const Eigen::Vector3d d = Eigen::Vector3d(kSketchView[0], kSketchView[1], kSketchView[2]).normalized();
  const Eigen::Vector3d up = (Eigen::Vector3d::UnitZ() - d.z() * d).normalized(), right = up.cross(d);
  const Eigen::VectorXd x = V * right, y = V * up;
  const double scale = (1 - 2 * kMargin) * width / (x.maxCoeff() - x.minCoeff());
  const int h = static_cast<int>(std::round(scale * (y.maxCoeff() - y.minCoeff()) + 2 * kMargin * width));
  if (height) *height = h;
  return {width / 2.0 + scale * (p.dot(right) - (x.maxCoeff() + x.minCoeff()) / 2),
          h / 2.0 - scale * (p.dot(up) - (y.maxCoeff() + y.minCoeff()) / 2)};
}

bool red(const Rgb& c) { return c.r > 180 && c.g < 80 && c.b < 80; }
bool white(const Rgb& c) { return same(c, kBackgroundColour); }

/// The sketch of a mesh, written to a fresh folder and decoded.
Image sketch(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const std::vector<int>& marked, int width) {
  const std::string path = temp_dir() + "/sketch.png";
  write_surface_sketch_png(V, F, marked, path, width);
  return read_png(path);
}

TEST(WriteSurfaceSketchPng, UnitCubeOfQuadsShowsThreeShadedFacesAndAMark) {
  Eigen::MatrixXd V(8, 3);
  for (int i = 0; i < 8; ++i) V.row(i) << (i & 1), ((i >> 1) & 1), ((i >> 2) & 1);   // vertex i = bits (x, y, z)
  Eigen::MatrixXi Q(6, 4);
  Q << 0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4, 2, 6, 7, 3, 0, 4, 6, 2, 1, 3, 7, 5;   // −z +z −y +y −x +x
  const Image image = sketch(V, Q, {5}, 300);   // vertex 5 = (1, 0, 1), nearest the viewer
  int height = 0;
  expected_pixel(V, V.row(0), 300, &height);
  ASSERT_TRUE(image.ok && image.width == 300 && image.height == height) << image.width << "×" << image.height;
  EXPECT_TRUE(white(image.pixel(0, 0)) && white(image.pixel(299, height - 1)));
  const Rgb top = image.pixel_at(expected_pixel(V, {0.5, 0.5, 1}, 300));
  const Rgb front = image.pixel_at(expected_pixel(V, {0.5, 0, 0.5}, 300));
  const Rgb side = image.pixel_at(expected_pixel(V, {1, 0.5, 0.5}, 300));
  for (const Rgb& c : {top, front, side}) EXPECT_FALSE(white(c) || red(c)) << c.r << " " << c.g << " " << c.b;
  EXPECT_FALSE(same(top, front) || same(top, side) || same(front, side)) << "each face its own Lambert shade";
  EXPECT_TRUE(red(image.pixel_at(expected_pixel(V, V.row(5), 300))));
}

TEST(WriteSurfaceSketchPng, PlanarGridIsSeenFromAboveWithItsMarkedCentre) {
  const TriangleArrays grid = grid_rectangle(2, 2, 2, 2);
  int centre = 0;
  (grid.V.rowwise() - Eigen::RowVector3d(1, 1, 0)).rowwise().norm().minCoeff(&centre);
  const Image image = sketch(grid.V, grid.F, {centre}, 200);
  int height = 0;
  expected_pixel(grid.V, grid.V.row(0), 200, &height);
  ASSERT_TRUE(image.ok && image.width == 200 && image.height == height) << image.width << "×" << image.height;
  EXPECT_LT(height, 200) << "a square seen at a tilt is wider than tall";
  EXPECT_FALSE(white(image.pixel_at(expected_pixel(grid.V, (grid.V.row(grid.F(0, 0)) + grid.V.row(grid.F(0, 1)) +
                                                            grid.V.row(grid.F(0, 2))) / 3, 200))));
  EXPECT_TRUE(red(image.pixel_at(expected_pixel(grid.V, grid.V.row(centre), 200))));
}

TEST(WriteSurfaceSketchPng, ANearerFaceCoversAFartherOneWhateverTheirOrder) {
  Eigen::MatrixXd V(8, 3);
  V << 0.25, 0.25, 1, 0.75, 0.25, 1, 0.75, 0.75, 1, 0.25, 0.75, 1,   // near: level, above
      0, 0, -2, 1, 0, -2, 1, 2, 0, 0, 2, 0;                           // far: tilted, below
  // The near face first: drawn in this order it would be hidden.
  const Image image = sketch(V, Eigen::MatrixXi{{0, 1, 2, 3}, {4, 5, 6, 7}}, {}, 240);
  // The view rays through these points meet the near face only, both faces, the far face only.
  const Rgb near = image.pixel_at(expected_pixel(V, {0.3, 0.3, 1}, 240));
  const Rgb both = image.pixel_at(expected_pixel(V, {0.5, 0.5, 1}, 240));
  const Rgb far = image.pixel_at(expected_pixel(V, {0.5, 1, -1}, 240));
  EXPECT_TRUE(same(both, near));
  EXPECT_FALSE(white(far) || same(far, near)) << "tilted faces shade differently";
}

TEST(WriteSurfaceSketchPng, AFaceSeenEdgeOnIsAtLeastTheSmallestHeight) {
  const Eigen::Vector3d d(kSketchView[0], kSketchView[1], kSketchView[2]);
  const Eigen::MatrixXd V{{0, 0, 0}, {d.x(), d.y(), d.z()}, {d.y(), -d.x(), 0}};   // spans the view and the x axis
  EXPECT_EQ(sketch(V, Eigen::MatrixXi{{0, 1, 2}}, {}, 100).height, kMinPngWidth);
}

TEST(WriteSurfaceSketchPng, BadInputsAreRefusedAndLeaveNoFile) {
  const Eigen::MatrixXd V = Eigen::MatrixXd::Identity(3, 3);
  const Eigen::MatrixXi F{{0, 1, 2}};
  Eigen::MatrixXd nan_V = V, inf_V = V;
  nan_V(2, 1) = std::nan("");
  inf_V(0, 2) = HUGE_VAL;
  const std::string dir = temp_dir();
  const auto refuse = [&](const Eigen::MatrixXd& v, const Eigen::MatrixXi& f, const std::vector<int>& marked,
                          int width, const std::string& why) {
    EXPECT_NE(input_error_message([&] { write_surface_sketch_png(v, f, marked, dir + "/bad.png", width); }), "")
        << why;
  };
  refuse(V, F, {}, kMinPngWidth - 1, "too narrow");
  refuse(V, F, {}, kMaxPngSide + 1, "too wide");
  refuse(nan_V, F, {}, 100, "NaN");
  refuse(inf_V, F, {}, 100, "infinity");
  refuse(V, F.leftCols(2), {}, 100, "two columns");
  refuse(V, Eigen::MatrixXi{{0, 1, 3}}, {}, 100, "index past the end");
  refuse(V, Eigen::MatrixXi{{0, -1, 2}}, {}, 100, "negative index");
  refuse(V, F, {3}, 100, "marked past the end");
  refuse(V, F, {-1}, 100, "marked negative");
  refuse(V, Eigen::MatrixXi(0, 3), {}, 100, "no faces");
  refuse(Eigen::MatrixXd::Ones(3, 3), Eigen::MatrixXi{{0, 1, 2}}, {}, 100, "one point");
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace rq::test
