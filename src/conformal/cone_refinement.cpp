// Midpoint splits around cones so that their prescribed angles are reachable.
#include "ricciquad/conformal/cone_refinement.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/mesh.h"

namespace rq {

namespace {

/// A triangle soup with directed-edge and vertex-face incidence that supports edge splits.
class SplittableMesh {
 public:
  SplittableMesh(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) : incident_(static_cast<std::size_t>(V.rows())) {
    for (int v = 0; v < V.rows(); ++v) points_.push_back(V.row(v).transpose());
    for (int f = 0; f < F.rows(); ++f) add_face({F(f, 0), F(f, 1), F(f, 2)});
  }

  int face_count(int v) const { return static_cast<int>(incident_[v].size()); }

  /// Splits every edge opposite v (halving every corner at v) until v has at least `faces`
  /// incident faces: the fan stays as regular as it was.
  void refine_to(int v, int faces) {
    while (face_count(v) < faces) {
      const std::vector<int> fan = incident_[v];
      for (int f : fan) split_opposite(f, v);
    }
  }

  /// The vertices sharing a face with v.
  std::vector<int> neighbours(int v) const {
    std::vector<int> out;
    for (int f : incident_[v])
      for (int w : faces_[f])
        if (w != v && std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
    return out;
  }

  /// Splits, at w, the edge opposite w's widest corner outside the fan of `cone` until w has at
  /// least `faces` incident faces.
  void refine_outside_fan(int w, int cone, int faces) {
    while (face_count(w) < faces) {
      int best = -1;
      double widest = -1;
      for (int f : incident_[w]) {
        const std::array<int, 3> t = rotated(f, w);
        if (t[1] == cone || t[2] == cone) continue;
        const Eigen::Vector3d a = points_[t[1]] - points_[w], b = points_[t[2]] - points_[w];
        const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
        if (angle > widest) {
          widest = angle;
          best = f;
        }
      }
      if (best < 0) return;   // w has no face outside the fan
      split_opposite(best, w);
    }
  }

  bool face_has(int f, int v) const {
    return f >= 0 && f < static_cast<int>(faces_.size()) &&
           std::find(faces_[f].begin(), faces_[f].end(), v) != faces_[f].end();
  }

  /// Splits the edge of face f opposite v at its midpoint, with the face across it if any.
  void split_opposite(int f, int v) {
    const std::array<int, 3> t = rotated(f, v);   // (v, p, q): the edge p→q is split
    const int p = t[1], q = t[2];
    const int m = static_cast<int>(points_.size());
    points_.push_back(0.5 * (points_[p] + points_[q]));
    incident_.emplace_back();
    const auto across = directed_.find(key(q, p));
    const int g = across == directed_.end() ? -1 : across->second;
    const std::array<int, 3> s = g >= 0 ? rotated(g, q) : std::array<int, 3>{};   // (q, p, r)
    remove_face(f);
    if (g >= 0) remove_face(g);
    set_face(f, {v, p, m});
    add_face({v, m, q});
    if (g >= 0) {
      set_face(g, {q, m, s[2]});
      add_face({m, p, s[2]});
    }
  }

  TriangleArrays arrays() const {
    TriangleArrays out;
    out.V.resize(static_cast<int>(points_.size()), 3);
    for (std::size_t v = 0; v < points_.size(); ++v) out.V.row(static_cast<int>(v)) = points_[v].transpose();
    out.F.resize(static_cast<int>(faces_.size()), 3);
    for (std::size_t f = 0; f < faces_.size(); ++f)
      for (int k = 0; k < 3; ++k) out.F(static_cast<int>(f), k) = faces_[f][k];
    return out;
  }

 private:
  static std::uint64_t key(int a, int b) { return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b); }

  /// Face f's vertices starting at v.
  std::array<int, 3> rotated(int f, int v) const {
    const std::array<int, 3>& t = faces_[f];
    const int k = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
    return {t[k], t[(k + 1) % 3], t[(k + 2) % 3]};
  }

  void add_face(const std::array<int, 3>& t) {
    faces_.emplace_back();
    set_face(static_cast<int>(faces_.size()) - 1, t);
  }

  void set_face(int f, const std::array<int, 3>& t) {
    faces_[f] = t;
    for (int k = 0; k < 3; ++k) {
      directed_[key(t[k], t[(k + 1) % 3])] = f;
      incident_[t[k]].push_back(f);
    }
  }

  void remove_face(int f) {
    for (int k = 0; k < 3; ++k) {
      const std::array<int, 3>& t = faces_[f];
      directed_.erase(key(t[k], t[(k + 1) % 3]));
      std::vector<int>& around = incident_[t[k]];
      for (std::size_t i = 0; i < around.size(); ++i)
        if (around[i] == f) {
          around[i] = around.back();
          around.pop_back();
          break;
        }
    }
  }

  std::vector<Eigen::Vector3d> points_;
  std::vector<std::array<int, 3>> faces_;
  std::unordered_map<std::uint64_t, int> directed_;
  std::vector<std::vector<int>> incident_;
};

}  // namespace

int faces_needed_at_cone(double target_angle) {
  return static_cast<int>(std::ceil(target_angle / (M_PI / 2) - 1e-9)) + 1;
}

TriangleArrays refine_around_cones(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                   const std::vector<std::pair<int, double>>& cone_targets) {
  const Mesh validated(static_cast<int>(V.rows()), F);   // throws InputError when not a manifold
  for (const auto& [vertex, target] : cone_targets) {
    if (vertex < 0 || vertex >= V.rows())
      throw InputError("cone refinement: cone vertex " + std::to_string(vertex) + " is outside 0.." +
                       std::to_string(V.rows() - 1) + "; give a vertex of the mesh");
    if (!(std::isfinite(target) && target > 0))
      throw InputError("cone refinement: cone at vertex " + std::to_string(vertex) + " has target angle " +
                       std::to_string(target) + "; targets must be positive (valence·π/2)");
  }
  SplittableMesh mesh(V, F);
  for (const auto& [vertex, target] : cone_targets) {
    mesh.refine_to(vertex, faces_needed_at_cone(target));
    if (target <= 2 * M_PI) continue;
    // In the flat metric the link of a cone with n faces and angle Θ > 2π is a polygon with
    // interior angles about π − Θ/n, so each link vertex has π + Θ/n left for its faces outside
    // the fan: it needs as many of them as a cone of that angle.
    const int outside = faces_needed_at_cone(M_PI + target / mesh.face_count(vertex));
    for (int w : mesh.neighbours(vertex)) mesh.refine_outside_fan(w, vertex, 2 + outside);
  }
  return mesh.arrays();
}

TriangleArrays split_opposite_edges(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                    const std::vector<std::pair<int, int>>& face_vertices) {
  SplittableMesh mesh(V, F);
  for (const auto& [face, vertex] : face_vertices)
    if (mesh.face_has(face, vertex)) mesh.split_opposite(face, vertex);
  return mesh.arrays();
}

}  // namespace rq
