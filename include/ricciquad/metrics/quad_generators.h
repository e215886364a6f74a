// Procedural quad meshes for analytic tests and benchmarks of the quad-mesh metrics.
#pragma once
#include <Eigen/Core>

namespace rq {

/// A quad mesh given as arrays.
struct QuadArrays {
  Eigen::MatrixXd V;   // #V×3
  Eigen::MatrixXi Q;   // #Q×4, counter-clockwise seen from +z / outside
};

/// [0,width]×[0,height] (z = 0) split into nx×ny rectangles; vertex (i, j) is j·(nx+1)+i and
/// quad (i, j) is j·nx+i.
QuadArrays quad_grid(int nx, int ny, double width = 1.0, double height = 1.0);

/// Torus of revolution with major radius R, minor radius r as a closed n_major×n_minor quad grid.
QuadArrays quad_torus(int n_major, int n_minor, double R, double r);

}  // namespace rq
