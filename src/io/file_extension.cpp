// Lower-cased file extensions for format dispatch.
#include "ricciquad/io/file_extension.h"

#include <cctype>
#include <filesystem>

namespace rq {

std::string lowercase_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

}  // namespace rq
