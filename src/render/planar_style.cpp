// The valence legend of the planar pictures.
#include "ricciquad/render/planar_style.h"

#include <array>

namespace rq {

Rgb valence_colour(int valence) {
  static constexpr std::array<Rgb, 8> kByValence = {{
      {122, 31, 153},    // 1: purple
      {128, 128, 128},   // 2: grey (a straight boundary point)
      {26, 89, 217},     // 3: blue
      {77, 77, 77},      // 4: dark grey (a regular interior point)
      {242, 140, 13},    // 5: orange
      {26, 166, 64},     // 6: green
      {217, 51, 153},    // 7: pink
      {140, 77, 26},     // 8: brown
  }};
  if (valence < 1 || valence > static_cast<int>(kByValence.size())) return {0, 0, 0};
  return kByValence[static_cast<std::size_t>(valence - 1)];
}

}  // namespace rq
