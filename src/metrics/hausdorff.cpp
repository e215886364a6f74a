// Sampled Hausdorff distance between two meshes, exact point–surface distances via a TriangleTree.
#include "ricciquad/metrics/hausdorff.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "ricciquad/core/error.h"
#include "ricciquad/metrics/face_arrays.h"
#include "ricciquad/metrics/triangle_tree.h"

namespace rq {

namespace {

// Samples per triangle after the vertices: 3 edge midpoints, the centroid, 3 interior points.
constexpr int kSamplesPerTriangle = 7;

// Largest distance from the samples of (V, T) to the tree; consecutive samples of one triangle
// are close, so each query is seeded with the previous answer's triangle.
double largest_distance(const Eigen::MatrixXd& samples, const TriangleTree& tree) {
  double largest2 = 0;
  int hint = -1;
  for (Eigen::Index s = 0; s < samples.rows(); ++s) {
    const ClosestPoint c = tree.closest_point(samples.row(s).transpose(), hint);
    hint = c.triangle;
    largest2 = std::max(largest2, c.squared_distance);
  }
  return std::sqrt(largest2);
}

}  // namespace

Eigen::MatrixXd surface_samples(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  std::vector<char> referenced(static_cast<std::size_t>(V.rows()), 0);
  for (Eigen::Index i = 0; i < F.size(); ++i) referenced[F.data()[i]] = 1;
  const Eigen::Index nReferenced = std::count(referenced.begin(), referenced.end(), 1);
  Eigen::MatrixXd S(nReferenced + kSamplesPerTriangle * F.rows(), 3);
  Eigen::Index row = 0;
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    if (referenced[v]) S.row(row++) = V.row(v);
  const double major = 2.0 / 3.0, minor = 1.0 / 6.0;
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    const Eigen::RowVector3d a = V.row(F(t, 0)), b = V.row(F(t, 1)), c = V.row(F(t, 2));
    S.row(row++) = 0.5 * (a + b);
    S.row(row++) = 0.5 * (b + c);
    S.row(row++) = 0.5 * (c + a);
    S.row(row++) = (a + b + c) / 3.0;
    S.row(row++) = major * a + minor * b + minor * c;
    S.row(row++) = minor * a + major * b + minor * c;
    S.row(row++) = minor * a + minor * b + major * c;
  }
  return S;
}

Hausdorff hausdorff_distance(const Eigen::MatrixXd& VA, const Eigen::MatrixXi& FA, const Eigen::MatrixXd& VB,
                             const Eigen::MatrixXi& FB) {
  check_face_arrays(VA, FA, 0, "Hausdorff distance, mesh A");
  check_face_arrays(VB, FB, 0, "Hausdorff distance, mesh B");
  Hausdorff h;
  h.diagonal_b = referenced_bbox_diagonal(VB, FB);
  if (!(h.diagonal_b > 0))
    throw InputError("Hausdorff distance, mesh B: every vertex coincides (zero bounding-box diagonal); "
                     "pass a mesh with extent");
  const Eigen::MatrixXi TA = triangles_of_faces(FA), TB = triangles_of_faces(FB);
  h.a_to_b = largest_distance(surface_samples(VA, TA), TriangleTree(VB, TB));
  h.b_to_a = largest_distance(surface_samples(VB, TB), TriangleTree(VA, TA));
  h.symmetric = std::max(h.a_to_b, h.b_to_a);
  h.a_to_b_percent = 100.0 * h.a_to_b / h.diagonal_b;
  h.b_to_a_percent = 100.0 * h.b_to_a / h.diagonal_b;
  h.symmetric_percent = 100.0 * h.symmetric / h.diagonal_b;
  return h;
}

}  // namespace rq
