// SVG and PNG files of a planar scene, drawn layer by layer with cairo.
#include "ricciquad/render/planar_picture.h"

#include <cairo-svg.h>
#include <cairo.h>

#include <ostream>

#include "ricciquad/core/error.h"
#include "ricciquad/io/write_mesh.h"
#include "ricciquad/render/planar_checkerboard.h"
#include "ricciquad/render/planar_cones.h"
#include "ricciquad/render/planar_cross_field.h"
#include "ricciquad/render/planar_scene_check.h"
#include "ricciquad/render/planar_strokes.h"
#include "ricciquad/render/planar_style.h"
#include "cairo_files.h"

namespace rq {

void draw_planar_scene(cairo_t* cr, const PlanarFrame& frame, const Scene& scene, const SceneLayers& layers) {
  cairo_set_source_rgb(cr, kBackgroundColour.r / 255.0, kBackgroundColour.g / 255.0, kBackgroundColour.b / 255.0);
  cairo_paint(cr);
  if (layers.checkerboard && has_checkerboard(scene)) draw_checkerboard(cr, frame, scene);
  if (layers.quads && scene.quad_Q.rows() > 0) draw_quad_edges(cr, frame, scene);
  draw_boundary(cr, frame, scene);
  if (layers.skeleton && !scene.skeleton.empty()) draw_skeleton(cr, frame, scene);
  if (layers.cross_field && scene.cross_field.rows() > 0) draw_cross_field(cr, frame, scene);
  if (layers.cones && !scene.cones.empty()) draw_cones(cr, frame, scene);
  require_cairo_success(cairo_status(cr), "drawing");
}

void write_planar_svg(const Scene& scene, const SceneLayers& layers, const std::string& path) {
  require_planar_scene(scene);
  const PlanarFrame frame = planar_frame(scene, kSvgWidth);
  write_file_atomically(path, [&](std::ostream& out) {
    SurfacePointer surface(cairo_svg_surface_create_for_stream(write_to_stream, &out, frame.width, frame.height),
                           cairo_surface_destroy);
    cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PX);
    {
      ContextPointer cr(cairo_create(surface.get()), cairo_destroy);
      draw_planar_scene(cr.get(), frame, scene, layers);
    }
    cairo_surface_finish(surface.get());
    require_cairo_success(cairo_surface_status(surface.get()), "writing " + path);
  });
}

void write_planar_png(const Scene& scene, const SceneLayers& layers, const std::string& path, int width_px) {
  if (width_px < kMinPngWidth || width_px > kMaxPngSide)
    throw InputError("picture: the PNG width must be " + std::to_string(kMinPngWidth) + " to " +
                     std::to_string(kMaxPngSide) + " pixels, got " + std::to_string(width_px) + " (--png-width)");
  require_planar_scene(scene);
  const PlanarFrame frame = planar_frame(scene, width_px);
  if (frame.height > kMaxPngSide)
    throw InputError("picture: the PNG would be " + std::to_string(width_px) + "×" +
                     std::to_string(static_cast<long long>(frame.height)) + " pixels (the domain is tall); use a "
                     "smaller --png-width");
  write_png_file(path, width_px, static_cast<int>(frame.height),
                 [&](cairo_t* cr) { draw_planar_scene(cr, frame, scene, layers); });
}

}  // namespace rq
