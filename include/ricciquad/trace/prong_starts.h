// Where the separatrices start: the prongs of every singular vertex and feature node of a seamless map.
#pragma once
#include <vector>

#include "ricciquad/trace/prong_path.h"

namespace rq {

/// The prongs of every singular vertex and feature node, in vertex order: an interior vertex of
/// valence k has k, a boundary vertex of valence k has k−1, at fan angles θ0 + j·π/2 where θ0 is
/// the angle of the axis nearest to its first edge (0 on an axis-aligned boundary); a feature
/// node (TraceInput::feature_node) has those of its fan's quarter-turn directions that do not
/// run along a feature or boundary edge: j·π/2, j = 1..q−1, in each sector of q quarter turns
/// between them, even when it is regular (a feature turning by π/2). Throws NumericalError
/// naming the vertex when a uv angle sum is not valence·π/2 (2π / π at regular vertices).
std::vector<ProngStart> prong_starts(const TraceInput& input);

}  // namespace rq
