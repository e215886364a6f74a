// `ricciquad refine`: Loop subdivision with a bound on the output size (docs/design.md §2).
#pragma once
#include <Eigen/Core>

#include "ricciquad/mesh/generators.h"

namespace rq {

/// Largest face count `refine_mesh` will produce.
constexpr double kMaxRefinedFaces = 50e6;

/// `times` rounds of Loop subdivision (loop_subdivision.h; Loop 1987): input vertices keep
/// their indices, new ones follow. Throws InputError when times < 1 or the result would have
/// more than kMaxRefinedFaces faces (#F·4^times), saying which --times fits.
TriangleArrays refine_mesh(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, int times);

}  // namespace rq
