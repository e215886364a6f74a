// Cone sets nobody tuned, for the sweeps and property tests (docs/design.md §13).
#pragma once
#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/pipeline/load_input.h"

namespace rq::test {

/// Farthest-point cones of a mesh: 8 of valence 3 on a closed sphere, none on a torus, −4χ of
/// valence 5 on higher genus; four corners of valence 1 on a disk, −4χ interior cones of
/// valence 5 (straight boundary) on other surfaces with boundary.
ConeSpec farthest_point_cones(const LoadedInput& input);

/// Gauss–Bonnet of an explicit spec in quarter turns: Σ_inside (4 − k) + Σ_corners (2 − k).
int curvature_units(const ConeSpec& spec);

}  // namespace rq::test
