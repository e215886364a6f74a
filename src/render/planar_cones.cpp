// Valence-coloured dots for the cones and corners.
#include "ricciquad/render/planar_cones.h"

#include "ricciquad/render/planar_paths.h"
#include "ricciquad/render/planar_style.h"

namespace rq {

void draw_cones(cairo_t* cr, const PlanarFrame& frame, const Scene& scene) {
  const double radius = frame.size(kConeRadius);
  for (const SceneCone& cone : scene.cones) {
    const Eigen::Vector2d centre = frame.to_picture(cone.position);
    add_circle(cr, centre, radius);
    fill_path(cr, valence_colour(cone.valence));
    add_circle(cr, centre, radius);
    stroke_path(cr, kConeOutlineColour, frame.size(kConeOutlineWidth));
  }
}

}  // namespace rq
