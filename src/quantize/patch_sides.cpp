// Sides of a rectangular patch, split at its four π/2 corners.
#include "ricciquad/quantize/patch_sides.h"

#include <string>

#include "ricciquad/core/error.h"

namespace rq {

PatchSides patch_sides(const SkeletonPatch& patch, int index) {
  const int n = static_cast<int>(patch.arcs.size());
  if (!patch.rectangle || patch.corners != 4 || static_cast<int>(patch.corner_quarters.size()) != n ||
      static_cast<int>(patch.forward.size()) != n)
    throw InputError("quantize: skeleton patch " + std::to_string(index) +
                     " is not a rectangle with 4 corners; the seamless map or cone valences must be fixed so "
                     "the traced skeleton consists of rectangles");
  int first = 0;   // first dart after a corner: corner_quarters[i] is the angle at dart i's end
  while (patch.corner_quarters[static_cast<std::size_t>((first + n - 1) % n)] != 1) ++first;
  PatchSides sides;
  int side = 0;
  for (int k = 0; k < n; ++k) {
    const std::size_t i = static_cast<std::size_t>((first + k) % n);
    sides[static_cast<std::size_t>(side)].push_back({patch.arcs[i], patch.forward[i] != 0});
    if (patch.corner_quarters[i] == 1) ++side;
  }
  return sides;
}

double side_uv_length(const Skeleton& skeleton, const std::vector<SideDart>& side) {
  double length = 0;
  for (const SideDart& d : side) length += skeleton.arcs[static_cast<std::size_t>(d.arc)].uv_length;
  return length;
}

}  // namespace rq
