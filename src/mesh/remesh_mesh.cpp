// The remesher's editable triangle mesh: split, collapse and flip with the vertex fans kept current.
#include "remesh_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <stdexcept>
#include <string>

namespace rq::remesh {
namespace {

/// Position of v in face f (0, 1 or 2); a face without v is a bug of the caller.
int slot(const std::array<int, 3>& f, int v) {
  for (int k = 0; k < 3; ++k)
    if (f[k] == v) return k;
  throw std::logic_error("internal error: remesh: vertex " + std::to_string(v) + " is not in the face it was looked up in");
}

bool holds(const std::array<int, 3>& f, int v) { return f[0] == v || f[1] == v || f[2] == v; }

}  // namespace

RemeshMesh::RemeshMesh(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F)
    : position(static_cast<std::size_t>(V.rows())),
      kind(static_cast<std::size_t>(V.rows()), VertexKind::Free),
      boundary(static_cast<std::size_t>(V.rows()), 0),
      fans_(static_cast<std::size_t>(V.rows())) {
  for (int v = 0; v < V.rows(); ++v) position[v] = V.row(v).transpose();
  for (int f = 0; f < F.rows(); ++f) add_face({F(f, 0), F(f, 1), F(f, 2)});
}

int RemeshMesh::add_face(const std::array<int, 3>& f) {
  const int id = static_cast<int>(faces_.size());
  faces_.push_back(f);
  faceAlive_.push_back(1);
  for (int v : f) fans_[v].push_back(id);
  return id;
}

void RemeshMesh::remove_from_fan(int v, int f) {
  std::vector<int>& fan = fans_[v];
  fan.erase(std::remove(fan.begin(), fan.end(), f), fan.end());
}

std::vector<int> RemeshMesh::neighbours(int v) const {
  std::vector<int> out;
  for (int f : fans_[v])
    for (int w : faces_[f])
      if (w != v) out.push_back(w);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<int> RemeshMesh::edge_faces(int a, int b) const {
  std::vector<int> out;
  for (int f : fans_[a])
    if (holds(faces_[f], b)) out.push_back(f);
  return out;
}

bool RemeshMesh::is_edge(int a, int b) const {
  for (int f : fans_[a])
    if (holds(faces_[f], b)) return true;
  return false;
}

std::vector<std::pair<int, int>> RemeshMesh::edges() const {
  std::vector<std::pair<int, int>> out;
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    if (!faceAlive_[f]) continue;
    for (int k = 0; k < 3; ++k) {
      const int a = faces_[f][k], b = faces_[f][(k + 1) % 3];
      out.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Eigen::Vector3d RemeshMesh::normal(int f) const {
  const std::array<int, 3>& t = faces_[f];
  return (position[t[1]] - position[t[0]]).cross(position[t[2]] - position[t[0]]);
}

Eigen::Vector3d RemeshMesh::normal_moved(int f, int from, const Eigen::Vector3d& to) const {
  const std::array<int, 3>& t = faces_[f];
  auto at = [&](int k) -> const Eigen::Vector3d& { return t[k] == from ? to : position[t[k]]; };
  return (at(1) - at(0)).cross(at(2) - at(0));
}

std::vector<int> RemeshMesh::feature_neighbours(int v) const {
  std::vector<int> out;
  for (int w : neighbours(v))
    if (is_feature(v, w)) out.push_back(w);
  return out;
}

int RemeshMesh::split(int a, int b) {
  const int m = nVertices();
  const bool feature = is_feature(a, b);
  position.push_back((position[a] + position[b]) / 2);
  kind.push_back(feature ? VertexKind::Feature : VertexKind::Free);
  boundary.push_back(edge_faces(a, b).size() == 1);
  fans_.emplace_back();
  for (int f : edge_faces(a, b)) {
    std::array<int, 3> t = faces_[f];
    const int i = slot(t, a);
    // Rotate so the face reads (p, q, c) with {p, q} = {a, b} in the face's own order.
    std::rotate(t.begin(), t.begin() + (t[(i + 1) % 3] == b ? i : (i + 2) % 3), t.end());
    const int p = t[0], q = t[1], c = t[2];
    remove_from_fan(q, f);
    faces_[f] = {p, m, c};
    fans_[m].push_back(f);
    add_face({m, q, c});
  }
  if (feature) {
    features_.erase(key(a, b));
    set_feature(a, m);
    set_feature(m, b);
  }
  return m;
}

void RemeshMesh::collapse(int a, int b) {
  for (int w : feature_neighbours(a)) {
    features_.erase(key(a, w));
    if (w != b) set_feature(b, w);
  }
  for (int f : edge_faces(a, b)) {
    faceAlive_[f] = 0;
    for (int v : faces_[f]) remove_from_fan(v, f);
  }
  for (int f : fans_[a]) {
    faces_[f][slot(faces_[f], a)] = b;
    fans_[b].push_back(f);
  }
  fans_[a].clear();
}

std::pair<int, int> RemeshMesh::flip_opposites(int a, int b) const {
  const std::vector<int> two = edge_faces(a, b);
  if (two.size() != 2) throw std::logic_error("internal error: remesh: edge flip of an edge without two faces");
  const bool first_runs_ab = faces_[two[0]][(slot(faces_[two[0]], a) + 1) % 3] == b;
  const int f1 = first_runs_ab ? two[0] : two[1], f2 = first_runs_ab ? two[1] : two[0];
  return {faces_[f1][(slot(faces_[f1], a) + 2) % 3], faces_[f2][(slot(faces_[f2], b) + 2) % 3]};
}

void RemeshMesh::flip(int a, int b) {
  const auto [c, d] = flip_opposites(a, b);
  const std::vector<int> two = edge_faces(a, b);
  const int f1 = holds(faces_[two[0]], c) ? two[0] : two[1], f2 = f1 == two[0] ? two[1] : two[0];
  faces_[f1] = {a, d, c};
  faces_[f2] = {d, b, c};
  remove_from_fan(a, f2);
  remove_from_fan(b, f1);
  fans_[c].push_back(f2);
  fans_[d].push_back(f1);
}

TriangleArrays RemeshMesh::compacted(std::vector<int>& old_to_new) const {
  old_to_new.assign(position.size(), -1);
  int n = 0;
  for (int v = 0; v < nVertices(); ++v)
    if (alive(v)) old_to_new[v] = n++;
  TriangleArrays out;
  out.V.resize(n, 3);
  for (int v = 0; v < nVertices(); ++v)
    if (old_to_new[v] >= 0) out.V.row(old_to_new[v]) = position[v].transpose();
  const auto live = static_cast<Eigen::Index>(std::count(faceAlive_.begin(), faceAlive_.end(), 1));
  out.F.resize(live, 3);
  Eigen::Index row = 0;
  for (std::size_t f = 0; f < faces_.size(); ++f)
    if (faceAlive_[f]) {
      for (int k = 0; k < 3; ++k) out.F(row, k) = old_to_new[faces_[f][k]];
      ++row;
    }
  return out;
}

}  // namespace rq::remesh
