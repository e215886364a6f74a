// Planar pictures of a scene as SVG or PNG files, drawn with cairo (docs/design.md §11).
#pragma once
#include <string>

#include "ricciquad/render/planar_frame.h"
#include "ricciquad/render/scene.h"

typedef struct _cairo cairo_t;

namespace rq {

/// Width of an SVG picture in user units (pixels); its height follows the aspect ratio.
inline constexpr double kSvgWidth = 800;
/// Largest side of a PNG picture in pixels.
inline constexpr int kMaxPngSide = 16384;
/// Smallest PNG width in pixels.
inline constexpr int kMinPngWidth = 16;

/// Paints the picture on `cr`: white background, then the layers that are on in `layers` and
/// present in `scene` — checkerboard, quad edges, the boundary outline (always), skeleton,
/// cross field, cones — each drawn by its planar_* function. Throws rq::Error when cairo fails.
void draw_planar_scene(cairo_t* cr, const PlanarFrame& frame, const Scene& scene, const SceneLayers& layers);

/// Writes the picture of a planar scene as an SVG file kSvgWidth wide (cairo's SVG surface),
/// atomically. Throws InputError unless require_planar_scene accepts the scene, or when the
/// file cannot be written.
void write_planar_svg(const Scene& scene, const SceneLayers& layers, const std::string& path);

/// Writes the picture of a planar scene as a PNG file `width_px` pixels wide (cairo's image
/// surface), atomically. Throws InputError as write_planar_svg, and when the width is outside
/// [kMinPngWidth, kMaxPngSide] or the height would exceed kMaxPngSide.
void write_planar_png(const Scene& scene, const SceneLayers& layers, const std::string& path, int width_px);

}  // namespace rq
