// Quarter-turn targets of the holonomy loops read off a cross field (docs/design.md §4a, §7).
#pragma once
#include <vector>

#include "ricciquad/field/cross_field.h"
#include "ricciquad/seamless/holonomy_loops.h"

namespace rq {

/// The rotation each loop has in a flat metric in which `field` is parallel and aligned with the
/// boundary: loop_rotation under the field's metric minus a quarter of the field's jumps along
/// the strip (its matchings; for a boundary path also the jumps between the end faces and their
/// boundary edges). Deforming the metric and the field together keeps this value, so it is the
/// holonomy the field prescribes; when the field's valences are the cone set's, a seamless map
/// with these rotations exists (Campen, Shen, Zhou, Zorin 2019, "Seamless parametrization with
/// arbitrary cones for arbitrary genus"). Each value is a multiple of π/2; throws std::logic_error
/// when one is farther than 1e-6 from it (an inconsistent field).
std::vector<double> field_loop_rotations(const Mesh& mesh, const std::vector<HolonomyLoop>& loops, const CrossField& field);

}  // namespace rq
