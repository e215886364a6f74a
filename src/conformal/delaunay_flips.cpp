// Intrinsic Delaunay flips with Ptolemy length updates (docs/design.md §5).
#include "ricciquad/conformal/delaunay_flips.h"

#include <cmath>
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

bool ptolemy_flip(Mesh& mesh, EdgeData<double>& base_lengths, Edge e, FlipHistory& history) {
  const Halfedge h = mesh.halfedge(e), t = mesh.twin(h);
  FlipRecord record;
  record.face_a = mesh.face(h).idx;
  record.slot_a = h.idx % 3;
  record.face_b = mesh.face(t).idx;
  record.slot_b = t.idx % 3;
  record.ij = base_lengths[e];
  record.jk = base_lengths[mesh.edge(mesh.next(h))];
  record.ki = base_lengths[mesh.edge(mesh.prev(h))];
  record.il = base_lengths[mesh.edge(mesh.next(t))];
  record.lj = base_lengths[mesh.edge(mesh.prev(t))];
  record.kl = ptolemy_length(record.ij, record.jk, record.ki, record.il, record.lj);
  if (!mesh.flip(e)) return false;
  base_lengths[e] = record.kl;
  history.flips.push_back(record);
  return true;
}

int flip_to_delaunay(Mesh& mesh, EdgeData<double>& base_lengths, const Eigen::VectorXd& u, FlipHistory& history) {
  std::deque<int> queue;
  std::vector<char> queued(static_cast<std::size_t>(mesh.nEdges()), 0);
  for (int e = 0; e < mesh.nEdges(); ++e)
    if (!mesh.isBoundary(Edge{e})) {
      queue.push_back(e);
      queued[static_cast<std::size_t>(e)] = 1;
    }
  const long long limit = 50LL * mesh.nEdges() + 100;
  int flips = 0;
  auto length = [&](Edge x) { return scaled_length(mesh, base_lengths, u, x); };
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
    if (!ptolemy_flip(mesh, base_lengths, e, history)) continue;
    if (++flips > limit)
      throw NumericalError("conformal: " + std::to_string(flips) +
                           " Delaunay flips did not reach a Delaunay triangulation; the metric is degenerate");
    for (Edge x : touched)
      if (!mesh.isBoundary(x) && !queued[static_cast<std::size_t>(x.idx)]) {
        queue.push_back(x.idx);
        queued[static_cast<std::size_t>(x.idx)] = 1;
      }
  }
  return flips;
}

}  // namespace rq
