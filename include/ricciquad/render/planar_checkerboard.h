// The checkerboard of a seamless map, drawn on a planar surface (docs/design.md §11).
#pragma once
#include "ricciquad/render/planar_frame.h"
#include "ricciquad/render/scene.h"

typedef struct _cairo cairo_t;

namespace rq {

/// Most (triangle, square) pieces one checkerboard may have; more is refused with InputError.
inline constexpr double kMaxCheckerPieces = 4e6;

/// True when the scene has a checkerboard to draw: a uv map and a positive checker size.
bool has_checkerboard(const Scene& scene);

/// Fills every triangle with the squares of side checker_size of its uv map, mapped affinely
/// uv → xy (the paper's "checker board" pictures of the holomorphic quartic differential,
/// Chen et al. 2017): square (i, j) is dark when i + j is odd. Each triangle is clipped to each
/// square it meets (clip_to_box) and all pieces are filled as one path, so no seam shows between
/// triangles. Throws InputError when the board would have more than kMaxCheckerPieces pieces.
void draw_checkerboard(cairo_t* cr, const PlanarFrame& frame, const Scene& scene);

}  // namespace rq
