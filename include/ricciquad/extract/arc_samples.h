// Points along skeleton arcs at equal uv-length fractions (docs/design.md §10): both patches beside an
// arc see the same grid points, so the quad mesh is conforming.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "ricciquad/layout/layout.h"
#include "ricciquad/mesh/mesh.h"
#include "ricciquad/trace/polyline_pieces.h"
#include "ricciquad/trace/skeleton.h"

namespace rq {

/// The n+1 points at uv-length fractions k/n, k = 0..n, along the polyline of `arc` (from its
/// `from` node to its `to` node); throws InputError when n < 1.
std::vector<SurfacePoint> arc_subdivision(const Mesh& mesh, const CornerData<Eigen::Vector2d>& uv,
                                          const Skeleton& skeleton, int arc, int n);

}  // namespace rq
