// Pictures of a result (docs/design.md §11): which files to draw, which layers, and writing them.
#pragma once
#include <Eigen/Core>
#include <string>

#include "ricciquad/render/scene.h"

namespace rq {

/// The pictures a command writes: empty paths are not written.
struct PictureRequest {
  std::string svg, png, html;
  SceneLayers layers;
  int png_width = 1600;
};

/// True when the request names at least one picture file.
bool wants_pictures(const PictureRequest& request);

/// The layers named in a comma-separated --draw list of checkerboard, cross_field, cones,
/// skeleton, quads (or `all`); every other layer is off. Throws InputError naming a word that
/// is none of these, and the valid ones.
SceneLayers parse_layers(const std::string& list);

/// Checks a request before the pipeline runs, so a long run is not wasted: an SVG needs planar
/// input points #V×3 (require_planar), a PNG of a surface needs Chromium (find_chromium), and
/// each picture's folder must exist. Throws InputError saying what to change.
void require_picture_request(const PictureRequest& request, const Eigen::MatrixXd& input_V);

/// Writes the requested pictures, each atomically: the SVG and, for a planar scene, the PNG with
/// cairo (write_planar_svg, write_planar_png); the 3D page (write_html_view) and, for a surface,
/// the PNG as Chromium's screenshot of that page (render_html_png, width × ¾ width; a temporary
/// page when no --html is asked for). When one fails, the ones already written are removed.
void write_pictures(const Scene& scene, const PictureRequest& request);

}  // namespace rq
