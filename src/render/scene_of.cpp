// Scenes of flatten and quad results.
#include "ricciquad/render/scene_of.h"

#include <Eigen/Dense>

namespace rq {

Eigen::MatrixXd cross_field_directions(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const Eigen::MatrixXd& uv) {
  Eigen::MatrixXd directions = Eigen::MatrixXd::Zero(F.rows(), 3);
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    Eigen::Matrix<double, 3, 2> edges;
    edges << b - a, c - a;
    Eigen::Matrix2d map;
    map << (uv.row(3 * f + 1) - uv.row(3 * f)).transpose(), (uv.row(3 * f + 2) - uv.row(3 * f)).transpose();
    if (!(std::abs(map.determinant()) > 0)) continue;   // a degenerate chart has no direction
    const Eigen::Vector3d u_axis = edges * map.inverse() * Eigen::Vector2d(1, 0);
    if (u_axis.norm() > 0 && u_axis.allFinite()) directions.row(f) = u_axis.normalized().transpose();
  }
  return directions;
}

Scene scene_of(const FlattenResult& flat) {
  Scene scene;
  scene.V = flat.V;
  scene.F = flat.F;
  for (const Cone& c : flat.cones.cones) scene.cones.push_back({c.position, c.valence, c.boundary});
  if (!flat.seamless) return scene;
  scene.uv = flat.uv;
  scene.cross_field = cross_field_directions(flat.V, flat.F, flat.uv);
  const Eigen::Vector2d lo = flat.uv.colwise().minCoeff(), hi = flat.uv.colwise().maxCoeff();
  scene.checker_size = (hi - lo).norm() / 32;
  return scene;
}

Scene scene_of(const QuadResult& result) {
  Scene scene = scene_of(result.flat);
  scene.skeleton = skeleton_polylines(result.skeleton, result.flat.V);
  scene.quad_V = result.quads.V;
  scene.quad_Q = result.quads.Q;
  if (result.quantization.target_size > 0) scene.checker_size = result.quantization.target_size;
  return scene;
}

Scene scene_of(const LoadedInput& input, const PlacedCones& placed) {
  Scene scene;
  scene.V = input.V;
  scene.F = input.F;
  const ConeSpec& spec = placed.cones.spec;
  for (const auto* list : {&spec.cones, &spec.corner_list})
    for (const ConeEntry& e : *list)
      scene.cones.push_back({input.V.row(*e.vertex).transpose(), e.valence, list == &spec.corner_list});
  return scene;
}

}  // namespace rq
