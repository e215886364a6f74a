// Preconditions of the planar pictures (docs/design.md §11): a consistent, finite scene in the xy plane.
#pragma once
#include <Eigen/Core>
#include <string>

#include "ricciquad/render/scene.h"

namespace rq {

/// Whether the #n×3 points are planar: all z equal within 1e-9 of their bounding-box diagonal.
bool is_planar(const Eigen::MatrixXd& points);

/// Throws InputError unless the #n×3 points are finite and planar: all z equal within 1e-9 of
/// their bounding-box diagonal (--svg/--png draw planar inputs; surfaces get --html).
void require_planar(const Eigen::MatrixXd& points);

/// A number as the pictures' error messages show it (6 significant digits).
std::string message_number(double value);

/// Throws InputError unless the scene can be drawn in its xy plane: a non-empty surface, layer
/// shapes that match it (uv #F·3×2, cross field #F×3, quads #Q×4), indices in range, finite
/// values, and every point of every layer planar (require_planar).
void require_planar_scene(const Scene& scene);

}  // namespace rq
