// Ugly but valid triangulations for the robustness tests (bad_triangulations.h).
#include "bad_triangulations.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <utility>

namespace rq::test {
namespace {

constexpr double kPi = 3.14159265358979323846;
/// Smallest twice-area of a flipped triangle relative to the squared diagonals of its quad.
constexpr double kMinAreaRatio = 1e-4;

Eigen::Vector3d corner(const TriangleArrays& m, int f, int k) { return m.V.row(m.F(f, k)).transpose(); }

Eigen::Vector3d normal_of(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return (b - a).cross(c - a);
}

/// Angle at a of the triangle a b c.
double angle_at(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return std::atan2((b - a).cross(c - a).norm(), (b - a).dot(c - a));
}

using EdgeKey = std::pair<int, int>;
EdgeKey key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

/// For every edge, the faces on it (1 or 2 for a manifold mesh).
std::map<EdgeKey, std::vector<int>> edge_faces(const Eigen::MatrixXi& F) {
  std::map<EdgeKey, std::vector<int>> faces;
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) faces[key(F(f, k), F(f, (k + 1) % 3))].push_back(f);
  return faces;
}

/// The corner of face f opposite edge {a, b}.
int opposite(const Eigen::MatrixXi& F, int f, int a, int b) {
  for (int k = 0; k < 3; ++k)
    if (F(f, k) != a && F(f, k) != b) return F(f, k);
  return -1;
}

}  // namespace

TriangleArrays needle_fan_square(int n) {
  TriangleArrays m;
  m.V.resize(n + 2, 3);
  for (int i = 0; i < n; ++i) m.V.row(i) << static_cast<double>(i) / (n - 1), 0, 0;
  m.V.row(n) << 1, 1, 0;       // top right
  m.V.row(n + 1) << 0, 1, 0;   // top left
  m.F.resize(n, 3);
  const int half = n / 2;
  int f = 0;
  for (int i = 0; i < half; ++i) m.F.row(f++) << i, i + 1, n + 1;          // fan of the top-left corner
  m.F.row(f++) << half, n, n + 1;                                            // the middle triangle
  for (int i = half; i + 1 < n; ++i) m.F.row(f++) << i, i + 1, n;          // fan of the top-right corner
  m.F.conservativeResize(f, 3);
  return m;
}

TriangleArrays uv_sphere(int segments, int rings) {
  TriangleArrays m;
  const int ring_vertices = segments * (rings - 1);
  m.V.resize(ring_vertices + 2, 3);
  for (int r = 1; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const double theta = kPi * r / rings, phi = 2 * kPi * s / segments;
      m.V.row((r - 1) * segments + s) << std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta);
    }
  const int north = ring_vertices, south = ring_vertices + 1;
  m.V.row(north) << 0, 0, 1;
  m.V.row(south) << 0, 0, -1;
  std::vector<Eigen::Vector3i> faces;
  auto at = [&](int r, int s) { return (r - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) {
    faces.emplace_back(north, at(1, s), at(1, s + 1));
    faces.emplace_back(south, at(rings - 1, s + 1), at(rings - 1, s));
    for (int r = 1; r + 1 < rings; ++r) {
      faces.emplace_back(at(r, s), at(r + 1, s), at(r + 1, s + 1));
      faces.emplace_back(at(r, s), at(r + 1, s + 1), at(r, s + 1));
    }
  }
  m.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) m.F.row(static_cast<Eigen::Index>(f)) = faces[f].transpose();
  return m;
}

TriangleArrays cad_cylinder(int segments, double radius, double height) {
  TriangleArrays m;
  m.V.resize(2 * segments, 3);
  for (int s = 0; s < segments; ++s) {
    const double phi = 2 * kPi * s / segments;
    m.V.row(s) << radius * std::cos(phi), radius * std::sin(phi), 0;
    m.V.row(segments + s) << radius * std::cos(phi), radius * std::sin(phi), height;
  }
  std::vector<Eigen::Vector3i> faces;
  for (int s = 0; s < segments; ++s) {
    const int a = s, b = (s + 1) % segments, c = segments + b, d = segments + a;
    faces.emplace_back(a, b, c);
    faces.emplace_back(a, c, d);
  }
  for (int s = 1; s + 1 < segments; ++s) {
    faces.emplace_back(0, s + 1, s);                              // bottom cap, seen from below
    faces.emplace_back(segments, segments + s, segments + s + 1);   // top cap, seen from above
  }
  m.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) m.F.row(static_cast<Eigen::Index>(f)) = faces[f].transpose();
  return m;
}

TriangleArrays randomly_flipped(const TriangleArrays& mesh, double fraction, unsigned seed, int* flipped) {
  TriangleArrays m = mesh;
  std::map<EdgeKey, std::vector<int>> faces = edge_faces(m.F);
  std::vector<int> valence(static_cast<std::size_t>(m.V.rows()), 0);
  for (Eigen::Index i = 0; i < m.F.size(); ++i) ++valence[static_cast<std::size_t>(m.F.data()[i])];
  std::vector<EdgeKey> order;
  for (const auto& [edge, incident] : faces)
    if (incident.size() == 2) order.push_back(edge);
  std::mt19937 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  const int budget = static_cast<int>(fraction * static_cast<double>(faces.size()));
  int count = 0;
  for (const EdgeKey& edge : order) {
    if (count >= budget) break;
    const auto it = faces.find(edge);
    if (it == faces.end() || it->second.size() != 2) continue;
    int f1 = it->second[0], f2 = it->second[1];
    // Orient: f1 holds a → b, f2 holds b → a.
    int a = edge.first, b = edge.second;
    bool a_to_b = false;
    for (int k = 0; k < 3; ++k) a_to_b = a_to_b || (m.F(f1, k) == a && m.F(f1, (k + 1) % 3) == b);
    if (!a_to_b) std::swap(a, b);
    const int c = opposite(m.F, f1, a, b), d = opposite(m.F, f2, a, b);
    if (c == d || faces.count(key(c, d)) || valence[a] <= 4 || valence[b] <= 4) continue;
    const Eigen::Vector3d pa = m.V.row(a), pb = m.V.row(b), pc = m.V.row(c), pd = m.V.row(d);
    const Eigen::Vector3d n1 = normal_of(pa, pb, pc), n2 = normal_of(pb, pa, pd);
    if (n1.normalized().dot(n2.normalized()) < std::cos(20 * kPi / 180)) continue;   // dihedral below 20°
    // The quad is a, d, b, c in order; the new triangles a d c and d b c.
    const Eigen::Vector3d m1 = normal_of(pa, pd, pc), m2 = normal_of(pd, pb, pc);
    const Eigen::Vector3d mean = (n1 + n2).normalized();
    if (m1.normalized().dot(mean) < std::cos(kPi / 4) || m2.normalized().dot(mean) < std::cos(kPi / 4)) continue;
    // Keep every triangle well above single precision's resolution, so the mesh survives STL.
    const double diagonal2 = (pc - pd).squaredNorm() + (pa - pb).squaredNorm();
    if (std::min(m1.norm(), m2.norm()) < kMinAreaRatio * diagonal2) continue;
    if (angle_at(pa, pd, pc) + angle_at(pb, pc, pd) <= kPi) continue;   // the new edge c d would be Delaunay
    m.F.row(f1) << a, d, c;
    m.F.row(f2) << d, b, c;
    faces.erase(it);
    faces[key(c, d)] = {f1, f2};
    auto replace = [&](EdgeKey e, int from, int to) {
      for (int& f : faces[e])
        if (f == from) f = to;
    };
    replace(key(a, d), f2, f1);   // a–d moved from f2 to f1
    replace(key(b, c), f1, f2);   // b–c moved from f1 to f2
    --valence[a], --valence[b], ++valence[c], ++valence[d];
    ++count;
  }
  if (flipped) *flipped = count;
  return m;
}

double max_aspect_ratio(const TriangleArrays& mesh) {
  double worst = 0;
  for (int f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = corner(mesh, f, 0), b = corner(mesh, f, 1), c = corner(mesh, f, 2);
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const double height = normal_of(a, b, c).norm() / longest;
    worst = std::max(worst, height > 0 ? longest / height : INFINITY);
  }
  return worst;
}

int max_valence(const TriangleArrays& mesh) {
  std::vector<int> valence(static_cast<std::size_t>(mesh.V.rows()), 0);
  for (Eigen::Index i = 0; i < mesh.F.size(); ++i) ++valence[static_cast<std::size_t>(mesh.F.data()[i])];
  return *std::max_element(valence.begin(), valence.end());
}

int non_delaunay_edges(const TriangleArrays& mesh) {
  int count = 0;
  for (const auto& [edge, incident] : edge_faces(mesh.F)) {
    if (incident.size() != 2) continue;
    const auto [a, b] = edge;
    const Eigen::Vector3d pa = mesh.V.row(a), pb = mesh.V.row(b);
    const Eigen::Vector3d pc = mesh.V.row(opposite(mesh.F, incident[0], a, b));
    const Eigen::Vector3d pd = mesh.V.row(opposite(mesh.F, incident[1], a, b));
    if (angle_at(pc, pa, pb) + angle_at(pd, pa, pb) > kPi + 1e-9) ++count;
  }
  return count;
}

}  // namespace rq::test
