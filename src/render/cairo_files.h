// What the render library's cairo pictures share (docs/design.md §11): owning pointers, the
// stream callback, the status check and the atomic PNG file. Private to src/render.
#pragma once
#include <cairo.h>

#include <functional>
#include <memory>
#include <string>

namespace rq {

using SurfacePointer = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using ContextPointer = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

/// cairo's write callback: appends the bytes to the std::ostream given as closure.
cairo_status_t write_to_stream(void* closure, const unsigned char* data, unsigned int length);

/// Throws rq::Error "picture: cairo failed while <what>: …" unless status is success.
void require_cairo_success(cairo_status_t status, const std::string& what);

/// Draws a width × height RGB image with `draw` and writes it to `path` as PNG, atomically
/// (write_file_atomically); cairo failures throw as require_cairo_success.
void write_png_file(const std::string& path, int width, int height, const std::function<void(cairo_t*)>& draw);

}  // namespace rq
