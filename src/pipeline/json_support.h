// JSON pieces shared by the info output and the flatten report (private to src/pipeline).
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "ricciquad/cones/auto_cones.h"
#include "ricciquad/mesh/topology.h"

namespace rq {

/// {vertices, faces, edges, euler, genus, components, boundary_loops: [{edges, length}]}.
nlohmann::json topology_json(const Topology& topology);

/// {field_singularities, cancelled_pairs, moved, boundary_corners, added_pairs, log_scale_spread,
/// spread_bound_met, seconds}: how automatic cones were chosen.
nlohmann::json auto_cones_json(const AutoCones& cones);

/// Throws NumericalError naming the first key (as a JSON path under `where`) whose number is
/// not finite; nlohmann would otherwise write it as null.
void require_finite_json(const nlohmann::json& value, const std::string& where);

}  // namespace rq
