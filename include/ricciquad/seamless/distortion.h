// Conformal distortion of a parametrization (report key `distortion`).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "ricciquad/layout/layout.h"
#include "ricciquad/mesh/mesh.h"

namespace rq {

/// σ1/σ2 statistics of the affine maps from the input triangles to their uv triangles.
struct Distortion {
  double mean = 1;     // area-weighted (input area) over the non-inverted triangles
  double max = 1;      // over the non-inverted triangles
  int inverted = 0;    // triangles with signed uv area ≤ 0
  int degenerate = 0;  // input triangles of zero area (skipped)
};

/// The distortion of one triangle.
struct FaceDistortion {
  double ratio = 1;        // σ1/σ2 (+∞ when inverted)
  double area = 0;         // of the input triangle; 0 when it is degenerate (then ratio is 1)
  bool inverted = false;   // signed uv area ≤ 0
};

/// σ1/σ2 of the affine map of every input triangle (#V×3 or #V×2 positions V) to its uv
/// triangle in `layout`, with the input area and orientation, per face.
std::vector<FaceDistortion> face_distortion(const Mesh& mesh, const Eigen::MatrixXd& V, const Layout& layout);

/// Ratio of the singular values σ1 ≥ σ2 of the Jacobian of the per-triangle affine map from
/// #V×3 (or #V×2) positions V to the per-corner uv of `layout` (1 = conformal).
Distortion conformal_distortion(const Mesh& mesh, const Eigen::MatrixXd& V, const Layout& layout);

}  // namespace rq
