// Face traversal of the skeleton graph and the rectangle check of every patch.
#include "ricciquad/trace/skeleton_patches.h"

#include <cmath>
#include <vector>

namespace rq {
namespace {

/// A directed side of an arc; boundary arcs only have the side with the surface on its left.
struct Dart {
  int arc;
  bool forward;
  int tail, head;
  double out_angle;    // direction leaving `tail`, in its frame
  double back_angle;   // direction from `head` back into the arc, in its frame
};

/// The darts of a rectangular patch grouped into its 4 sides: a side ends at a dart whose end
/// node is a corner (interior angle π/2).
std::vector<std::vector<int>> rectangle_sides(const SkeletonPatch& patch) {
  const int n = static_cast<int>(patch.arcs.size());
  int first = 0;   // a dart that starts at a corner
  while (patch.corner_quarters[static_cast<std::size_t>((first + n - 1) % n)] != 1) ++first;
  std::vector<std::vector<int>> sides(1);
  for (int k = 0; k < n; ++k) {
    const int i = (first + k) % n;
    sides.back().push_back(i);
    if (patch.corner_quarters[static_cast<std::size_t>(i)] == 1 && k + 1 < n) sides.emplace_back();
  }
  return sides;
}

}  // namespace

void skeleton_patches(Skeleton& skeleton) {
  std::vector<Dart> darts;
  std::vector<int> twin;
  for (int a = 0; a < static_cast<int>(skeleton.arcs.size()); ++a) {
    const SkeletonArc& arc = skeleton.arcs[static_cast<std::size_t>(a)];
    darts.push_back({a, true, arc.from, arc.to, arc.from_angle, arc.to_angle});
    twin.push_back(-1);
    if (arc.kind == ArcKind::Boundary) continue;
    darts.push_back({a, false, arc.to, arc.from, arc.to_angle, arc.from_angle});
    twin.back() = static_cast<int>(darts.size()) - 1;
    twin.push_back(static_cast<int>(darts.size()) - 2);
  }
  std::vector<std::vector<int>> outgoing(skeleton.nodes.size());
  for (int d = 0; d < static_cast<int>(darts.size()); ++d)
    outgoing[static_cast<std::size_t>(darts[static_cast<std::size_t>(d)].tail)].push_back(d);

  // The next dart around the patch: first clockwise from the reverse of d at its head.
  auto next = [&](int d, double& interior) {
    const Dart& in = darts[static_cast<std::size_t>(d)];
    const double total = skeleton.nodes[static_cast<std::size_t>(in.head)].total_angle;
    int below = -1, highest = -1;
    for (int o : outgoing[static_cast<std::size_t>(in.head)]) {
      if (o == twin[static_cast<std::size_t>(d)]) continue;
      const double a = darts[static_cast<std::size_t>(o)].out_angle;
      if (a < in.back_angle && (below < 0 || a > darts[static_cast<std::size_t>(below)].out_angle)) below = o;
      if (highest < 0 || a > darts[static_cast<std::size_t>(highest)].out_angle) highest = o;
    }
    if (below >= 0) {
      interior = in.back_angle - darts[static_cast<std::size_t>(below)].out_angle;
      return below;
    }
    if (highest >= 0) {
      interior = in.back_angle - darts[static_cast<std::size_t>(highest)].out_angle + total;
      return highest;
    }
    interior = total;   // a dead end: turn around
    return twin[static_cast<std::size_t>(d)] >= 0 ? twin[static_cast<std::size_t>(d)] : d;
  };

  std::vector<char> visited(darts.size(), 0);
  for (int start = 0; start < static_cast<int>(darts.size()); ++start) {
    if (visited[static_cast<std::size_t>(start)]) continue;
    SkeletonPatch patch;
    bool angles_ok = true;
    int d = start;
    do {
      visited[static_cast<std::size_t>(d)] = 1;
      patch.arcs.push_back(darts[static_cast<std::size_t>(d)].arc);
      patch.forward.push_back(darts[static_cast<std::size_t>(d)].forward);
      double interior = 0;
      d = next(d, interior);
      const int quarters = static_cast<int>(std::lround(interior / (M_PI / 2)));
      patch.corner_quarters.push_back(quarters);
      if (quarters == 1) ++patch.corners;
      if (quarters != 1 && quarters != 2) angles_ok = false;
    } while (d != start && !visited[static_cast<std::size_t>(d)]);
    if (d != start) angles_ok = false;   // the traversal did not close up: inconsistent frames
    patch.rectangle = angles_ok && patch.corners == 4;
    if (patch.rectangle) patch.sides = rectangle_sides(patch);
    skeleton.patches.push_back(patch);
  }
}

}  // namespace rq
