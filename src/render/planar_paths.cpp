// Cairo path helpers of the planar pictures.
#include "ricciquad/render/planar_paths.h"

#include <cairo.h>

#include <cmath>

namespace rq {
namespace {

void set_colour(cairo_t* cr, const Rgb& colour) {
  cairo_set_source_rgb(cr, colour.r / 255.0, colour.g / 255.0, colour.b / 255.0);
}

/// Twice the signed area of the polygon in picture coordinates (y down: positive is clockwise on screen).
double twice_signed_area(const std::vector<Eigen::Vector2d>& polygon) {
  double area = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    area += a.x() * b.y() - a.y() * b.x();
  }
  return area;
}

}  // namespace

void add_polyline(cairo_t* cr, const std::vector<Eigen::Vector2d>& polyline) {
  for (std::size_t i = 0; i < polyline.size(); ++i) {
    if (i == 0)
      cairo_move_to(cr, polyline[i].x(), polyline[i].y());
    else
      cairo_line_to(cr, polyline[i].x(), polyline[i].y());
  }
}

void add_polygon(cairo_t* cr, const std::vector<Eigen::Vector2d>& polygon) {
  if (polygon.size() < 3) return;
  if (twice_signed_area(polygon) > 0)
    add_polyline(cr, {polygon.rbegin(), polygon.rend()});
  else
    add_polyline(cr, polygon);
  cairo_close_path(cr);
}

void add_circle(cairo_t* cr, const Eigen::Vector2d& centre, double radius) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, centre.x(), centre.y(), radius, 0, 2 * M_PI);
  cairo_close_path(cr);
}

void fill_path(cairo_t* cr, const Rgb& colour) {
  set_colour(cr, colour);
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
  cairo_fill(cr);
}

void stroke_path(cairo_t* cr, const Rgb& colour, double width) {
  set_colour(cr, colour);
  cairo_set_line_width(cr, width);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_stroke(cr);
}

}  // namespace rq
