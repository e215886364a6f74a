// Element quality of a quad mesh: Verdict scaled Jacobian, corner angles, edge ratios, valences.
#include "ricciquad/metrics/quad_quality.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "ricciquad/core/error.h"
#include "ricciquad/metrics/face_arrays.h"
#include "ricciquad/metrics/polygon_edges.h"

namespace rq {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Unit normal the corners of p0..p3 are signed against (zero when it vanishes).
Eigen::Vector3d signing_normal(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                               const Eigen::Vector3d& p3, const Eigen::Vector3d& reference) {
  const Eigen::Vector3d n = reference.squaredNorm() > 0 ? reference : Eigen::Vector3d((p2 - p0).cross(p3 - p1));
  const double length = n.norm();
  return length > 0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
}

// Corner angle in [0, 2π) between the edges to the next and previous corner, reflex when they
// turn clockwise about n; NaN-free: a zero-length edge gives −1 (no angle).
double corner_angle(const Eigen::Vector3d& toNext, const Eigen::Vector3d& toPrev, const Eigen::Vector3d& n) {
  if (!(toNext.squaredNorm() > 0 && toPrev.squaredNorm() > 0)) return -1;
  const Eigen::Vector3d cross = toNext.cross(toPrev);
  const double sine = n.dot(cross) < 0 ? -cross.norm() : cross.norm();
  const double angle = std::atan2(sine, toNext.dot(toPrev));
  return angle < 0 ? angle + 2 * kPi : angle;
}

// The per-quad reference of reference_normals (empty, 1×3 or #Q×3), checked.
Eigen::Vector3d reference_of(const Eigen::MatrixXd& normals, Eigen::Index q) {
  if (normals.size() == 0) return Eigen::Vector3d::Zero();
  return normals.row(normals.rows() == 1 ? 0 : q).transpose();
}

void check_reference_normals(const Eigen::MatrixXd& normals, Eigen::Index nQuads) {
  if (normals.size() == 0) return;
  if (normals.cols() != 3 || (normals.rows() != 1 && normals.rows() != nQuads))
    throw InputError("quad quality: reference normals are " + std::to_string(normals.rows()) + "×" +
                     std::to_string(normals.cols()) + "; pass none, 1×3 or #Q×3 (" + std::to_string(nQuads) + "×3)");
  for (Eigen::Index r = 0; r < normals.rows(); ++r)
    if (!normals.row(r).allFinite() || normals.row(r).squaredNorm() == 0)
      throw InputError("quad quality: reference normal " + std::to_string(r) +
                       " is zero or not finite; pass a non-zero direction");
}

// Valence (edge count) histograms of interior and boundary vertices.
void fill_valences(const Eigen::MatrixXd& V, const Eigen::MatrixXi& Q, QuadQuality& out) {
  const EdgeGroups groups = group_polygon_edges(Q);
  std::vector<int> valence(static_cast<std::size_t>(V.rows()), 0);
  std::vector<char> boundary(static_cast<std::size_t>(V.rows()), 0), referenced(valence.size(), 0);
  for (Eigen::Index i = 0; i < Q.size(); ++i) referenced[Q.data()[i]] = 1;
  for (int g = 0; g < groups.size(); ++g) {
    const int h = groups.halfedge(g, 0);
    for (int v : {polygon_halfedge_tail(Q, h), polygon_halfedge_head(Q, h)}) {
      ++valence[v];
      if (groups.count(g) == 1) boundary[v] = 1;
    }
  }
  for (std::size_t v = 0; v < valence.size(); ++v)
    if (referenced[v]) ++(boundary[v] ? out.boundary_valence : out.interior_valence)[valence[v]];
}

}  // namespace

double quad_scaled_jacobian(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                            const Eigen::Vector3d& p3, const Eigen::Vector3d& reference) {
  const Eigen::Vector3d n = signing_normal(p0, p1, p2, p3, reference);
  if (n.squaredNorm() == 0) return 0.0;
  const Eigen::Vector3d p[4] = {p0, p1, p2, p3};
  double smallest = 1.0;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d toNext = p[(i + 1) % 4] - p[i], toPrev = p[(i + 3) % 4] - p[i];
    const double lengths = toNext.norm() * toPrev.norm();
    if (!(lengths > 0)) return 0.0;
    smallest = std::min(smallest, n.dot(toNext.cross(toPrev)) / lengths);
  }
  return std::max(-1.0, smallest);
}

QuadQuality quad_quality(const Eigen::MatrixXd& V, const Eigen::MatrixXi& Q, const Eigen::MatrixXd& reference_normals) {
  check_face_arrays(V, Q, 4, "quad quality");
  check_reference_normals(reference_normals, Q.rows());
  QuadQuality out;
  const Eigen::Index nQuads = Q.rows();
  out.scaled_jacobian.resize(nQuads);
  out.edge_ratio.resize(nQuads);
  double angleDeviationSum = 0;
  for (Eigen::Index q = 0; q < nQuads; ++q) {
    Eigen::Vector3d p[4];
    for (int k = 0; k < 4; ++k) p[k] = V.row(Q(q, k)).transpose();
    const Eigen::Vector3d reference = reference_of(reference_normals, q);
    out.scaled_jacobian[q] = quad_scaled_jacobian(p[0], p[1], p[2], p[3], reference);
    const Eigen::Vector3d n = signing_normal(p[0], p[1], p[2], p[3], reference);
    double shortest = std::numeric_limits<double>::infinity(), longest = 0;
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d toNext = p[(i + 1) % 4] - p[i], toPrev = p[(i + 3) % 4] - p[i];
      shortest = std::min(shortest, toNext.norm());
      longest = std::max(longest, toNext.norm());
      const double angle = corner_angle(toNext, toPrev, n);
      const double deviation = angle < 0 ? 90.0 : std::abs(angle - kPi / 2) * 180.0 / kPi;
      angleDeviationSum += deviation;
      out.max_angle_deviation = std::max(out.max_angle_deviation, deviation);
    }
    out.edge_ratio[q] = shortest > 0 ? longest / shortest : std::numeric_limits<double>::infinity();
    if (out.scaled_jacobian[q] <= 0) ++out.inverted;
  }
  out.min_scaled_jacobian = out.scaled_jacobian.minCoeff();
  out.max_scaled_jacobian = out.scaled_jacobian.maxCoeff();
  out.mean_scaled_jacobian = out.scaled_jacobian.mean();
  out.mean_edge_ratio = out.edge_ratio.mean();
  out.max_edge_ratio = out.edge_ratio.maxCoeff();
  out.mean_angle_deviation = angleDeviationSum / static_cast<double>(4 * nQuads);
  fill_valences(V, Q, out);
  return out;
}

}  // namespace rq
