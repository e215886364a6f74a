// Sides of a rectangular patch as darts, from the tracer's split at its four π/2 corners.
#include "ricciquad/quantize/patch_sides.h"

#include <string>

#include "ricciquad/core/error.h"

namespace rq {

PatchSides patch_sides(const SkeletonPatch& patch, int index) {
  if (!patch.rectangle || patch.sides.size() != 4)
    throw InputError("quantize: skeleton patch " + std::to_string(index) +
                     " is not a rectangle with 4 corners; the seamless map or cone valences must be fixed so "
                     "the traced skeleton consists of rectangles");
  PatchSides sides;   // the darts of the tracer's sides (SkeletonPatch::sides holds their positions)
  for (std::size_t s = 0; s < 4; ++s)
    for (int i : patch.sides[s])
      sides[s].push_back({patch.arcs[static_cast<std::size_t>(i)], patch.forward[static_cast<std::size_t>(i)] != 0});
  return sides;
}

double side_uv_length(const Skeleton& skeleton, const std::vector<SideDart>& side) {
  double length = 0;
  for (const SideDart& d : side) length += skeleton.arcs[static_cast<std::size_t>(d.arc)].uv_length;
  return length;
}

}  // namespace rq
