// The editor page: a side panel the script fills (web/src/editor/panel.ts) and the canvas beside it,
// so the panel never covers the model.
#include "editor_page.h"

namespace rq {

std::string editor_page() {
  static const char* const head = R"html(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>ricciquad editor</title>
<style>
  html, body { margin: 0; height: 100%; overflow: hidden; font: 13px/1.4 system-ui, sans-serif; background: #fff; }
  #view { position: absolute; top: 0; bottom: 0; left: 316px; right: 0; }
  #panel { position: absolute; top: 0; bottom: 0; left: 0; width: 316px; overflow-y: auto;
           background: #f7f7f7; border-right: 1px solid #ccc; padding: 8px; box-sizing: border-box; }
  #panel h1 { font-size: 14px; margin: 0 0 6px; }
  #panel section { margin: 6px 0; }
  #panel button { margin: 2px 2px 2px 0; }
  .balanced { color: #1a7f37; } .unbalanced { color: #b35900; } .failed { color: #c00; }
  #cone-list { list-style: none; padding: 0; margin: 0; max-height: 180px; overflow-y: auto; }
  #cone-list li { display: flex; justify-content: space-between; align-items: center; }
  #cone-list li.selected { background: #eef; }
  .swatch { display: inline-block; width: 10px; height: 10px; border-radius: 50%; margin-right: 4px; }
  #status { min-height: 1.4em; color: #555; }
  #error { white-space: pre-wrap; }
</style>
</head>
<body>
<div id="view"></div>
<div id="panel"></div>
<script>
)html";
  static const char* const tail = "\n</script>\n</body>\n</html>\n";
  return std::string(head) + std::string(editor_script()) + tail;
}

}  // namespace rq
