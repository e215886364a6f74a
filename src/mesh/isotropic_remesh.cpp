// Isotropic remeshing (Botsch & Kobbelt 2004): split, collapse, flip and tangential smoothing rounds
// that keep the boundary, the sharp edges and the kept vertices, checked for unchanged topology.
#include "ricciquad/mesh/isotropic_remesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>

#include "remesh_features.h"
#include "remesh_mesh.h"
#include "ricciquad/core/error.h"
#include "ricciquad/mesh/intrinsic_geometry.h"
#include "ricciquad/mesh/topology.h"

namespace rq {
namespace {

using remesh::RemeshMesh;
using remesh::SurfaceProjector;
using remesh::VertexKind;

double length(const RemeshMesh& m, int a, int b) { return (m.position[a] - m.position[b]).norm(); }

void check_options(const Eigen::MatrixXd& V, const RemeshOptions& o) {
  if (!std::isfinite(o.target_length) || !(o.target_length > 0)) {
    std::ostringstream message;
    message << "remesh: the target edge length must be a positive number, got " << o.target_length
            << "; pass --remesh-length L with L > 0 in input units, or leave it out for the default";
    throw InputError(message.str());
  }
  if (o.rounds < 1) throw InputError("remesh: the number of rounds must be at least 1, got " + std::to_string(o.rounds));
  if (!(o.sharp_angle_degrees > 0 && o.sharp_angle_degrees < 180))
    throw InputError("remesh: the sharp-edge angle must lie strictly between 0 and 180 degrees");
  for (int v : o.kept_vertices)
    if (v < 0 || v >= V.rows())
      throw InputError("remesh: kept vertex " + std::to_string(v) + " is not a vertex of the mesh (0.." +
                       std::to_string(V.rows() - 1) + ")");
}

/// Splits every edge longer than `high` at its midpoint (projected onto the input) until none is.
void split_long_edges(RemeshMesh& m, const SurfaceProjector& projector, double high) {
  for (bool again = true; again;) {
    again = false;
    for (const auto& [a, b] : m.edges())
      if (length(m, a, b) > high) {
        const int v = m.split(a, b);
        m.position[v] = projector.project(m.kind[v], m.position[v]);
        again = true;
      }
  }
}

/// Whether removing a by moving it onto b keeps the mesh a manifold of the same topology with its
/// features, creates no edge longer than `high` and turns no face over.
bool can_collapse(const RemeshMesh& m, int a, int b, double high) {
  if (m.kind[a] == VertexKind::Fixed) return false;
  if (m.kind[a] == VertexKind::Feature && !m.is_feature(a, b)) return false;   // slide only along the feature
  const std::vector<int> faces = m.edge_faces(a, b);
  if (faces.size() == 2 && m.boundary[a] && m.boundary[b]) return false;       // would pinch the surface
  std::vector<int> opposite;
  for (int f : faces)
    for (int w : m.face(f))
      if (w != a && w != b) opposite.push_back(w);
  std::sort(opposite.begin(), opposite.end());
  const std::vector<int> na = m.neighbours(a), nb = m.neighbours(b);
  std::vector<int> common;
  std::set_intersection(na.begin(), na.end(), nb.begin(), nb.end(), std::back_inserter(common));
  if (common != opposite) return false;   // the link condition (Dey et al. 1999)
  for (int o : opposite) {
    if (m.is_feature(a, o)) return false;   // two feature edges would merge
    if (m.neighbours(o).size() <= (m.boundary[o] ? 2u : 3u)) return false;   // o would be degenerate
  }
  const Eigen::Vector3d& target = m.position[b];
  for (int w : na)
    if (w != b && (m.position[w] - target).norm() > high) return false;
  for (int f : m.faces_at(a)) {
    const std::array<int, 3>& t = m.face(f);
    if (t[0] == b || t[1] == b || t[2] == b) continue;
    const Eigen::Vector3d before = m.normal(f), after = m.normal_moved(f, a, target);
    if (!(before.dot(after) > 0) || !(after.norm() > 1e-10 * high * high)) return false;
  }
  return true;
}

/// Collapses edges shorter than `low` (either way round) while can_collapse allows.
void collapse_short_edges(RemeshMesh& m, double low, double high) {
  for (bool again = true; again;) {
    again = false;
    for (const auto& [a, b] : m.edges()) {
      if (!m.alive(a) || !m.alive(b) || !m.is_edge(a, b) || !(length(m, a, b) < low)) continue;
      if (can_collapse(m, a, b, high)) m.collapse(a, b);
      else if (can_collapse(m, b, a, high)) m.collapse(b, a);
      else continue;
      again = true;
    }
  }
}

int target_valence(const RemeshMesh& m, int v) { return m.boundary[v] ? 4 : 6; }

/// Flips every non-feature interior edge whose flip lowers the squared valence deviation of its
/// four vertices, when the new edge is not an edge yet, no vertex drops below valence 3 (2 on the
/// boundary) and both new faces face the old pair's way.
void equalize_valences(RemeshMesh& m) {
  for (const auto& [a, b] : m.edges()) {
    if (m.is_feature(a, b) || m.edge_faces(a, b).size() != 2) continue;
    const auto [c, d] = m.flip_opposites(a, b);
    if (m.is_edge(c, d)) continue;
    const int quad[4] = {a, b, c, d}, change[4] = {-1, -1, 1, 1};
    int before = 0, after = 0;
    bool too_low = false;
    for (int i = 0; i < 4; ++i) {
      const int valence = static_cast<int>(m.neighbours(quad[i]).size());
      const int deviation = valence - target_valence(m, quad[i]);
      before += deviation * deviation;
      after += (deviation + change[i]) * (deviation + change[i]);
      too_low = too_low || valence + change[i] < (m.boundary[quad[i]] ? 2 : 3);
    }
    if (too_low || after >= before) continue;
    const std::vector<int> two = m.edge_faces(a, b);
    const Eigen::Vector3d facing = m.normal(two[0]).normalized() + m.normal(two[1]).normalized();
    const Eigen::Vector3d &pa = m.position[a], &pb = m.position[b], &pc = m.position[c], &pd = m.position[d];
    const Eigen::Vector3d n1 = (pd - pa).cross(pc - pa), n2 = (pb - pd).cross(pc - pd);   // (a, d, c), (d, b, c)
    if (!(n1.dot(facing) > 0) || !(n2.dot(facing) > 0)) continue;
    m.flip(a, b);
  }
}

/// Moves every vertex that may move to the centroid of its neighbours within its tangent plane (a
/// feature vertex: of its two feature neighbours, along the feature), projected back onto the
/// input; a move that would turn a face over is not made.
void smooth_tangentially(RemeshMesh& m, const SurfaceProjector& projector) {
  for (int v = 0; v < m.nVertices(); ++v) {
    if (!m.alive(v) || m.kind[v] == VertexKind::Fixed) continue;
    const Eigen::Vector3d p = m.position[v];
    Eigen::Vector3d moved;
    if (m.kind[v] == VertexKind::Feature) {
      const std::vector<int> along = m.feature_neighbours(v);
      if (along.size() != 2)
        throw std::logic_error("internal error: remesh: feature vertex " + std::to_string(v) + " has " +
                               std::to_string(along.size()) + " feature edges instead of 2");
      const Eigen::Vector3d &p1 = m.position[along[0]], &p2 = m.position[along[1]];
      const Eigen::Vector3d tangent = (p2 - p1).normalized();
      moved = p + tangent * tangent.dot((p1 + p2) / 2 - p);
    } else {
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
      const std::vector<int> around = m.neighbours(v);
      for (int w : around) centroid += m.position[w] / static_cast<double>(around.size());
      for (int f : m.faces_at(v)) normal += m.normal(f);
      normal.normalize();
      const Eigen::Vector3d step = centroid - p;
      moved = p + step - normal * normal.dot(step);
    }
    moved = projector.project(m.kind[v], moved);
    bool keeps_orientation = moved.allFinite();
    for (int f : m.faces_at(v)) keeps_orientation = keeps_orientation && m.normal(f).dot(m.normal_moved(f, v, moved)) > 0;
    if (keeps_orientation) m.position[v] = moved;
  }
}

/// Throws std::logic_error (a bug) unless `out` is an oriented manifold with the Euler
/// characteristic, boundary-loop count and components of `input`, facing its way: the area-weighted
/// agreement of each face's normal with that of the input triangle nearest its centroid is positive.
void require_same_surface(const Mesh& input, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                          const TriangleArrays& out, const TriangleTree& surface) {
  Mesh remeshed;
  try {
    remeshed = Mesh(static_cast<int>(out.V.rows()), out.F);
  } catch (const InputError& e) {
    throw std::logic_error(std::string("internal error: remesh: the remeshed surface is not an oriented manifold: ") + e.what());
  }
  const Topology before = topology(input, V), after = topology(remeshed, out.V);
  if (before.euler != after.euler || before.boundary_loop_sizes.size() != after.boundary_loop_sizes.size() ||
      before.components != after.components)
    throw std::logic_error("internal error: remesh: the topology changed (Euler characteristic " +
                           std::to_string(before.euler) + " -> " + std::to_string(after.euler) + ", boundary loops " +
                           std::to_string(before.boundary_loop_sizes.size()) + " -> " +
                           std::to_string(after.boundary_loop_sizes.size()) + ")");
  double agreement = 0;
  for (Eigen::Index f = 0; f < out.F.rows(); ++f) {
    const Eigen::Vector3d a = out.V.row(out.F(f, 0)), b = out.V.row(out.F(f, 1)), c = out.V.row(out.F(f, 2));
    const int t = surface.closest_point((a + b + c) / 3).triangle;
    const Eigen::Vector3d p = V.row(F(t, 0)), q = V.row(F(t, 1)), r = V.row(F(t, 2));
    agreement += (b - a).cross(c - a).dot((q - p).cross(r - p).normalized());
  }
  if (!(agreement > 0)) throw std::logic_error("internal error: remesh: the remeshed surface faces the other way");
}

}  // namespace

RemeshedMesh isotropic_remesh(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const RemeshOptions& options) {
  check_options(V, options);
  const Mesh input(static_cast<int>(V.rows()), F);
  RemeshMesh m(V, F);
  const remesh::InputFeatures features =
      mark_features(m, input, V, options.sharp_angle_degrees * M_PI / 180, options.kept_vertices);
  const SurfaceProjector projector(V, F, features.edges);
  const double high = 4.0 / 3.0 * options.target_length, low = 4.0 / 5.0 * options.target_length;
  for (int round = 0; round < options.rounds; ++round) {
    split_long_edges(m, projector, high);
    collapse_short_edges(m, low, high);
    equalize_valences(m);
    smooth_tangentially(m, projector);
  }

  RemeshedMesh out;
  std::vector<int> old_to_new;
  out.mesh = m.compacted(old_to_new);
  out.sharp_edges = features.sharp_edges;
  out.fixed_vertices = features.fixed_vertices;
  out.new_index.assign(static_cast<std::size_t>(V.rows()), -1);
  for (int v = 0; v < V.rows(); ++v)
    if (m.kind[v] == VertexKind::Fixed) {
      if (old_to_new[v] < 0)
        throw std::logic_error("internal error: remesh: fixed vertex " + std::to_string(v) + " was collapsed");
      out.new_index[v] = old_to_new[v];
    }
  require_same_surface(input, V, F, out.mesh, projector.surface());
  return out;
}

double mean_edge_length(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  const Mesh mesh(static_cast<int>(V.rows()), F);
  const EdgeData<double> lengths = edge_lengths(mesh, V);
  double sum = 0;
  for (double l : lengths.raw()) sum += l;
  return sum / static_cast<double>(mesh.nEdges());
}

}  // namespace rq
