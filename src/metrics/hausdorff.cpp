// Sampled Hausdorff distance between two meshes, exact point–surface distances via a TriangleTree.
#include "ricciquad/metrics/hausdorff.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <future>
#include <vector>

#include "ricciquad/core/error.h"
#include "ricciquad/metrics/face_arrays.h"
#include "ricciquad/metrics/triangle_tree.h"

namespace rq {

namespace {

constexpr int kSamplesPerTriangle = 7;   // after the vertices: 3 edge midpoints, centroid, 3 interior

// The samples of triangle a b c other than its corners.
std::array<Eigen::Vector3d, kSamplesPerTriangle> triangle_samples(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                                                  const Eigen::Vector3d& c) {
  const double major = 2.0 / 3.0, minor = 1.0 / 6.0;
  return {0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + a), (a + b + c) / 3.0, major * a + minor * b + minor * c,
          minor * a + major * b + minor * c, minor * a + minor * b + major * c};
}

// Largest distance from the surface_samples of (V, T) to the tree, exactly (up to rounding) as
// if every sample were queried, but skipping what cannot raise the running maximum m:
// - the distance to one triangle is a convex function, so when all three corners of a triangle
//   of (V, T) lie within m of the triangle nearest to the previous sample, so do all its samples;
// - a query may stop at any point within m (TriangleTree's good_enough).
// Consecutive samples are close, so each query is seeded with the previous answer's triangle.
double largest_distance(const Eigen::MatrixXd& V, const Eigen::MatrixXi& T, const TriangleTree& tree) {
  double largest2 = 0;
  int hint = -1;
  auto query = [&](const Eigen::Vector3d& p) {
    const ClosestPoint nearest = tree.closest_point(p, hint, largest2);
    hint = nearest.triangle;
    largest2 = std::max(largest2, nearest.squared_distance);
  };
  std::vector<char> referenced(static_cast<std::size_t>(V.rows()), 0);
  for (Eigen::Index i = 0; i < T.size(); ++i) referenced[T.data()[i]] = 1;
  for (Eigen::Index v = 0; v < V.rows(); ++v)
    if (referenced[v]) query(V.row(v).transpose());
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    const Eigen::Vector3d a = V.row(T(t, 0)), b = V.row(T(t, 1)), c = V.row(T(t, 2));
    if (std::max({tree.squared_distance(a, hint), tree.squared_distance(b, hint), tree.squared_distance(c, hint)}) <=
        largest2)
      continue;
    for (const Eigen::Vector3d& p : triangle_samples(a, b, c)) query(p);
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
  for (Eigen::Index t = 0; t < F.rows(); ++t)
    for (const Eigen::Vector3d& p : triangle_samples(V.row(F(t, 0)), V.row(F(t, 1)), V.row(F(t, 2))))
      S.row(row++) = p.transpose();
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
  // The two one-sided distances are independent: the second runs on another thread.
  std::future<double> b_to_a =
      std::async(std::launch::async, [&] { return largest_distance(VB, TB, TriangleTree(VA, TA)); });
  h.a_to_b = largest_distance(VA, TA, TriangleTree(VB, TB));
  h.b_to_a = b_to_a.get();
  h.symmetric = std::max(h.a_to_b, h.b_to_a);
  h.a_to_b_percent = 100.0 * h.a_to_b / h.diagonal_b;
  h.b_to_a_percent = 100.0 * h.b_to_a / h.diagonal_b;
  h.symmetric_percent = 100.0 * h.symmetric / h.diagonal_b;
  return h;
}

}  // namespace rq
