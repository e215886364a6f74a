// Quad extraction (docs/design.md §10): every a×b integer patch becomes an a×b grid
// of quads on the input surface, sharing the grid points on patch borders.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "ricciquad/layout/seamless_map.h"
#include "ricciquad/mesh/mesh.h"
#include "ricciquad/quantize/quantize.h"
#include "ricciquad/trace/skeleton.h"
#include "ricciquad/trace/surface_point.h"

namespace rq {

/// The integer grid of one patch: the quad vertex at every integer point (i, j) of its
/// width × height rectangle, the patch's chart of the integer-grid map.
struct PatchGrid {
  int patch = -1;            // index into Skeleton::patches
  int width = 0, height = 0;
  std::vector<int> vertex;   // (width + 1)·(height + 1) quad vertices, row j at j·(width + 1)
  int at(int i, int j) const { return vertex[static_cast<std::size_t>(j * (width + 1) + i)]; }
};

/// An all-quad mesh.
struct QuadMesh {
  Eigen::MatrixXd V;                     // #V×3 positions
  Eigen::MatrixXi Q;                     // #Q×4 vertex indices, counter-clockwise
  std::vector<int> singular_vertices;    // the quad vertices at skeleton cones and corners
  std::vector<int> feature_vertices;     // the quad vertices on feature arcs (ArcKind::Feature), sorted
  std::vector<SurfacePoint> points;      // where each quad vertex lies on the input surface
  /// One per patch that has quads (a collapsed patch has none): its quads are exactly the grid
  /// cells, (at(i, j), at(i+1, j), at(i+1, j+1), at(i, j+1)), in this order of grids and cells.
  std::vector<PatchGrid> grids;
};

/// Builds the quad mesh of a quantized skeleton: arc grid points at equal uv-length fractions
/// along each arc (shared by both neighbouring patches), patch interior points by embed_grid
/// (the Coons blend of those border points in the patch's uv rectangle, or the Tutte embedding
/// where the blend folds: every grid quad convex in uv), located on the surface in the patch developed from
/// `seamless_uv` and placed on V by barycentric coordinates. The map is not re-solved as a whole
/// with integer constraints: each patch's grid is embedded in its own real rectangle, sharing
/// the border points with its neighbours. A patch with 0 segments
/// across (collapsed, collapsible_arcs) gets no quads: the points of its two long sides are
/// glued into one vertex each, kept at a cone or corner. Throws InputError when the skeleton
/// has no patches, std::logic_error (a broken contract between the stages) when `quantization`
/// or V do not fit the skeleton and the map (sizes, zero arcs, unequal opposite sides),
/// NumericalError when a grid point cannot be located on the surface.
QuadMesh extract_quads(const SeamlessMap& map, const Eigen::MatrixXd& V, const Skeleton& skeleton,
                       const Quantization& quantization);

}  // namespace rq
