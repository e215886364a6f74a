// The cairo helpers the render library's pictures share (cairo_files.h).
#include "cairo_files.h"

#include <ostream>

#include "ricciquad/core/error.h"
#include "ricciquad/io/write_mesh.h"

namespace rq {

cairo_status_t write_to_stream(void* closure, const unsigned char* data, unsigned int length) {
  std::ostream& out = *static_cast<std::ostream*>(closure);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(length));
  return out ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

void require_cairo_success(cairo_status_t status, const std::string& what) {
  if (status != CAIRO_STATUS_SUCCESS) throw Error("picture: cairo failed while " + what + ": " + cairo_status_to_string(status));
}

void write_png_file(const std::string& path, int width, int height, const std::function<void(cairo_t*)>& draw) {
  SurfacePointer surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height), cairo_surface_destroy);
  require_cairo_success(cairo_surface_status(surface.get()),
                        "creating a " + std::to_string(width) + " × " + std::to_string(height) + " image");
  {
    ContextPointer cr(cairo_create(surface.get()), cairo_destroy);
    draw(cr.get());
  }
  cairo_surface_flush(surface.get());
  write_file_atomically(path, [&](std::ostream& out) {
    require_cairo_success(cairo_surface_write_to_png_stream(surface.get(), write_to_stream, &out), "writing " + path);
  });
}

}  // namespace rq
