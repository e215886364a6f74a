// Quad extraction (docs/design.md §10): every a×b integer patch becomes an a×b grid
// of quads on the input surface, sharing the grid points on patch borders.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "ricciquad/layout/layout.h"
#include "ricciquad/mesh/mesh.h"
#include "ricciquad/quantize/quantize.h"
#include "ricciquad/trace/skeleton.h"
#include "ricciquad/trace/surface_point.h"

namespace rq {

/// An all-quad mesh.
struct QuadMesh {
  Eigen::MatrixXd V;                     // #V×3 positions
  Eigen::MatrixXi Q;                     // #Q×4 vertex indices, counter-clockwise
  std::vector<int> singular_vertices;    // the quad vertices at skeleton cones and corners
  std::vector<SurfacePoint> points;      // where each quad vertex lies on the input surface
};

/// Builds the quad mesh of a quantized skeleton: arc grid points at equal uv-length fractions
/// along each arc (shared by both neighbouring patches), patch interior points by embed_grid
/// (the Coons blend of those border points in the patch's uv rectangle, or the Tutte embedding
/// where the blend folds: every grid quad convex in uv), located on the surface in the patch developed from
/// `seamless_uv` and placed on V by barycentric coordinates. The map is not re-solved as a whole
/// with integer constraints: each patch's grid is embedded in its own real rectangle, sharing
/// the border points with its neighbours. A patch with 0 segments
/// across (collapsed, collapsible_arcs) gets no quads: the points of its two long sides are
/// glued into one vertex each, kept at a cone or corner. Throws InputError
/// when the skeleton has no patches or `quantization` does not fit it (sizes, zero arcs,
/// unequal opposite sides), NumericalError when a grid point cannot be located on the surface.
QuadMesh extract_quads(const Mesh& mesh, const Eigen::MatrixXd& V, const Layout& seamless_uv,
                       const Skeleton& skeleton, const Quantization& quantization);

}  // namespace rq
