// Small scenes and picture checks shared by the render, pictures and CLI tests (header-only;
// not a test file).
#pragma once
#include <cairo.h>

#include <Eigen/Core>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>

#include "ricciquad/render/planar_frame.h"
#include "ricciquad/render/planar_style.h"
#include "ricciquad/render/scene.h"

namespace rq::test {

/// A decoded or rendered RGB image.
struct Image {
  std::shared_ptr<cairo_surface_t> surface;
  int width = 0, height = 0;
  bool ok = false;   // decoded (or created) without a cairo error

  /// The colour of pixel (x, y) (column, row).
  Rgb pixel(int x, int y) const {
    const unsigned char* data = cairo_image_surface_get_data(surface.get());
    const int stride = cairo_image_surface_get_stride(surface.get());
    const auto value = *reinterpret_cast<const std::uint32_t*>(data + y * stride + 4 * x);
    return {static_cast<int>((value >> 16) & 0xff), static_cast<int>((value >> 8) & 0xff),
            static_cast<int>(value & 0xff)};
  }
  /// The colour of the pixel that holds the picture point p.
  Rgb pixel_at(const Eigen::Vector2d& p) const { return pixel(static_cast<int>(p.x()), static_cast<int>(p.y())); }
};

inline Image wrap(cairo_surface_t* surface) {
  Image image;
  image.surface.reset(surface, cairo_surface_destroy);
  image.ok = cairo_surface_status(surface) == CAIRO_STATUS_SUCCESS;
  if (image.ok) {
    cairo_surface_flush(surface);
    image.width = cairo_image_surface_get_width(surface);
    image.height = cairo_image_surface_get_height(surface);
  }
  return image;
}

/// Decodes a PNG file with cairo.
inline Image read_png(const std::string& path) { return wrap(cairo_image_surface_create_from_png(path.c_str())); }

/// A white image of the frame's size and a context to draw on it; `draw(cr)` is called once.
template <class Draw>
Image render(const PlanarFrame& frame, Draw&& draw) {
  Image image = wrap(cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(frame.width),
                                                static_cast<int>(frame.height)));
  cairo_t* cr = cairo_create(image.surface.get());
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  draw(cr);
  cairo_destroy(cr);
  cairo_surface_flush(image.surface.get());
  return image;
}

inline bool same(const Rgb& a, const Rgb& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

/// How much of `colour` an antialiased pixel shows over `background`: the least-squares blend
/// fraction, 0 for the background and 1 for the colour (thin lines cover pixels partly).
inline double coverage(const Rgb& pixel, const Rgb& colour, const Rgb& background = kBackgroundColour) {
  const Eigen::Vector3d p(pixel.r, pixel.g, pixel.b), c(colour.r, colour.g, colour.b),
      b(background.r, background.g, background.b);
  return (b - p).dot(b - c) / (b - c).squaredNorm();
}

/// True when the file parses as XML with an <svg> root holding at least one <path> element
/// (Python's xml.etree, a real XML parser).
inline bool svg_has_paths(const std::string& path) {
  const std::string command =
      "python3 -c \"import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1]).getroot(); "
      "sys.exit(0 if r.tag.endswith('svg') and any(e.tag.endswith('path') for e in r.iter()) else 1)\" '" +
      path + "' 2>/dev/null";
  return std::system(command.c_str()) == 0;
}

/// The planar triangles V, F as a scene whose uv is their own xy per corner, with the given
/// checker size.
inline Scene xy_mapped_scene(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, double checker_size) {
  Scene scene;
  scene.V = V;
  scene.F = F;
  scene.uv.resize(3 * F.rows(), 2);
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) scene.uv.row(3 * f + k) = V.row(F(f, k)).head<2>();
  scene.checker_size = checker_size;
  return scene;
}

/// The unit square [0,1]² as two triangles with uv = xy per corner and checker size 0.5, so
/// its four checker squares are the quarters of the square.
inline Scene unit_square_scene() {
  Eigen::MatrixXd V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  Eigen::MatrixXi F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  return xy_mapped_scene(V, F, 0.5);
}

/// The picture point of the scene point (x, y, 0).
inline Eigen::Vector2d at(const PlanarFrame& frame, double x, double y) {
  return frame.to_picture(Eigen::Vector3d(x, y, 0));
}

}  // namespace rq::test
