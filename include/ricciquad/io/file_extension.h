// File-extension helper shared by the readers and writers (format chosen by extension).
#pragma once
#include <string>

namespace rq {

/// The extension of `path` with its dot, lower-cased ("mesh.OBJ" → ".obj"); empty when none.
std::string lowercase_extension(const std::string& path);

}  // namespace rq
