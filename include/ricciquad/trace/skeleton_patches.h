// Patches of the skeleton: faces of the arc graph embedded in the surface (docs/design.md §8).
#pragma once
#include "ricciquad/trace/skeleton.h"

namespace rq {

/// Fills skeleton.patches by a face traversal of the embedded graph (at each node the next
/// dart is the first one clockwise from the arriving dart's reverse, so the patch lies to the
/// left); records each patch's interior angles in quarter turns and whether it is a rectangle.
void skeleton_patches(Skeleton& skeleton);

}  // namespace rq
