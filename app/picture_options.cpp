// --svg, --png, --png-width and --draw on the commands that draw their results.
#include "picture_options.h"

#include <filesystem>

#include "ricciquad/core/error.h"
#include "ricciquad/render/planar_picture.h"

namespace rq::cli {

void add_picture_options(CLI::App& app, PictureOptions& options, const std::string& default_draw) {
  options.draw = default_draw;
  app.add_option("--svg", options.request.svg,
                 "Planar picture as SVG (planar inputs only: all z equal), written atomically after the other "
                 "outputs");
  app.add_option("--png", options.request.png,
                 "Picture as PNG: drawn like --svg for planar inputs, a headless-Chromium screenshot of the 3D "
                 "view (--html) for surfaces");
  app.add_option("--html", options.request.html,
                 "3D view as one self-contained HTML page (three.js inline, orbit controls, a toggle per layer), "
                 "written atomically");
  app.add_option("--png-width", options.request.png_width, "Width of the --png picture in pixels")
      ->check(CLI::Range(kMinPngWidth, kMaxPngSide))
      ->capture_default_str();
  app.add_option("--draw", options.draw,
                 "Layers to draw, comma-separated: checkerboard, cross_field, cones, skeleton, quads, or all "
                 "(the boundary is always drawn)")
      ->check(CLI::Validator(
          [](std::string& list) {
            try {
              parse_layers(list);
              return std::string();
            } catch (const InputError& e) {
              return std::string(e.what());
            }
          },
          "LIST"))
      ->capture_default_str();
}

PictureRequest checked_picture_request(const PictureOptions& options, const Eigen::MatrixXd& input_V) {
  PictureRequest request = options.request;
  request.layers = parse_layers(options.draw);
  require_picture_request(request, input_V);
  return request;
}

void write_pictures_after(const std::function<Scene()>& scene_of_result, const PictureRequest& request,
                          const std::vector<std::string>& outputs) {
  if (!wants_pictures(request)) return;
  try {
    write_pictures(scene_of_result(), request);
  } catch (...) {
    std::error_code ignored;
    for (const std::string& path : outputs)
      if (!path.empty()) std::filesystem::remove(path, ignored);
    throw;
  }
}

std::string pictures_written_text(const PictureRequest& request) {
  std::string files;
  for (const std::string& path : {request.svg, request.png, request.html})
    if (!path.empty()) files += (files.empty() ? "" : ", ") + path;
  return files.empty() ? "" : "drew " + files + "\n";
}

}  // namespace rq::cli
