// Cone-spec files (docs/design.md §4): {"cones": [...], "corners": "auto" | "none" | [...]}.
#include "ricciquad/cones/cone_spec.h"

#include "spec_json.h"

namespace rq {

ConeSpec parse_cone_spec(const std::string& json_text, const std::string& where) {
  const nlohmann::json root = spec_json::parse_text(json_text, where);
  spec_json::require_known_keys(root, "cone spec " + where, {"cones", "corners"});
  return spec_json::cone_members(root, "cone spec " + where);
}

ConeSpec read_cone_spec(const std::string& path) { return parse_cone_spec(spec_json::read_file(path), path); }

}  // namespace rq
