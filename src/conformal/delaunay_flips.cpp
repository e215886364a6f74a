// Intrinsic Delaunay flips with Ptolemy length updates (docs/design.md §5).
#include "ricciquad/conformal/delaunay_flips.h"

#include <cmath>
#include <algorithm>
#include <deque>
#include <string>

#include "ricciquad/core/error.h"

namespace rq {

namespace {

/// The length of edge e in the metric e^((u_i+u_j)/2)·base.
double scaled_length(const Mesh& mesh, const EdgeData<double>& base, const Eigen::VectorXd& u, Edge e) {
  const Halfedge h = mesh.halfedge(e);
  return std::exp(0.5 * (u[mesh.tail(h).idx] + u[mesh.head(h).idx])) * base[e];
}

/// Cosines of the two angles opposite interior edge e: the sides of its two triangles by `length(edge)`.
template <class Length>
double opposite_cosine_sum(const Mesh& mesh, Edge e, const Length& length) {
  const Halfedge h = mesh.halfedge(e), t = mesh.twin(h);
  const double ij = length(e);
  const double jk = length(mesh.edge(mesh.next(h))), ki = length(mesh.edge(mesh.prev(h)));
  const double il = length(mesh.edge(mesh.next(t))), lj = length(mesh.edge(mesh.prev(t)));
  return law_of_cosines(ij, jk, ki) + law_of_cosines(ij, il, lj);
}

}  // namespace

double law_of_cosines(double a, double b, double c) {
  // (b² + c² − a²) / (2bc) written with ratios, so that huge or tiny sides do not overflow.
  return 0.5 * (b / c + c / b - (a / b) * (a / c));
}

bool is_delaunay_edge(const Mesh& mesh, const EdgeData<double>& lengths, Edge e, double tolerance) {
  if (mesh.isBoundary(e)) return true;
  return opposite_cosine_sum(mesh, e, [&](Edge x) { return lengths[x]; }) >= -tolerance;
}

double ptolemy_length(double ij, double jk, double ki, double il, double lj) {
  return (il / ij) * jk + (lj / ij) * ki;
}

namespace {

/// Flips edge e with the new diagonal's length `diagonal(ij, jk, ki, il, lj)`, recording it.
template <class Diagonal>
bool record_flip(Mesh& mesh, EdgeData<double>& lengths, Edge e, FlipHistory& history, const Diagonal& diagonal) {
  const Halfedge h = mesh.halfedge(e), t = mesh.twin(h);
  FlipRecord record;
  record.face_a = mesh.face(h).idx;
  record.slot_a = h.idx % 3;
  record.face_b = mesh.face(t).idx;
  record.slot_b = t.idx % 3;
  record.ij = lengths[e];
  record.jk = lengths[mesh.edge(mesh.next(h))];
  record.ki = lengths[mesh.edge(mesh.prev(h))];
  record.il = lengths[mesh.edge(mesh.next(t))];
  record.lj = lengths[mesh.edge(mesh.prev(t))];
  record.kl = diagonal(record.ij, record.jk, record.ki, record.il, record.lj);
  if (!mesh.flip(e)) return false;
  lengths[e] = record.kl;
  history.flips.push_back(record);
  return true;
}

/// The edge-flip algorithm: flip(e) for every interior edge whose cosine sum under `length` is
/// below −1e-12, until none is left; edges flagged in `keep` (empty: none) are never flipped.
template <class Length, class Flip>
int flip_queue(Mesh& mesh, const Length& length, const Flip& flip, const EdgeData<char>& keep) {
  std::deque<int> queue;
  std::vector<char> queued(static_cast<std::size_t>(mesh.nEdges()), 0);
  const auto flippable = [&](Edge x) { return !mesh.isBoundary(x) && (keep.raw().empty() || !keep[x]); };
  for (int e = 0; e < mesh.nEdges(); ++e)
    if (flippable(Edge{e})) {
      queue.push_back(e);
      queued[static_cast<std::size_t>(e)] = 1;
    }
  const long long limit = 50LL * mesh.nEdges() + 100;
  int flips = 0;
  while (!queue.empty()) {
    const Edge e{queue.front()};
    queue.pop_front();
    queued[static_cast<std::size_t>(e.idx)] = 0;
    if (opposite_cosine_sum(mesh, e, length) >= -1e-12) continue;
    const Halfedge h = mesh.halfedge(e), t = mesh.twin(h);
    // The four sides change their opposite angles; the new diagonal is checked again too, since
    // sides that break the triangle inequality can leave it non-Delaunay.
    const Edge touched[5] = {mesh.edge(mesh.next(h)), mesh.edge(mesh.prev(h)), mesh.edge(mesh.next(t)),
                             mesh.edge(mesh.prev(t)), e};
    if (!flip(e)) continue;
    if (++flips > limit)
      throw NumericalError("conformal: " + std::to_string(flips) +
                           " Delaunay flips did not reach a Delaunay triangulation; the metric is degenerate");
    for (Edge x : touched)
      if (flippable(x) && !queued[static_cast<std::size_t>(x.idx)]) {
        queue.push_back(x.idx);
        queued[static_cast<std::size_t>(x.idx)] = 1;
      }
  }
  return flips;
}

}  // namespace

bool ptolemy_flip(Mesh& mesh, EdgeData<double>& base_lengths, Edge e, FlipHistory& history) {
  return record_flip(mesh, base_lengths, e, history, ptolemy_length);
}

int flip_to_delaunay(Mesh& mesh, EdgeData<double>& base_lengths, const Eigen::VectorXd& u, FlipHistory& history,
                     const EdgeData<char>& keep) {
  return flip_queue(
      mesh, [&](Edge x) { return scaled_length(mesh, base_lengths, u, x); },
      [&](Edge e) { return ptolemy_flip(mesh, base_lengths, e, history); }, keep);
}

PlanarQuad planar_quad(double ij, double jk, double ki, double il, double lj) {
  auto apex = [&](double from_i, double from_j, double side) {
    const double x = 0.5 * (ij + (from_i - from_j) * (from_i + from_j) / ij);
    return Eigen::Vector2d(x, side * std::sqrt(std::max(0.0, from_i * from_i - x * x)));
  };
  return {Eigen::Vector2d::Zero(), Eigen::Vector2d(ij, 0), apex(ki, jk, 1), apex(il, lj, -1)};
}

double euclidean_diagonal(double ij, double jk, double ki, double il, double lj) {
  const PlanarQuad q = planar_quad(ij, jk, ki, il, lj);
  return (q.k - q.l).norm();
}

int flip_to_delaunay(Mesh& mesh, EdgeData<double>& lengths, FlipHistory& history, const EdgeData<char>& keep) {
  return flip_queue(
      mesh, [&](Edge x) { return lengths[x]; },
      [&](Edge e) { return record_flip(mesh, lengths, e, history, euclidean_diagonal); }, keep);
}

}  // namespace rq
