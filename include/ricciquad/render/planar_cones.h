// Cones and boundary corners drawn as dots coloured by valence on a planar picture (docs/design.md §11).
#pragma once
#include "ricciquad/render/planar_frame.h"
#include "ricciquad/render/scene.h"

typedef struct _cairo cairo_t;

namespace rq {

/// Draws every cone and boundary corner of the scene as a dot of radius kConeRadius in its
/// valence_colour, outlined in white so it shows on any layer.
void draw_cones(cairo_t* cr, const PlanarFrame& frame, const Scene& scene);

}  // namespace rq
