// Where the separatrices start: the prongs of every singular vertex of a seamless map.
#pragma once
#include <vector>

#include "ricciquad/trace/prong_path.h"

namespace rq {

/// The prongs of every singular vertex, in vertex order: an interior vertex of valence k has
/// k, a boundary vertex of valence k has k−1, at fan angles θ0 + j·π/2 where θ0 is the angle
/// of the axis nearest to its first edge (0 on an axis-aligned boundary). Throws NumericalError
/// naming the vertex when a uv angle sum is not valence·π/2 (2π / π at regular vertices).
std::vector<ProngStart> prong_starts(const TraceInput& input);

}  // namespace rq
