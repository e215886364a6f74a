// Checkerboard of the seamless map: every triangle clipped to the uv squares it meets.
#include "ricciquad/render/planar_checkerboard.h"

#include <cairo.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "ricciquad/core/error.h"
#include "ricciquad/render/planar_paths.h"
#include "ricciquad/render/planar_polygon_clip.h"
#include "ricciquad/render/planar_scene_check.h"
#include "ricciquad/render/planar_style.h"

namespace rq {
namespace {

/// The uv corners of face f.
std::vector<Eigen::Vector2d> uv_triangle(const Scene& scene, int f) {
  return {scene.uv.row(3 * f).transpose(), scene.uv.row(3 * f + 1).transpose(), scene.uv.row(3 * f + 2).transpose()};
}

/// Throws InputError unless the board has at most kMaxCheckerPieces pieces and its square
/// indices fit comfortably in integers.
void require_drawable_board(const Scene& scene) {
  const double s = scene.checker_size;
  double pieces = 0;
  for (int f = 0; f < scene.F.rows(); ++f) {
    const Eigen::Matrix<double, 3, 2> corners = scene.uv.middleRows<3>(3 * f);
    const Eigen::Vector2d lo = corners.colwise().minCoeff() / s, hi = corners.colwise().maxCoeff() / s;
    if (std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff()) > 1e12)
      throw InputError("picture: the uv map reaches " + message_number(corners.cwiseAbs().maxCoeff()) +
                       ", more than 1e12 checker squares from the origin; draw without checkerboard");
    pieces += (std::floor(hi.x()) - std::floor(lo.x()) + 1) * (std::floor(hi.y()) - std::floor(lo.y()) + 1);
  }
  if (pieces > kMaxCheckerPieces)
    throw InputError("picture: the checkerboard would have " + std::to_string(static_cast<long long>(pieces)) +
                     " pieces (checker size " + message_number(s) + " in uv), more than can be drawn; use a larger "
                     "quad size, or leave checkerboard out of --draw");
}

/// Adds the dark squares of face f, clipped to the face and mapped into the picture.
void add_dark_pieces(cairo_t* cr, const PlanarFrame& frame, const Scene& scene, int f) {
  const std::vector<Eigen::Vector2d> uv = uv_triangle(scene, f);
  Eigen::Matrix2d uv_edges, picture_edges;
  uv_edges << uv[1] - uv[0], uv[2] - uv[0];
  const Eigen::Vector2d origin = frame.to_picture(scene.V.row(scene.F(f, 0)).transpose());
  picture_edges << frame.to_picture(scene.V.row(scene.F(f, 1)).transpose()) - origin,
      frame.to_picture(scene.V.row(scene.F(f, 2)).transpose()) - origin;
  const double det = uv_edges.determinant();
  if (!(std::abs(det) > 1e-12 * uv_edges.col(0).norm() * uv_edges.col(1).norm())) return;   // no affine map
  const Eigen::Matrix2d uv_to_picture = picture_edges * uv_edges.inverse();

  const double s = scene.checker_size;
  const Eigen::Vector2d lo = uv[0].cwiseMin(uv[1]).cwiseMin(uv[2]) / s;
  const Eigen::Vector2d hi = uv[0].cwiseMax(uv[1]).cwiseMax(uv[2]) / s;
  for (long long i = static_cast<long long>(std::floor(lo.x())); i <= static_cast<long long>(std::floor(hi.x())); ++i)
    for (long long j = static_cast<long long>(std::floor(lo.y())); j <= static_cast<long long>(std::floor(hi.y()));
         ++j) {
      if (((i + j) & 1) == 0) continue;   // light squares show the background fill
      const std::vector<Eigen::Vector2d> piece =
          clip_to_box(uv, Eigen::Vector2d(i * s, j * s), Eigen::Vector2d((i + 1) * s, (j + 1) * s));
      if (piece.size() < 3) continue;
      std::vector<Eigen::Vector2d> picture;
      for (const Eigen::Vector2d& p : piece) picture.push_back(origin + uv_to_picture * (p - uv[0]));
      add_polygon(cr, picture);
    }
}

}  // namespace

bool has_checkerboard(const Scene& scene) { return scene.uv.rows() > 0 && scene.checker_size > 0; }

void draw_checkerboard(cairo_t* cr, const PlanarFrame& frame, const Scene& scene) {
  require_drawable_board(scene);
  cairo_new_path(cr);
  for (int f = 0; f < scene.F.rows(); ++f) {
    std::vector<Eigen::Vector2d> triangle;
    for (int k = 0; k < 3; ++k) triangle.push_back(frame.to_picture(scene.V.row(scene.F(f, k)).transpose()));
    add_polygon(cr, triangle);
  }
  fill_path(cr, kCheckerLightColour);
  for (int f = 0; f < scene.F.rows(); ++f) add_dark_pieces(cr, frame, scene, f);
  fill_path(cr, kCheckerDarkColour);
}

}  // namespace rq
