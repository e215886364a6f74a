// One rectangular skeleton patch developed into a single plane chart (docs/design.md §10): the mesh
// faces over the patch unfolded edge by edge (across cuts too), so uv points of the patch's
// rectangle can be located on the surface.
#pragma once
#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "ricciquad/mesh/mesh.h"
#include "ricciquad/trace/surface_point.h"

namespace rq {

/// The patch frame: origin at the patch's first corner, x along side 0, y into the patch.
struct PatchFrame {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();   // in the chart of `seed_face`
  Eigen::Vector2d x_axis = Eigen::Vector2d::UnitX();  // unit; y axis is its quarter turn ccw
  int seed_face = -1;
  double width = 0, height = 0;                       // rectangle [0,width]×[0,height]
};

/// Faces of the patch with their corners in the patch frame, bucketed for point location.
struct PatchChart {
  std::vector<int> faces;
  std::vector<std::array<Eigen::Vector2d, 3>> corners;   // per face, ordered as its corners 0..2
  double inset = 0;
  int cells = 1;                                          // buckets per axis
  std::vector<std::vector<int>> buckets;                  // indices into `faces`
};

/// Develops the faces meeting the rectangle shrunk by `inset` (breadth-first from the seed face,
/// each neighbour placed rigidly on the shared edge, crossing only edges that meet the shrunk
/// rectangle, and an edge at a vertex flagged in `cone` only when 5 % of it lies inside, so the walk cannot wrap around a
/// cone into another sheet — on a helical patch around a handle that gave dozens; a face is placed
/// again wherever the walk reaches it at another position, as along a glued pair of sides). A tiny inset
/// (round-off level) suffices: faces beyond the patch's sides only touch the rectangle.
PatchChart develop_patch(const Mesh& mesh, const CornerData<Eigen::Vector2d>& uv, const PatchFrame& frame,
                         double inset, const VertexData<char>& cone);

/// The surface point at patch-frame position p (inside the shrunk rectangle), or nothing when
/// no developed face holds it. Containment is decided exactly (orient2d on the developed
/// corners); only a point no face holds exactly is taken from a face within −1e-9 barycentric.
std::optional<SurfacePoint> locate_in_patch(const Mesh& mesh, const PatchChart& chart, const PatchFrame& frame,
                                            const Eigen::Vector2d& p);

/// The same, but where several developed faces hold p (the development of a patch that winds
/// around a handle can overlap itself) the one whose point on V (#V×3) is nearest to `near`, a
/// neighbouring grid point's position: the sheet the patch continues on.
std::optional<SurfacePoint> locate_in_patch(const Mesh& mesh, const PatchChart& chart, const PatchFrame& frame,
                                            const Eigen::Vector2d& p, const Eigen::MatrixXd& V,
                                            const Eigen::Vector3d& near);

}  // namespace rq
