// The self-contained page of the 3D view: style, layer panel, scene JSON, viewer script inline.
#include "ricciquad/viewer/html_view.h"

#include <ostream>

#include "ricciquad/io/write_mesh.h"

namespace rq {

namespace {

constexpr const char* kPageHead = R"(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>ricciquad 3D view</title>
<style>
html, body { margin: 0; height: 100%; overflow: hidden; background: #fff; font: 13px system-ui, sans-serif; }
canvas { display: block; }
#panel { position: absolute; top: 8px; left: 8px; padding: 6px 10px; background: rgba(255, 255, 255, 0.85);
         border: 1px solid #bbb; border-radius: 4px; user-select: none; }
#panel:empty { display: none; }
#panel label { display: block; cursor: pointer; line-height: 1.6; }
#panel .legend { margin-top: 4px; }
#panel .swatch { display: inline-block; width: 10px; height: 10px; border-radius: 50%; margin: 0 3px 0 6px; }
.viewer-error { color: #b00000; padding: 1em; white-space: pre-wrap; }
</style>
</head>
<body>
<div id="panel"></div>
<script id="scene" type="application/json">)";

constexpr const char* kPageMiddle = "</script>\n<script>\n";
constexpr const char* kPageTail = "\n</script>\n</body>\n</html>\n";

}  // namespace

std::string html_view(const Scene& scene, const SceneLayers& layers) {
  const std::string json = html_scene_json(scene, layers);   // numbers and keys only: no "</script"
  const std::string_view script = html_viewer_script();
  std::string page;
  page.reserve(json.size() + script.size() + 2048);
  page += kPageHead;
  page += json;
  page += kPageMiddle;
  page += script;
  page += kPageTail;
  return page;
}

void write_html_view(const Scene& scene, const SceneLayers& layers, const std::string& path) {
  const std::string page = html_view(scene, layers);   // checks the scene before any byte is written
  write_file_atomically(path, [&](std::ostream& out) { out << page; });
}

}  // namespace rq
