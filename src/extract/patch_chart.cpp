// Development of a patch's faces into its frame and point location there.
#include "ricciquad/extract/patch_chart.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <deque>
#include <unordered_map>

#include "ricciquad/trace/robust_predicates.h"

namespace rq {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Separating-axis test of a triangle against the box [lo, hi] (box axes, then edge normals).
bool triangle_meets_box(const std::array<Eigen::Vector2d, 3>& t, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  for (int d = 0; d < 2; ++d) {
    const double mn = std::min({t[0][d], t[1][d], t[2][d]}), mx = std::max({t[0][d], t[1][d], t[2][d]});
    if (mx < lo[d] || mn > hi[d]) return false;
  }
  for (int e = 0; e < 3; ++e) {
    const Eigen::Vector2d a = t[static_cast<std::size_t>(e)], b = t[static_cast<std::size_t>((e + 1) % 3)];
    const Eigen::Vector2d c = t[static_cast<std::size_t>((e + 2) % 3)];
    const Eigen::Vector2d n(a.y() - b.y(), b.x() - a.x());
    const double tri = n.dot(c - a);
    double box_min = INFINITY, box_max = -INFINITY;
    for (const Eigen::Vector2d& q : {lo, hi, Eigen::Vector2d(lo.x(), hi.y()), Eigen::Vector2d(hi.x(), lo.y())}) {
      box_min = std::min(box_min, n.dot(q - a));
      box_max = std::max(box_max, n.dot(q - a));
    }
    if (std::max(tri, 0.0) < box_min || std::min(tri, 0.0) > box_max) return false;
  }
  return true;
}

/// The fraction of the segment ab inside the box [lo, hi] (Liang–Barsky clipping), or −1 when
/// it misses the box.
double fraction_in_box(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  double t0 = 0, t1 = 1;
  const Eigen::Vector2d d = b - a;
  for (int k = 0; k < 2; ++k) {
    for (const auto& [p, q] : {std::pair<double, double>{-d[k], a[k] - lo[k]}, {d[k], hi[k] - a[k]}}) {
      if (p == 0) {
        if (q < 0) return -1;
        continue;
      }
      const double t = q / p;
      if (p < 0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
      if (t0 > t1) return -1;
    }
  }
  return t1 - t0;
}

// An edge at a cone is crossed only when this fraction of it lies inside the rectangle.
constexpr double kConeEdgeInside = 0.05;

/// The bucket range of a box in a chart of `cells`² buckets over the rectangle.
std::array<int, 4> bucket_range(const PatchChart& chart, const PatchFrame& frame, Eigen::Vector2d lo, Eigen::Vector2d hi) {
  auto cell = [&](double v, double size) {
    return std::clamp(static_cast<int>(std::floor(v / size * chart.cells)), 0, chart.cells - 1);
  };
  return {cell(lo.x(), frame.width), cell(hi.x(), frame.width), cell(lo.y(), frame.height), cell(hi.y(), frame.height)};
}

}  // namespace

PatchChart develop_patch(const Mesh& mesh, const CornerData<Eigen::Vector2d>& uv, const PatchFrame& frame,
                         double inset, const VertexData<char>& cone) {
  PatchChart chart;
  chart.inset = inset;
  const Eigen::Vector2d lo(inset, inset), hi(frame.width - inset, frame.height - inset);
  const Eigen::Vector2d y_axis(-frame.x_axis.y(), frame.x_axis.x());
  auto to_frame = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = p - frame.origin;
    return Eigen::Vector2d(d.dot(frame.x_axis), d.dot(y_axis));
  };
  // A face may be developed more than once: a patch whose opposite sides are one arc (a
  // cylinder cut open) holds the faces along that arc at both sides of its rectangle, a
  // side's length apart. Placements closer than that are one (the development drifts by the
  // flatness tolerance of the metric).
  const double same_place = 0.25 * std::min(frame.width, frame.height);
  std::unordered_map<int, std::vector<Eigen::Vector2d>> placed_at;
  auto centroid = [](const std::array<Eigen::Vector2d, 3>& t) { return Eigen::Vector2d((t[0] + t[1] + t[2]) / 3); };
  auto place = [&](int f, const std::array<Eigen::Vector2d, 3>& t) {
    std::vector<Eigen::Vector2d>& list = placed_at[f];
    const Eigen::Vector2d c = centroid(t);
    for (const Eigen::Vector2d& q : list)
      if ((q - c).norm() <= same_place) return false;
    list.push_back(c);
    return true;
  };
  std::deque<std::pair<int, std::array<Eigen::Vector2d, 3>>> queue;
  std::array<Eigen::Vector2d, 3> seed;
  for (int k = 0; k < 3; ++k) seed[static_cast<std::size_t>(k)] = to_frame(uv[3 * frame.seed_face + k]);
  place(frame.seed_face, seed);
  queue.push_back({frame.seed_face, seed});
  bool first = true;
  while (!queue.empty()) {
    const auto [f, tri] = queue.front();
    queue.pop_front();
    if (triangle_meets_box(tri, lo, hi)) chart.faces.push_back(f), chart.corners.push_back(tri);
    for (int k = 0; k < 3; ++k) {
      const Halfedge twin = mesh.twin(Halfedge{3 * f + k});
      if (mesh.isBoundary(twin)) continue;
      // Only across an edge that meets the shrunk rectangle: the walk stays inside the patch
      // (beyond a side or around a corner cone lies another patch's sheet of the chart). The
      // seed face touches side 0 and may lie outside, so its edges all count.
      const Eigen::Vector2d& e0 = tri[static_cast<std::size_t>(k)];
      const Eigen::Vector2d& e1 = tri[static_cast<std::size_t>((k + 1) % 3)];
      const double inside = fraction_in_box(e0, e1, lo, hi);
      if (!first && inside < 0) continue;
      // An edge at a cone only when it really enters the rectangle: a cone sits on the patch's
      // border, and turning around it leads onto another sheet of the development (a node
      // merged off its arc's line, or the drift of a long development, can put it a hair inside).
      const Halfedge h{3 * f + k};
      if (!first && (cone[mesh.tail(h)] || cone[mesh.head(h)]) && inside < kConeEdgeInside) continue;
      const int g = mesh.face(twin).idx;
      // twin runs head→tail of h: its tail sits at tri[k+1], its head at tri[k].
      const int kt = twin.idx - 3 * g;
      const Eigen::Vector2d a = uv[twin.idx], b = uv[3 * g + (kt + 1) % 3];
      const Eigen::Vector2d A = tri[static_cast<std::size_t>((k + 1) % 3)], B = tri[static_cast<std::size_t>(k)];
      const double angle = std::atan2(cross(b - a, B - A), (b - a).dot(B - A));
      const Eigen::Rotation2Dd turn(angle);
      std::array<Eigen::Vector2d, 3> placed;
      for (int j = 0; j < 3; ++j) placed[static_cast<std::size_t>(j)] = A + turn * (uv[3 * g + j] - a);
      placed[static_cast<std::size_t>(kt)] = A;
      placed[static_cast<std::size_t>((kt + 1) % 3)] = B;
      if (place(g, placed)) queue.push_back({g, placed});
    }
    first = false;
  }
  chart.cells = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(chart.faces.size()) / 2)));
  chart.buckets.assign(static_cast<std::size_t>(chart.cells * chart.cells), {});
  for (int i = 0; i < static_cast<int>(chart.faces.size()); ++i) {
    const auto& t = chart.corners[static_cast<std::size_t>(i)];
    const Eigen::Vector2d tlo = t[0].cwiseMin(t[1]).cwiseMin(t[2]), thi = t[0].cwiseMax(t[1]).cwiseMax(t[2]);
    const std::array<int, 4> r = bucket_range(chart, frame, tlo, thi);
    for (int y = r[2]; y <= r[3]; ++y)
      for (int x = r[0]; x <= r[1]; ++x) chart.buckets[static_cast<std::size_t>(y * chart.cells + x)].push_back(i);
  }
  return chart;
}

namespace {

/// The developed faces holding p, as surface points with their coordinates clamped, and each
/// one's smallest coordinate: those whose closed triangle holds p exactly (orient2d), or, when
/// none does, those within barycentric coordinates ≥ −1e-9 (a point just outside the development).
std::vector<std::pair<SurfacePoint, double>> faces_holding(const Mesh& mesh, const PatchChart& chart,
                                                           const PatchFrame& frame, const Eigen::Vector2d& p) {
  const std::array<int, 4> r = bucket_range(chart, frame, p, p);
  std::vector<std::pair<SurfacePoint, double>> exact, near;
  for (int i : chart.buckets[static_cast<std::size_t>(r[2] * chart.cells + r[0])]) {
    const auto& t = chart.corners[static_cast<std::size_t>(i)];
    const Eigen::Vector3d bary = barycentric(t[0], t[1], t[2], p);
    if (!bary.allFinite() || !(bary.minCoeff() > -1e-9)) continue;
    const int f = chart.faces[static_cast<std::size_t>(i)];
    const Eigen::Vector3d clamped = bary.cwiseMax(0.0) / bary.cwiseMax(0.0).sum();
    // Exact containment (closed triangle, Shewchuk's orient2d): every point of the developed
    // faces' union is in one of them, so the tolerance only serves points the development misses.
    const int o = orient2d(t[0], t[1], t[2]);
    const bool inside = o != 0 && orient2d(t[0], t[1], p) * o >= 0 && orient2d(t[1], t[2], p) * o >= 0 &&
                        orient2d(t[2], t[0], p) * o >= 0;
    (inside ? exact : near).emplace_back(face_point(f, face_vertex_indices(mesh, f), clamped), bary.minCoeff());
  }
  return exact.empty() ? near : exact;
}

}  // namespace

std::optional<SurfacePoint> locate_in_patch(const Mesh& mesh, const PatchChart& chart, const PatchFrame& frame,
                                            const Eigen::Vector2d& p) {
  std::optional<SurfacePoint> best;
  double best_min = -INFINITY;   // the most interior face wins
  for (const auto& [point, interior] : faces_holding(mesh, chart, frame, p))
    if (interior > best_min) best = point, best_min = interior;
  return best;
}

std::optional<SurfacePoint> locate_in_patch(const Mesh& mesh, const PatchChart& chart, const PatchFrame& frame,
                                            const Eigen::Vector2d& p, const Eigen::MatrixXd& V,
                                            const Eigen::Vector3d& near) {
  std::optional<SurfacePoint> best;
  double best_distance = INFINITY;
  for (const auto& [point, interior] : faces_holding(mesh, chart, frame, p)) {
    const double d = (surface_position(point, V) - near).norm();
    if (d < best_distance) best = point, best_distance = d;
  }
  return best;
}

}  // namespace rq
