// Loop rotations prescribed by a cross field (docs/design.md §7).
#include "ricciquad/seamless/field_holonomy.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "ricciquad/seamless/seamless.h"

namespace rq {

std::vector<double> field_loop_rotations(const Mesh& mesh, const std::vector<HolonomyLoop>& loops, const CrossField& field) {
  const HalfedgeData<double> frame = halfedge_frame_angles(mesh, field.corner_angles);
  std::vector<double> rotations;
  rotations.reserve(loops.size());
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const HolonomyLoop& loop = loops[i];
    // Along the strip the field's angle relative to the crossed edge changes by −4·(corner term)
    // inside each face and by the jump at each crossing; over the whole strip the total is a
    // multiple of 2π, and in a metric where the field is parallel the jumps vanish.
    double jumps = 0;
    for (const HolonomyLoop::Step& s : loop.strip) jumps += field_jump(mesh, field, frame, s.leave);
    if (loop.kind != HolonomyLoop::Kind::Handle)   // from the start (boundary or feature) edge into the strip
      jumps -= field_jump(mesh, field, frame, loop.strip.front().enter);
    const double rotation = loop_rotation(loop, field.corner_angles) - jumps / 4;
    if (!(std::abs(rotation - nearest_quarter_turn(rotation)) < 1e-6))
      throw std::logic_error("internal error: the cross field's rotation of holonomy loop " + std::to_string(i) + " is " +
                             std::to_string(rotation) + ", not a multiple of π/2 (inconsistent field jumps)");
    rotations.push_back(nearest_quarter_turn(rotation));
  }
  return rotations;
}

}  // namespace rq
