// Checks on a flatten result's per-corner uv, recomputed from the uv alone (not from the report).
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "ricciquad/mesh/mesh.h"
#include "ricciquad/pipeline/flatten.h"

namespace rq {

/// Angle sum at every vertex recomputed from the per-corner uv (the written layout).
inline std::vector<double> uv_angle_sums(const FlattenResult& r) {
  std::vector<double> sums(static_cast<std::size_t>(r.V.rows()), 0.0);
  for (int f = 0; f < r.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d p = r.uv.row(3 * f + k), a = r.uv.row(3 * f + (k + 1) % 3), b = r.uv.row(3 * f + (k + 2) % 3);
      const Eigen::Vector2d e1 = a - p, e2 = b - p;
      sums[r.F(f, k)] += std::atan2(e1.x() * e2.y() - e1.y() * e2.x(), e1.dot(e2));   // signed: inverted → negative
    }
  return sums;
}

inline void expect_angle_sums_match_targets(const FlattenResult& r) {
  const std::vector<double> sums = uv_angle_sums(r);
  for (int v = 0; v < r.V.rows(); ++v)
    ASSERT_NEAR(sums[v], r.cones.target_angle[v], 1e-9) << "vertex " << v;
}

inline void expect_no_inverted_triangle(const FlattenResult& r) {
  for (int f = 0; f < r.F.rows(); ++f) {
    const Eigen::Vector2d a = r.uv.row(3 * f), b = r.uv.row(3 * f + 1), c = r.uv.row(3 * f + 2);
    const Eigen::Vector2d e1 = b - a, e2 = c - a;
    ASSERT_GT(e1.x() * e2.y() - e1.y() * e2.x(), 0) << "face " << f;
  }
}

/// Seamlessness read off the uv alone: across every interior edge the two faces' copies of the
/// edge differ by a rotation by k·π/2 (and have equal length); every boundary edge is horizontal
/// or vertical. Tolerances are relative to the edge length.
inline void expect_seamless_and_aligned(const FlattenResult& r, double tolerance) {
  const Mesh mesh(static_cast<int>(r.V.rows()), r.F);
  double worst_rotation = 0, worst_length = 0, worst_alignment = 0;
  for (int e = 0; e < mesh.nEdges(); ++e) {
    const Halfedge h = mesh.halfedge(Edge{e}), t = mesh.twin(h);
    const Eigen::Vector2d d1 = r.uv.row(mesh.next(h).idx) - r.uv.row(h.idx);   // tail→head in h's face
    if (mesh.isBoundary(t)) {
      worst_alignment = std::max(worst_alignment, std::min(std::abs(d1.x()), std::abs(d1.y())) / d1.norm());
      continue;
    }
    const Eigen::Vector2d d2 = r.uv.row(t.idx) - r.uv.row(mesh.next(t).idx);   // the same direction in t's face
    const double angle = std::atan2(d1.x() * d2.y() - d1.y() * d2.x(), d1.dot(d2));
    worst_rotation = std::max(worst_rotation, std::abs(angle - M_PI / 2 * std::round(angle / (M_PI / 2))));
    worst_length = std::max(worst_length, std::abs(d1.norm() - d2.norm()) / d1.norm());
  }
  EXPECT_LE(worst_rotation, tolerance);
  EXPECT_LE(worst_length, tolerance);
  EXPECT_LE(worst_alignment, tolerance);
}

}  // namespace rq
