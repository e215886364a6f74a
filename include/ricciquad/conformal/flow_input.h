// Input checks of the Ricci flow and its gauge (docs/design.md §5).
#pragma once
#include <vector>

#include "ricciquad/mesh/mesh.h"

namespace rq {

/// Checks sizes, positive finite lengths, finite positive targets and Gauss–Bonnet per connected
/// component (Σ (2π or π on the boundary − Θ̂_v) = 2π·χ within gauss_bonnet_tolerance of
/// ricci_flow.h), throwing InputError naming the element and the fix; returns the gauge vertex
/// (the lowest index) of every component.
std::vector<int> checked_gauge_vertices(const Mesh& mesh, const EdgeData<double>& initial_lengths,
                                        const VertexData<double>& target_angles);

}  // namespace rq
