// Target quad size from a face count (`--faces N`) or the default.
#include <algorithm>
#include <cmath>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/quantize/patch_sides.h"
#include "ricciquad/quantize/quantize.h"

namespace rq {

double skeleton_uv_area(const Skeleton& skeleton) {
  double area = 0;
  for (int p = 0; p < static_cast<int>(skeleton.patches.size()); ++p) {
    const PatchSides s = patch_sides(skeleton.patches[static_cast<std::size_t>(p)], p);
    const double width = (side_uv_length(skeleton, s[0]) + side_uv_length(skeleton, s[2])) / 2;
    const double height = (side_uv_length(skeleton, s[1]) + side_uv_length(skeleton, s[3])) / 2;
    area += width * height;
  }
  return area;
}

double target_size_for_faces(const Skeleton& skeleton, int faces) {
  if (faces < 1) throw InputError("quantize: --faces must be ≥ 1, got " + std::to_string(faces));
  const double area = skeleton_uv_area(skeleton);
  if (!(area > 0)) throw InputError("quantize: the skeleton has no patch area; cannot derive a size from --faces");
  return std::sqrt(area / faces);
}

double default_target_size(const Skeleton& skeleton, int input_faces) {
  const int patches = static_cast<int>(skeleton.patches.size());
  return target_size_for_faces(skeleton, std::max({input_faces / 2, patches, 1}));
}

}  // namespace rq
