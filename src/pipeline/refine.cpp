// `ricciquad refine`: bounded Loop subdivision.
#include "ricciquad/pipeline/refine.h"

#include <cmath>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/loop_subdivision.h"

namespace rq {

TriangleArrays refine_mesh(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, int times) {
  if (times < 1)
    throw InputError("refine: --times " + std::to_string(times) + " is not a number of subdivision rounds; use 1 or more");
  const double faces = static_cast<double>(F.rows()) * std::pow(4.0, times);
  if (faces > kMaxRefinedFaces) {
    int fits = 0;
    while (static_cast<double>(F.rows()) * std::pow(4.0, fits + 1) <= kMaxRefinedFaces) ++fits;
    throw InputError("refine: --times " + std::to_string(times) + " would make " + std::to_string(F.rows()) +
                     "·4^" + std::to_string(times) + " faces, more than the limit of 50,000,000; use --times " +
                     std::to_string(fits) + " or less");
  }
  return loop_subdivision(V, F, times);
}

}  // namespace rq
