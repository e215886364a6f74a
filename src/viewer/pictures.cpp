// The --draw list, the early checks of a picture request, and writing its pictures.
#include "ricciquad/viewer/pictures.h"

#include <array>
#include <filesystem>
#include <memory>
#include <sstream>
#include <utility>
#include <vector>

#include "ricciquad/core/error.h"
#include "ricciquad/viewer/html_view.h"
#include "ricciquad/render/planar_picture.h"
#include "ricciquad/render/planar_scene_check.h"

namespace rq {
namespace {

/// The --draw words and the layer each turns on.
const std::array<std::pair<const char*, bool SceneLayers::*>, 5> kLayerWords = {{
    {"checkerboard", &SceneLayers::checkerboard},
    {"cross_field", &SceneLayers::cross_field},
    {"cones", &SceneLayers::cones},
    {"skeleton", &SceneLayers::skeleton},
    {"quads", &SceneLayers::quads},
}};

std::string valid_words() {
  std::string words;
  for (const auto& [word, layer] : kLayerWords) words += std::string(word) + ", ";
  return words + "or all";
}

std::string trimmed(const std::string& word) {
  const std::size_t first = word.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return word.substr(first, word.find_last_not_of(" \t") - first + 1);
}

void require_folder(const std::string& path, const std::string& option) {
  if (path.empty()) return;
  const std::filesystem::path folder = std::filesystem::absolute(path).parent_path();
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error))
    throw InputError("cannot write " + path + " (" + option + "): folder " + folder.string() +
                     " does not exist (create it first)");
}

}  // namespace

bool wants_pictures(const PictureRequest& request) {
  return !request.svg.empty() || !request.png.empty() || !request.html.empty();
}

SceneLayers parse_layers(const std::string& list) {
  SceneLayers layers;
  for (const auto& [word, layer] : kLayerWords) layers.*layer = false;
  std::istringstream words(list);
  bool any = false;
  for (std::string raw; std::getline(words, raw, ',');) {
    const std::string word = trimmed(raw);
    if (word.empty())
      throw InputError("an empty picture layer name in \"" + list + "\"; name layers among " + valid_words() +
                       ", separated by commas");
    bool known = false;
    for (const auto& [name, layer] : kLayerWords)
      if (word == name || word == "all") {
        layers.*layer = true;
        known = true;
      }
    if (!known)
      throw InputError("unknown picture layer \"" + word + "\" in \"" + list + "\"; the layers are " + valid_words() +
                       ", separated by commas");
    any = true;
  }
  if (!any) throw InputError("the list of picture layers is empty; name layers among " + valid_words());
  return layers;
}

void require_picture_request(const PictureRequest& request, const Eigen::MatrixXd& input_V) {
  if (!wants_pictures(request)) return;
  if (!request.svg.empty()) require_planar(input_V);
  if (!request.png.empty() && !is_planar(input_V) && find_chromium().empty())
    throw InputError("--png of a surface is a screenshot of the 3D view by headless Chromium, which is not "
                     "installed (apt install chromium); --html writes the 3D view without it");
  require_folder(request.svg, "--svg");
  require_folder(request.png, "--png");
  require_folder(request.html, "--html");
}

void write_pictures(const Scene& scene, const PictureRequest& request) {
  std::vector<std::string> written;
  try {
    if (!request.svg.empty()) {
      write_planar_svg(scene, request.layers, request.svg);
      written.push_back(request.svg);
    }
    if (!request.html.empty()) {
      write_html_view(scene, request.layers, request.html);
      written.push_back(request.html);
    }
    if (!request.png.empty() && is_planar(scene.V)) {
      write_planar_png(scene, request.layers, request.png, request.png_width);
    } else if (!request.png.empty()) {
      // Chromium photographs the --html page, or a temporary one removed however the shot ends.
      const bool temporary = request.html.empty();
      const std::string page = temporary ? request.png + ".view.html" : request.html;
      const std::unique_ptr<const std::string, void (*)(const std::string*)> removal(
          temporary ? &page : nullptr, [](const std::string* path) {
            std::error_code ignored;
            std::filesystem::remove(*path, ignored);
          });
      if (temporary) write_html_view(scene, request.layers, page);
      render_html_png(page, request.png, request.png_width, request.png_width * 3 / 4);
    }
  } catch (...) {
    std::error_code ignored;
    for (const std::string& path : written) std::filesystem::remove(path, ignored);   // no partial set of pictures
    throw;
  }
}

}  // namespace rq
