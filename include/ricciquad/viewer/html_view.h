// The 3D view of a result (docs/design.md §11): one self-contained HTML page (the bundled three.js viewer
// of web/ inline, the scene as JSON) and a PNG of it taken by headless Chromium.
#pragma once
#include <optional>
#include <string>
#include <string_view>

#include "ricciquad/render/scene.h"

namespace rq {

/// The scene as the JSON object web/src/viewer.js reads, with flat row-major arrays:
/// {"surface": {"vertices": [x,y,z,…], "faces": [i,j,k,…], "uv": [u,v,… per corner]?},
///  "checker_size"?, "cross_field": [per face x,y,z]?, "cones": [{"position","valence","boundary"}]?,
///  "skeleton": [[x,y,z,…] per polyline]?, "quads": {"vertices", "faces"}?, "layers": {name: shown}}.
/// Every layer the scene has is included (the page toggles them); `layers` says which are shown
/// first. Reals have 7 significant digits. Throws InputError naming the element when the scene
/// has no surface, a value is not finite, an index is out of range or an array has the wrong shape.
std::string html_scene_json(const Scene& scene, const SceneLayers& layers);

/// The viewer (web/src/viewer.js with three.js, one minified IIFE by web/build.mjs), compiled
/// into the library by web/embed.mjs.
std::string_view html_viewer_script();

/// The whole self-contained page: style, layer panel, the viewer script inline and the scene
/// JSON (html_scene_json); it loads no other file and needs no network.
std::string html_view(const Scene& scene, const SceneLayers& layers);

/// Writes html_view(scene, layers) to `path` atomically (temporary file + rename).
void write_html_view(const Scene& scene, const SceneLayers& layers, const std::string& path);

/// Pixel size of a PNG image.
struct PngSize {
  int width = 0;
  int height = 0;
};

/// The size in a PNG file's IHDR chunk (PNG spec §11.2.2), or nothing when the file cannot be
/// read or does not start with the PNG signature and an IHDR chunk.
std::optional<PngSize> png_size(const std::string& path);

/// The Chromium to take screenshots with: /usr/bin/chromium, else `chromium` on PATH; "" if none.
std::string find_chromium();

/// Screenshot of the page `html_path` as a width×height PNG at `png_path` (written atomically),
/// by headless Chromium (find_chromium) with software WebGL. Throws InputError when Chromium is
/// not installed or the arguments are bad, NumericalError with Chromium's stderr when it fails,
/// times out or writes no PNG of the requested size.
void render_html_png(const std::string& html_path, const std::string& png_path, int width, int height);

/// render_html_png with the given Chromium executable.
void render_html_png(const std::string& html_path, const std::string& png_path, int width, int height,
                     const std::string& chromium);

}  // namespace rq
