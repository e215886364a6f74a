// What a picture shows (docs/design.md §11): the surface with its seamless map, the cones, the skeleton
// and the quad mesh, each an optional layer, shared by the planar (cairo) and 3D (HTML) views.
#pragma once
#include <Eigen/Core>
#include <vector>

namespace rq {

/// A singular vertex drawn as a dot coloured by valence.
struct SceneCone {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  int valence = 4;
  bool boundary = false;
};

/// Everything a picture may draw; empty members are layers that are not available.
struct Scene {
  Eigen::MatrixXd V;                    // #V×3 surface positions
  Eigen::MatrixXi F;                    // #F×3 triangles
  Eigen::MatrixXd uv;                   // #F·3×2 seamless map per corner (checkerboard), or empty
  Eigen::MatrixXd cross_field;          // #F×3 unit direction of the map's u axis per face, or empty
  std::vector<SceneCone> cones;
  std::vector<Eigen::MatrixXd> skeleton;   // separatrices, each #points×3
  Eigen::MatrixXd quad_V;               // #QV×3, or empty
  Eigen::MatrixXi quad_Q;               // #Q×4, or empty
  double checker_size = 0;              // uv width of one checkerboard square (0: not set)
};

/// Which layers to draw (the CLI's --draw list).
struct SceneLayers {
  bool checkerboard = true;
  bool cross_field = false;
  bool cones = true;
  bool skeleton = true;
  bool quads = true;
};

}  // namespace rq
