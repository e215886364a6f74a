// Fitting a planar scene into a picture.
#include "ricciquad/render/planar_frame.h"

#include <algorithm>
#include <cmath>

#include "ricciquad/core/error.h"
#include "ricciquad/render/planar_style.h"

namespace rq {

Eigen::Vector2d PlanarFrame::to_picture(const Eigen::Vector3d& point) const {
  return {margin + scale * (point.x() - xy_min.x()), height - margin - scale * (point.y() - xy_min.y())};
}

double PlanarFrame::size(double fraction) const { return fraction * std::max(width, height); }

PlanarFrame planar_frame(const Scene& scene, double width) {
  const Eigen::Vector2d lo = scene.V.leftCols(2).colwise().minCoeff().transpose();
  const Eigen::Vector2d hi = scene.V.leftCols(2).colwise().maxCoeff().transpose();
  const Eigen::Vector2d extent = hi - lo;
  if (!(extent.x() > 1e-12 * extent.norm() && extent.y() > 1e-12 * extent.norm()))
    throw InputError("picture: the surface has no extent in x or in y; --svg and --png draw planar inputs "
                     "lying in their xy plane");
  PlanarFrame frame;
  frame.width = width;
  frame.margin = kMargin * width;
  frame.scale = (width - 2 * frame.margin) / extent.x();
  frame.height = std::max(1.0, std::round(frame.scale * extent.y() + 2 * frame.margin));   // whole pixels
  frame.xy_min = lo;
  return frame;
}

}  // namespace rq
