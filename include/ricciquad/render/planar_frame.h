// Where a planar scene lands in a picture: its xy bounding box, scaled uniformly into the
// picture with a margin, y pointing up (docs/design.md §11).
#pragma once
#include <Eigen/Core>

#include "ricciquad/render/scene.h"

namespace rq {

/// The affine map from the scene's xy plane to picture coordinates (x right, y down).
struct PlanarFrame {
  double width = 0, height = 0;             // picture size (pixels, or SVG user units)
  double scale = 1;                         // picture units per xy unit (same in x and y)
  Eigen::Vector2d xy_min = Eigen::Vector2d::Zero();   // lower-left corner of the drawn box
  double margin = 0;                        // blank border on each side, picture units

  /// Picture coordinates of the xy part of a scene point.
  Eigen::Vector2d to_picture(const Eigen::Vector3d& point) const;
  /// A length given as a fraction of the picture's larger side (line widths, dot radii).
  double size(double fraction) const;
};

/// The frame of `scene` at `width` picture units: the bounding box of the surface, fitted
/// into width − 2·margin, the height following from the aspect ratio (rounded to whole units,
/// so a PNG of that size shows it exactly). Throws InputError when
/// the surface has no extent in x or in y.
PlanarFrame planar_frame(const Scene& scene, double width);

}  // namespace rq
