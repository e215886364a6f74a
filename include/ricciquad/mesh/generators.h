// Procedural meshes for analytic tests and benchmarks.
#pragma once
#include <Eigen/Core>

namespace rq {

/// A triangle mesh given as arrays.
struct TriangleArrays {
  Eigen::MatrixXd V;   // #V×3
  Eigen::MatrixXi F;   // #F×3, counter-clockwise seen from +z / outside
};

/// [0,width]×[0,height] split into nx×ny squares, each cut into two triangles; z = 0.
TriangleArrays grid_rectangle(int nx, int ny, double width, double height);

/// Closed surface of the cube [−1,1]³ with n×n squares per side (two triangles each);
/// with `spherical` the vertices are pushed onto the unit sphere.
TriangleArrays cube_surface(int n, bool spherical);

/// Torus of revolution with major radius R, minor radius r, n_major×n_minor quads split in two.
TriangleArrays torus(int n_major, int n_minor, double R, double r);

}  // namespace rq
