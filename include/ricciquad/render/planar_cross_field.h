// The cross field of a seamless map, drawn as short crosses on a planar picture (docs/design.md §11).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "ricciquad/render/planar_frame.h"
#include "ricciquad/render/scene.h"

typedef struct _cairo cairo_t;

namespace rq {

/// Where a cross is drawn: a picture point and the face whose direction it shows.
struct CrossSite {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();   // picture coordinates
  int face = -1;
};

/// The crosses on an even grid: the centre of every square picture cell of side kCrossSpacing
/// of the picture's larger side that lies in a face with a non-zero direction (the first such
/// face by index), in the order of the cells (row by row).
std::vector<CrossSite> cross_field_sites(const PlanarFrame& frame, const Scene& scene);

/// Draws at every site a cross along the face's u direction and its quarter turn (the cross
/// field the seamless map induces, Chen et al. 2017 §4), each arm 0.3 cell long.
void draw_cross_field(cairo_t* cr, const PlanarFrame& frame, const Scene& scene);

}  // namespace rq
