// The `cones` pipeline: auto_cones on a loaded input and its spec file.
#include "ricciquad/pipeline/place_cones.h"

#include <filesystem>

#include "json_support.h"
#include "ricciquad/core/error.h"
#include "ricciquad/io/write_mesh.h"
#include "ricciquad/pipeline/flatten.h"

namespace rq {

PlacedCones place_cones(const LoadedInput& input, const PlaceConesOptions& options) {
  PlacedCones placed;
  placed.target_edge = target_quad_edge(input.V, input.F, options.size, options.faces);
  AutoConeOptions automatic = options.auto_cones;
  automatic.target_edge = placed.target_edge;
  const Mesh mesh(static_cast<int>(input.V.rows()), input.F);
  ConeSpec automatic_spec;
  automatic_spec.automatic = true;
  FeatureCurves used;
  placed.cones = auto_cones_for_features(mesh, input.V, automatic, input_features(input, automatic_spec, options.features, placed.target_edge), used,
                                         placed.warnings);
  // The spec lists the features the cones were placed for, so `--cones` on it keeps them.
  placed.cones.spec.features = used.edges;
  // A mesh file's spec names the file's vertices; a domain's (re-triangulated on every run)
  // names positions.
  placed.file_spec = placed.cones.spec;
  for (auto* list : {&placed.file_spec.cones, &placed.file_spec.corner_list})
    for (ConeEntry& e : *list) {
      if (input.from_domain) {
        e.position = Eigen::Vector3d(input.V.row(*e.vertex).transpose());
        e.vertex.reset();
      } else {
        e.vertex = input.input_vertex[static_cast<std::size_t>(*e.vertex)];
      }
    }
  if (input.from_domain && !placed.file_spec.features.empty())
    throw InputError("cones: a domain spec has no feature curves to list (its triangulation changes on every run)");
  for (auto& [a, b] : placed.file_spec.features) {
    a = input.input_vertex[static_cast<std::size_t>(a)];
    b = input.input_vertex[static_cast<std::size_t>(b)];
  }
  return placed;
}

void write_cones_outputs(const PlacedCones& placed, const std::string& spec_path, const std::string& report_path) {
  nlohmann::json report = {{"cones_source", "auto"},
                           {"target_edge", placed.target_edge},
                           {"interior_cones", placed.cones.spec.cones.size()},
                           {"boundary_corners", placed.cones.spec.corner_list.size()},
                           {"auto_cones", auto_cones_json(placed.cones)},
                           {"spec", nlohmann::json::parse(cone_spec_json(placed.file_spec))}};
  require_finite_json(report, "report");
  write_file_atomically(spec_path, [&](std::ostream& out) { out << cone_spec_json(placed.file_spec) << "\n"; });
  if (report_path.empty()) return;
  try {
    write_file_atomically(report_path, [&](std::ostream& out) { out << report.dump(2) << "\n"; });
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(spec_path, ignored);   // a failed run leaves no output behind
    throw;
  }
}

}  // namespace rq
