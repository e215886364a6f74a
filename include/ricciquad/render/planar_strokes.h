// The line layers of a planar picture: quad edges, skeleton separatrices, input boundary (docs/design.md §11).
#pragma once
#include "ricciquad/render/planar_frame.h"
#include "ricciquad/render/scene.h"

typedef struct _cairo cairo_t;

namespace rq {

/// Strokes every edge of the quad mesh once, as thin dark lines.
void draw_quad_edges(cairo_t* cr, const PlanarFrame& frame, const Scene& scene);

/// Strokes the skeleton's separatrices in red, as the paper's figures draw them (Chen et al. 2017).
void draw_skeleton(cairo_t* cr, const PlanarFrame& frame, const Scene& scene);

/// Strokes every boundary loop of the surface as a dark outline.
void draw_boundary(cairo_t* cr, const PlanarFrame& frame, const Scene& scene);

}  // namespace rq
