// The editable triangle mesh of the isotropic remesher (isotropic_remesh.h): faces, the faces at
// each vertex and the feature edges, changed in place by edge split, collapse and flip.
#pragma once
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <unordered_set>
#include <utility>
#include <vector>

#include "ricciquad/mesh/generators.h"

namespace rq::remesh {

/// How a vertex may move: anywhere on the surface, along its two feature edges, or not at all.
enum class VertexKind : char { Free, Feature, Fixed };

class RemeshMesh {
 public:
  /// The mesh V, F with no feature edge and every vertex Free (the caller marks them).
  RemeshMesh(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

  std::vector<Eigen::Vector3d> position;
  std::vector<VertexKind> kind;
  std::vector<char> boundary;   // on a boundary loop

  int nVertices() const { return static_cast<int>(position.size()); }
  bool alive(int v) const { return !fans_[v].empty(); }
  const std::array<int, 3>& face(int f) const { return faces_[f]; }
  const std::vector<int>& faces_at(int v) const { return fans_[v]; }
  /// The vertices joined to v by an edge, increasing.
  std::vector<int> neighbours(int v) const;
  /// The faces holding both a and b (1 for a boundary edge, 2 for an interior one, 0 for no edge).
  std::vector<int> edge_faces(int a, int b) const;
  bool is_edge(int a, int b) const;
  /// The vertices c, d opposite interior edge ab in its faces (a, b, c) and (b, a, d).
  std::pair<int, int> flip_opposites(int a, int b) const;
  /// Every edge once, as (smaller, larger) vertex.
  std::vector<std::pair<int, int>> edges() const;
  /// Unnormalised normal (twice the area) of face f, or of its triangle with `from` moved to `to`.
  Eigen::Vector3d normal(int f) const;
  Eigen::Vector3d normal_moved(int f, int from, const Eigen::Vector3d& to) const;

  void set_feature(int a, int b) { features_.insert(key(a, b)); }
  bool is_feature(int a, int b) const { return features_.count(key(a, b)) > 0; }
  /// The vertices joined to v by feature edges.
  std::vector<int> feature_neighbours(int v) const;

  /// Splits edge ab at its midpoint: each face (a, b, c) becomes (a, m, c) and (m, b, c). The new
  /// vertex m is Feature on a feature edge (both halves are features), else Free; returns m.
  int split(int a, int b);
  /// Removes vertex a by moving it onto its neighbour b: the faces on ab vanish, a's other faces
  /// and feature edges go to b. The caller checks that the result is valid (link condition).
  void collapse(int a, int b);
  /// Replaces interior edge ab by the edge between its opposite vertices c, d: faces (a, b, c) and
  /// (b, a, d) become (a, d, c) and (d, b, c).
  void flip(int a, int b);

  /// The live faces and vertices, renumbered in order; old_to_new[v] is v's new index or −1.
  TriangleArrays compacted(std::vector<int>& old_to_new) const;

 private:
  static std::uint64_t key(int a, int b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
  }
  int add_face(const std::array<int, 3>& f);
  void remove_from_fan(int v, int f);

  std::vector<std::array<int, 3>> faces_;
  std::vector<char> faceAlive_;
  std::vector<std::vector<int>> fans_;   // live faces at each vertex
  std::unordered_set<std::uint64_t> features_;
};

}  // namespace rq::remesh
