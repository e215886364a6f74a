// Loop subdivision of triangle meshes (`ricciquad refine`, docs/design.md §2).
#pragma once
#include <Eigen/Core>

#include "ricciquad/mesh/generators.h"

namespace rq {

/// `times` rounds of Loop subdivision (Loop 1987) with Warren's weights β = 3/(8n), 3/16 for
/// n = 3, of the #V×3 / #F×3 oriented manifold mesh V, F. Boundary edges and vertices follow the
/// cubic B-spline rules (1/2, 1/2 and 1/8, 3/4, 1/8) so boundaries stay boundaries; boundary
/// vertices whose two boundary edges bend by more than 30° in the input are corners and stay
/// fixed. Vertices 0..#V−1 keep their index (moved by the even rule); new edge vertices follow.
/// Each round splits face f into faces 4f..4f+3. Throws InputError when times < 0, the mesh is
/// not manifold (rq::Mesh) or the result would exceed 2^31 indices.
TriangleArrays loop_subdivision(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, int times);

}  // namespace rq
