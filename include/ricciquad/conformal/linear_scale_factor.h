// The linearized conformal factor of a cone set (docs/design.md §4a): the first Newton step of
// the Ricci flow from the input metric, one back substitution per cone set.
#pragma once
#include <memory>
#include <utility>
#include <vector>

#include "ricciquad/conformal/sparse_cholesky.h"
#include "ricciquad/mesh/mesh.h"

namespace rq {

/// Solves L·u = Θ − Θ̂ for the log scale factor u, with L the cotan Laplacian of the input
/// lengths, Θ the input's angle sums and Θ̂ the targets (vertex 0 pinned to u = 0: both sides
/// sum to 0 by Gauss–Bonnet). That is the linear conformal flattening of Ben-Chen, Gotsman and
/// Bunin 2008, "Conformal flattening by curvature prescription and metric scaling", and the
/// first Newton step of ricci_flow from u = 0; it tells where a cone set shrinks and stretches
/// the surface, to first order. L is factorized once, in the constructor.
class LinearScaleFactor {
 public:
  /// Throws NumericalError when L is singular even with a diagonal shift (degenerate triangles).
  LinearScaleFactor(const Mesh& mesh, const EdgeData<double>& lengths);

  /// u for the targets: 2π inside and π on the boundary, except the listed (vertex, angle sum)
  /// pairs.
  VertexData<double> solve(const std::vector<std::pair<int, double>>& targets) const;

  /// How u changes per radian the target angle sum at vertex v drops: L⁻¹·e_v (zero for the
  /// pinned vertex 0). solve is linear in the targets, so a cone set's u is the u of another
  /// plus a combination of these columns.
  VertexData<double> unit_response(int v) const;

 private:
  const Mesh& mesh_;
  VertexData<double> angle_sums_;
  LaplacianPattern pattern_;
  std::unique_ptr<SparseCholesky> solver_;
};

}  // namespace rq
