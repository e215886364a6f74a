// Equal-fraction subdivision points along skeleton arcs.
#include "ricciquad/extract/arc_samples.h"

#include <algorithm>
#include <string>

#include "ricciquad/core/error.h"

namespace rq {

std::vector<SurfacePoint> arc_subdivision(const Mesh& mesh, const CornerData<Eigen::Vector2d>& uv,
                                          const Skeleton& skeleton, int arc, int n) {
  if (n < 1)
    throw InputError("extract: skeleton arc " + std::to_string(arc) + " has " + std::to_string(n) +
                     " segments; quantize with min_segments ≥ 1");
  const SkeletonArc& a = skeleton.arcs[static_cast<std::size_t>(arc)];
  const std::vector<ArcPiece> pieces = arc_pieces(mesh, uv, a.points, arc);
  double total = 0;
  for (const ArcPiece& p : pieces) total += p.length;
  if (!(total > 0)) throw NumericalError("extract: skeleton arc " + std::to_string(arc) + " has zero uv length");
  std::vector<SurfacePoint> samples{a.points.front()};
  std::size_t piece = 0;
  double start = 0;   // uv length before `piece`
  for (int k = 1; k < n; ++k) {
    const double s = total * k / n;
    while (piece + 1 < pieces.size() && start + pieces[piece].length < s) start += pieces[piece++].length;
    const ArcPiece& p = pieces[piece];
    const double t = p.length > 0 ? std::min(std::max((s - start) / p.length, 0.0), 1.0) : 0.0;
    const int f = p.face;
    const Eigen::Vector3i corners(mesh.vertex(Face{f}, 0).idx, mesh.vertex(Face{f}, 1).idx, mesh.vertex(Face{f}, 2).idx);
    samples.push_back(face_point(f, corners, (1 - t) * p.from + t * p.to));
  }
  samples.push_back(a.points.back());
  return samples;
}

}  // namespace rq
