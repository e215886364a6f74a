// Checks that a scene can be drawn as a planar picture.
#include "ricciquad/render/planar_scene_check.h"

#include <cmath>
#include <sstream>
#include <string>

#include "ricciquad/core/error.h"

namespace rq {
namespace {

void require_shape(const Eigen::MatrixXd& values, Eigen::Index rows, Eigen::Index cols, const std::string& layer) {
  if (values.size() == 0) return;   // an absent layer
  if (values.rows() != rows || values.cols() != cols)
    throw InputError("picture: the scene's " + layer + " is " + std::to_string(values.rows()) + "×" +
                     std::to_string(values.cols()) + ", expected " + std::to_string(rows) + "×" +
                     std::to_string(cols) + " (build the scene with scene_of)");
  if (!values.allFinite())
    throw InputError("picture: the scene's " + layer + " has a non-finite value (NaN or infinity)");
}

void require_indices(const Eigen::MatrixXi& indices, Eigen::Index points, const std::string& layer) {
  for (Eigen::Index row = 0; row < indices.rows(); ++row)
    for (Eigen::Index k = 0; k < indices.cols(); ++k)
      if (indices(row, k) < 0 || indices(row, k) >= points)
        throw InputError("picture: " + layer + " " + std::to_string(row) + " names vertex " +
                         std::to_string(indices(row, k)) + ", but there are " + std::to_string(points) +
                         " vertices");
}

void require_finite_rows(const Eigen::MatrixXd& points, const std::string& element) {
  for (Eigen::Index row = 0; row < points.rows(); ++row)
    if (!points.row(row).allFinite())
      throw InputError("picture: " + element + " " + std::to_string(row) +
                       " has a non-finite coordinate (NaN or infinity)");
}

/// Every point the picture draws, stacked as #n×3 rows.
Eigen::MatrixXd scene_points(const Scene& scene) {
  Eigen::Index n = scene.V.rows() + scene.quad_V.rows() + static_cast<Eigen::Index>(scene.cones.size());
  for (const Eigen::MatrixXd& line : scene.skeleton) n += line.rows();
  Eigen::MatrixXd points(n, 3);
  Eigen::Index row = 0;
  auto append = [&](const Eigen::MatrixXd& block) {
    if (block.rows() == 0) return;
    points.middleRows(row, block.rows()) = block;
    row += block.rows();
  };
  append(scene.V);
  append(scene.quad_V);
  for (const Eigen::MatrixXd& line : scene.skeleton) append(line);
  for (const SceneCone& cone : scene.cones) points.row(row++) = cone.position.transpose();
  return points;
}

}  // namespace

std::string message_number(double value) {
  std::ostringstream text;
  text.precision(6);
  text << value;
  return text.str();
}

bool is_planar(const Eigen::MatrixXd& points) {
  if (points.rows() == 0) return true;
  const double diagonal = (points.colwise().maxCoeff() - points.colwise().minCoeff()).norm();
  return points.col(2).maxCoeff() - points.col(2).minCoeff() <= 1e-9 * diagonal;
}

void require_planar(const Eigen::MatrixXd& points) {
  if (points.rows() == 0) return;
  if (points.cols() != 3)
    throw InputError("picture: points must be #n×3, got " + std::to_string(points.cols()) + " columns");
  require_finite_rows(points, "vertex");
  const double diagonal = (points.colwise().maxCoeff() - points.colwise().minCoeff()).norm();
  const double z_range = points.col(2).maxCoeff() - points.col(2).minCoeff();
  if (!is_planar(points))
    throw InputError("picture: the input is not planar (z varies by " + message_number(z_range) +
                     " over a bounding-box diagonal of " + message_number(diagonal) +
                     "); --svg draws planar inputs in their xy plane, surfaces get --html (and --png through Chromium)");
}

void require_planar_scene(const Scene& scene) {
  if (scene.F.rows() == 0 || scene.V.rows() == 0)
    throw InputError("picture: the scene has no surface to draw (no vertices or no triangles)");
  if (scene.V.cols() != 3 || scene.F.cols() != 3)
    throw InputError("picture: the surface must be #V×3 positions and #F×3 triangles");
  require_indices(scene.F, scene.V.rows(), "triangle");
  require_shape(scene.uv, 3 * scene.F.rows(), 2, "uv");
  require_shape(scene.cross_field, scene.F.rows(), 3, "cross field");
  if ((scene.quad_V.size() > 0 && scene.quad_V.cols() != 3) || (scene.quad_Q.size() > 0 && scene.quad_Q.cols() != 4))
    throw InputError("picture: the quad mesh must be #QV×3 positions and #Q×4 indices");
  require_indices(scene.quad_Q, scene.quad_V.rows(), "quad");
  for (std::size_t i = 0; i < scene.skeleton.size(); ++i) {
    if (scene.skeleton[i].size() > 0 && scene.skeleton[i].cols() != 3)
      throw InputError("picture: skeleton polyline " + std::to_string(i) + " must be #points×3");
    require_finite_rows(scene.skeleton[i], "skeleton polyline " + std::to_string(i) + " point");
  }
  require_finite_rows(scene.V, "vertex");
  require_finite_rows(scene.quad_V, "quad vertex");
  for (std::size_t i = 0; i < scene.cones.size(); ++i)
    if (!scene.cones[i].position.allFinite())
      throw InputError("picture: cone " + std::to_string(i) + " has a non-finite position (NaN or infinity)");
  if (!std::isfinite(scene.checker_size))
    throw InputError("picture: the scene's checker size is not finite");
  require_planar(scene_points(scene));
}

}  // namespace rq
