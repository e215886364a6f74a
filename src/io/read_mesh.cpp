// read_mesh: loads the whole file into memory at once and hands it to the reader of its extension.
#include "ricciquad/io/read_mesh.h"

#include <cstdio>
#include <filesystem>
#include <memory>

#include "ricciquad/core/error.h"
#include "ricciquad/io/file_extension.h"
#include "ricciquad/io/format_readers.h"

namespace rq {

namespace {

/// The file's bytes, read with one fread; InputError when missing, not a regular file, or unreadable.
std::string file_contents(const std::string& path) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status)) throw InputError(path + ": file not found (check the path)");
  if (std::filesystem::is_directory(status)) throw InputError(path + ": is a folder, not a mesh file");
  if (!std::filesystem::is_regular_file(status))
    throw InputError(path + ": is not a regular file (give a mesh file)");
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) throw InputError(path + ": cannot open the file for reading (check its permissions)");
  // One read into a buffer of the file's size, then whatever a growing file still holds.
  const auto size = std::filesystem::file_size(path, error);
  std::string bytes(error ? 0 : static_cast<std::size_t>(size), '\0');
  bytes.resize(std::fread(bytes.data(), 1, bytes.size(), file.get()));
  char chunk[4096];
  for (std::size_t got; (got = std::fread(chunk, 1, sizeof chunk, file.get())) > 0;) bytes.append(chunk, got);
  if (std::ferror(file.get())) throw InputError(path + ": reading the file failed");
  return bytes;
}

}  // namespace

PolygonSoup read_mesh(const std::string& path) {
  const std::string extension = lowercase_extension(path);
  PolygonSoup (*reader)(std::string_view, const std::string&) = nullptr;
  if (extension == ".obj")
    reader = &read_obj;
  else if (extension == ".off")
    reader = &read_off;
  else if (extension == ".ply")
    reader = &read_ply;
  else if (extension == ".stl")
    reader = &read_stl;
  else
    throw InputError(path + ": unknown extension " + (extension.empty() ? std::string("(none)") : extension) +
                     " (use .obj .off .ply .stl)");
  return reader(file_contents(path), path);
}

}  // namespace rq
