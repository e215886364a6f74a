// JSON pieces shared by the info output and the flatten report.
#include "json_support.h"

#include <cmath>

#include "ricciquad/core/error.h"

namespace rq {

nlohmann::json topology_json(const Topology& topology) {
  nlohmann::json loops = nlohmann::json::array();
  for (std::size_t i = 0; i < topology.boundary_loop_sizes.size(); ++i)
    loops.push_back({{"edges", topology.boundary_loop_sizes[i]}, {"length", topology.boundary_loop_lengths[i]}});
  return {{"vertices", topology.vertices}, {"faces", topology.faces},   {"edges", topology.edges},
          {"euler", topology.euler},       {"genus", topology.genus},   {"components", topology.components},
          {"boundary_loops", loops}};
}

void require_finite_json(const nlohmann::json& value, const std::string& where) {
  if (value.is_number_float() && !std::isfinite(value.get<double>()))
    throw NumericalError("report: " + where + " is not a finite number; the stage that computed it failed "
                         "silently, please report this input");
  if (value.is_object())
    for (const auto& [key, item] : value.items()) require_finite_json(item, where + "." + key);
  if (value.is_array())
    for (std::size_t i = 0; i < value.size(); ++i) require_finite_json(value[i], where + "[" + std::to_string(i) + "]");
}

nlohmann::json auto_cones_json(const AutoCones& a) {
  return {{"field_singularities", a.field_singularities}, {"cancelled_pairs", a.cancelled_pairs},
          {"moved", a.moved},
          {"boundary_corners", a.spec.corner_list.size()},
          {"field_log_scale_spread", a.field_log_scale_spread},
          {"removed_pairs", a.removed_pairs},
          {"added_pairs", a.added_pairs},
          {"log_scale_spread", a.log_scale_spread},
          {"spread_bound_met", a.spread_bound_met},
          {"seconds", a.seconds}};
}

}  // namespace rq
