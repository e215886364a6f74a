// The built-in default domain of `ricciquad demo` (kept in the library so it needs no files).
#include "ricciquad/pipeline/default_domain.h"

namespace rq {

std::string default_domain_json() {
  return R"({
  "outer": {"polygon": [[0, 0], [4, 0], [4, 2], [0, 2]]},
  "holes": [
    {"circle": {"center": [1, 1], "radius": 0.4}},
    {"circle": {"center": [3, 1], "radius": 0.4}}
  ],
  "target_vertices": 10500,
  "cones": [
    {"position": [1.5, 0.5], "valence": 5},
    {"position": [2.5, 0.5], "valence": 5},
    {"position": [1.5, 1.5], "valence": 5},
    {"position": [2.5, 1.5], "valence": 5}
  ],
  "corners": "none"
}
)";
}

DomainSpec default_domain_spec() { return parse_domain_spec(default_domain_json(), "built-in default domain"); }

}  // namespace rq
