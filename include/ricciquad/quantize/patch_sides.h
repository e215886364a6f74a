// The four sides of a rectangular skeleton patch (docs/design.md §9): runs of darts between corners.
#pragma once
#include <array>
#include <vector>

#include "ricciquad/trace/skeleton.h"

namespace rq {

/// One dart of a patch side: an arc and whether the side runs along it from `from` to `to`.
struct SideDart {
  int arc = -1;
  bool forward = true;
};

/// The sides of a rectangle in counter-clockwise order (interior on the left): side 0 starts
/// at a corner, and side s ends where side s+1 starts; sides 0/2 and 1/3 are opposite.
using PatchSides = std::array<std::vector<SideDart>, 4>;

/// The four sides of a rectangular patch as darts (SkeletonPatch::sides, split by the tracer at
/// the nodes whose interior angle is π/2); throws InputError naming patch `index` when the
/// patch is not a rectangle.
PatchSides patch_sides(const SkeletonPatch& patch, int index);

/// Sum of the uv lengths of the arcs along one side.
double side_uv_length(const Skeleton& skeleton, const std::vector<SideDart>& side);

}  // namespace rq
