// Export files of the editor: cone specs in the input's own terms and quad meshes through the writers.
#include "editor_files.h"

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ricciquad/core/error.h"

namespace rq::server {

namespace {

const char* const kMeshExtensions[] = {".obj", ".off", ".ply", ".msh", ".vtk", ".vtu", ".inp"};

std::string read_whole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("serve: cannot read " + path + " again; was it moved or deleted while serving?");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Removes its folder when it goes out of scope.
struct TemporaryFolder {
  std::filesystem::path path;
  TemporaryFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "ricciquad-serve-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw InputError("serve: cannot create a temporary folder in " + pattern);
    path = pattern;
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

}  // namespace

ConeSpec file_cone_spec(const LoadedInput& input, const ConeSet& cones) {
  ConeSpec spec;
  spec.corners = ConeSpec::Corners::List;
  for (const Cone& c : cones.cones) {
    ConeEntry entry;
    entry.vertex = input.input_vertex.at(static_cast<std::size_t>(c.vertex));
    entry.valence = c.valence;
    (c.boundary ? spec.corner_list : spec.cones).push_back(entry);
  }
  return spec;
}

std::string domain_spec_with_cones(const std::string& domain_path, const LoadedInput& input, const ConeSet& cones) {
  nlohmann::json domain = nlohmann::json::parse(read_whole(domain_path), nullptr, false);
  if (!domain.is_object()) throw InputError("serve: " + domain_path + " is no longer a JSON object");
  nlohmann::json interior = nlohmann::json::array(), corners = nlohmann::json::array();
  for (const Cone& c : cones.cones) {
    const nlohmann::json entry = {{"position", {input.V(c.vertex, 0), input.V(c.vertex, 1)}}, {"valence", c.valence}};
    (c.boundary ? corners : interior).push_back(entry);
  }
  domain["cones"] = interior;
  domain["corners"] = corners;
  return domain.dump(2);
}

bool is_mesh_extension(const std::string& extension) {
  for (const char* e : kMeshExtensions)
    if (extension == e) return true;
  return false;
}

std::string quad_mesh_text(const QuadResult& result, const std::string& extension) {
  if (!is_mesh_extension(extension)) throw InputError("serve: unknown mesh format \"" + extension + "\" (use obj off ply msh vtk vtu inp)");
  const TemporaryFolder folder;
  const std::string path = (folder.path / ("quads" + extension)).string();
  write_quad_outputs(result, path, "", "");
  return read_whole(path);
}

}  // namespace rq::server
