// Cone-spec files (docs/design.md §4): {"cones": [...], "corners": "auto" | "none" | [...],
// "features": [[v0, v1, ...], ...]}.
#include "ricciquad/cones/cone_spec.h"

#include <string>
#include <utility>
#include <vector>

#include "ricciquad/core/error.h"
#include "spec_json.h"

namespace rq {

namespace {

/// "features": polylines of vertex indices, each at least two long, as their consecutive pairs.
std::vector<std::pair<int, int>> feature_pairs(const nlohmann::json& value, const std::string& where) {
  const std::string context = where + ": features";
  if (!value.is_array())
    throw InputError(context + " must be a list of polylines, each a list of vertex indices, e.g. [[0, 1, 2]]");
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const nlohmann::json& line = value[i];
    const std::string label = context + "[" + std::to_string(i) + "]";
    if (!line.is_array() || line.size() < 2)
      throw InputError(label + " must be a list of at least two vertex indices, got " + line.dump());
    for (std::size_t k = 0; k < line.size(); ++k)
      if (!line[k].is_number_integer() || line[k].get<long long>() < 0 || line[k].get<long long>() > 2147483647LL)
        throw InputError(label + "[" + std::to_string(k) + "] must be a vertex index (an integer ≥ 0), got " +
                         line[k].dump());
    for (std::size_t k = 1; k < line.size(); ++k)
      pairs.emplace_back(line[k - 1].get<int>(), line[k].get<int>());
  }
  return pairs;
}

}  // namespace

ConeSpec parse_cone_spec(const std::string& json_text, const std::string& where) {
  const nlohmann::json root = spec_json::parse_text(json_text, where);
  spec_json::require_known_keys(root, "cone spec " + where, {"cones", "corners", "features"});
  ConeSpec spec = spec_json::cone_members(root, "cone spec " + where);
  if (root.contains("features")) spec.features = feature_pairs(root["features"], "cone spec " + where);
  return spec;
}

ConeSpec read_cone_spec(const std::string& path) { return parse_cone_spec(spec_json::read_file(path), path); }

}  // namespace rq
