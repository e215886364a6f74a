// Path building and painting on a cairo context, shared by the planar layers (docs/design.md §11).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "ricciquad/render/planar_style.h"

typedef struct _cairo cairo_t;

namespace rq {

/// Adds the closed polygon (picture coordinates) to the current path, counter-clockwise on
/// screen whatever its given order, so abutting pieces filled together with the nonzero rule
/// leave no seam.
void add_polygon(cairo_t* cr, const std::vector<Eigen::Vector2d>& polygon);

/// Adds the open polyline (picture coordinates) to the current path.
void add_polyline(cairo_t* cr, const std::vector<Eigen::Vector2d>& polyline);

/// Adds a closed circle (picture coordinates) to the current path.
void add_circle(cairo_t* cr, const Eigen::Vector2d& centre, double radius);

/// Fills the current path with `colour` (nonzero rule) and clears it.
void fill_path(cairo_t* cr, const Rgb& colour);

/// Strokes the current path with `colour` at `width` picture units (round caps and joins) and clears it.
void stroke_path(cairo_t* cr, const Rgb& colour, double width);

}  // namespace rq
