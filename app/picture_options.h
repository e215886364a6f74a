// The picture options of `flatten` and `quad` (docs/design.md §11): --svg, --png, --png-width, --draw.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "ricciquad/viewer/pictures.h"

namespace rq::cli {

/// What the picture options parsed into.
struct PictureOptions {
  PictureRequest request;
  std::string draw;   // the --draw list, parsed by parse_layers
};

/// Adds --svg, --png, --png-width and --draw (default `default_draw`) to `app`; a bad --draw
/// word is a usage error naming the valid ones.
void add_picture_options(CLI::App& app, PictureOptions& options, const std::string& default_draw);

/// The request with its --draw layers, checked against the loaded input before the pipeline
/// runs (require_picture_request).
PictureRequest checked_picture_request(const PictureOptions& options, const Eigen::MatrixXd& input_V);

/// Writes the requested pictures of the scene `scene_of_result` makes (called only when a picture
/// is asked for) after the command's other outputs; when a picture cannot be written, removes
/// those `outputs` too (a failed run leaves no file) and rethrows.
void write_pictures_after(const std::function<Scene()>& scene_of_result, const PictureRequest& request,
                          const std::vector<std::string>& outputs);

/// The summary line "drew a.svg, b.png\n", or "" when no picture was asked for.
std::string pictures_written_text(const PictureRequest& request);

}  // namespace rq::cli
