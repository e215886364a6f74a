// Crosses of the map's cross field on an even grid of picture points.
#include "ricciquad/render/planar_cross_field.h"

#include <cairo.h>

#include <Eigen/Dense>
#include <cmath>
#include <map>
#include <utility>

#include "ricciquad/render/planar_paths.h"
#include "ricciquad/render/planar_style.h"

namespace rq {
namespace {

/// The face's u direction in picture coordinates (y down), or zero when it has none.
Eigen::Vector2d picture_direction(const Scene& scene, int f) {
  const Eigen::Vector2d direction(scene.cross_field(f, 0), -scene.cross_field(f, 1));
  return direction.norm() > 1e-9 ? Eigen::Vector2d(direction.normalized()) : Eigen::Vector2d::Zero();
}

/// True when p lies in the closed triangle a, b, c (either orientation).
bool inside_triangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                     const Eigen::Vector2d& c) {
  auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double d1 = cross(b - a, p - a), d2 = cross(c - b, p - b), d3 = cross(a - c, p - c);
  return (d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0);
}

}  // namespace

std::vector<CrossSite> cross_field_sites(const PlanarFrame& frame, const Scene& scene) {
  const double cell = frame.size(kCrossSpacing);
  std::map<std::pair<long long, long long>, CrossSite> sites;   // (row, column) → site
  for (int f = 0; f < scene.cross_field.rows(); ++f) {
    if (picture_direction(scene, f).isZero()) continue;
    Eigen::Matrix<double, 2, 3> corners;
    for (int k = 0; k < 3; ++k) corners.col(k) = frame.to_picture(scene.V.row(scene.F(f, k)).transpose());
    const Eigen::Vector2d lo = (corners.rowwise().minCoeff() / cell).array().floor();
    const Eigen::Vector2d hi = (corners.rowwise().maxCoeff() / cell).array().floor();
    for (auto row = static_cast<long long>(lo.y()); row <= static_cast<long long>(hi.y()); ++row)
      for (auto column = static_cast<long long>(lo.x()); column <= static_cast<long long>(hi.x()); ++column) {
        const Eigen::Vector2d centre = cell * Eigen::Vector2d(column + 0.5, row + 0.5);
        if (inside_triangle(centre, corners.col(0), corners.col(1), corners.col(2)))
          sites.try_emplace({row, column}, CrossSite{centre, f});
      }
  }
  std::vector<CrossSite> ordered;
  for (const auto& [key, site] : sites) ordered.push_back(site);
  return ordered;
}

void draw_cross_field(cairo_t* cr, const PlanarFrame& frame, const Scene& scene) {
  const double arm = 0.3 * frame.size(kCrossSpacing);
  cairo_new_path(cr);
  for (const CrossSite& site : cross_field_sites(frame, scene)) {
    const Eigen::Vector2d u = arm * picture_direction(scene, site.face);
    const Eigen::Vector2d v(-u.y(), u.x());   // the quarter turn
    add_polyline(cr, {site.centre - u, site.centre + u});
    add_polyline(cr, {site.centre - v, site.centre + v});
  }
  stroke_path(cr, kCrossFieldColour, frame.size(kCrossFieldWidth));
}

}  // namespace rq
