// The editor page of `ricciquad serve` (docs/cli.md): HTML, style and the bundled script of
// web/src/editor, all compiled into the binary so the server needs no file on disk.
#pragma once
#include <string>
#include <string_view>

namespace rq {

/// The editor's script (web/src/editor/main.ts with the viewer modules and three.js, one minified
/// IIFE by web/build.mjs), compiled into the server library by web/embed.mjs.
std::string_view editor_script();

/// The whole page: style, the panel's container and the script inline; it loads nothing else
/// except the API of the server that served it.
std::string editor_page();

}  // namespace rq
