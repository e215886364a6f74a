// Smoothest cross field (Knöppel et al. 2013) and the trivial-connection adjustment for
// prescribed cones (Crane et al. 2010); docs/design.md §4a.
#include "ricciquad/field/smoothest_field.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>
#include <cmath>
#include <complex>
#include <string>

#include "ricciquad/conformal/sparse_cholesky.h"
#include "ricciquad/core/error.h"
#include "ricciquad/field/principal_curvature.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {
namespace {

using Complex = std::complex<double>;
using SparseMatrix = Eigen::SparseMatrix<double>;
using Triplet = Eigen::Triplet<double>;

// Inverse-iteration steps for the smallest eigenvector of a closed surface's energy.
constexpr int kInverseIterations = 25;
// Boundary edges cost this much more than interior ones in cone_connection's least squares.
constexpr double kBoundaryEdgeWeight = 100;

FaceData<double> face_areas(const Mesh& mesh, const EdgeData<double>& lengths) {
  FaceData<double> area(static_cast<std::size_t>(mesh.nFaces()));
  for (int f = 0; f < mesh.nFaces(); ++f) {
    area[f] = triangle_area(lengths[mesh.edge(Halfedge{3 * f})], lengths[mesh.edge(Halfedge{3 * f + 1})],
                            lengths[mesh.edge(Halfedge{3 * f + 2})]);
  }
  return area;
}

/// Adds the Hermitian entry z (row i, column j, and conj(z) at j, i when i ≠ j) to the real
/// 2n×2n embedding [Re −Im; Im Re] in interleaved order.
void add_hermitian(std::vector<Triplet>& t, int i, int j, Complex z) {
  t.emplace_back(2 * i, 2 * j, z.real());
  t.emplace_back(2 * i, 2 * j + 1, -z.imag());
  t.emplace_back(2 * i + 1, 2 * j, z.imag());
  t.emplace_back(2 * i + 1, 2 * j + 1, z.real());
}

/// The discrete problem: unknown faces numbered 0..n−1, fixed faces carry their value.
struct FieldSystem {
  std::vector<int> unknown_index;    // per face: index among unknowns, −1 when fixed
  std::vector<Complex> fixed_value;  // per face (used when fixed)
  int unknowns = 0;
  SparseMatrix energy;               // 2n×2n, unknowns only
  Eigen::VectorXd rhs;               // −(coupling to fixed faces), 2n
  Eigen::VectorXd mass;              // 2n diagonal (face areas, twice)
};

Eigen::VectorXd to_real(const std::vector<Complex>& z) {
  Eigen::VectorXd x(2 * static_cast<Eigen::Index>(z.size()));
  for (std::size_t i = 0; i < z.size(); ++i) x[2 * i] = z[i].real(), x[2 * i + 1] = z[i].imag();
  return x;
}

FieldSystem build_system(const Mesh& mesh, const EdgeData<double>& lengths,
                         const FaceData<double>& area, const HalfedgeData<double>& frame,
                         const EdgeData<double>& adjustment) {
  FieldSystem s;
  s.unknown_index.assign(mesh.nFaces(), -1);
  s.fixed_value.assign(mesh.nFaces(), Complex(0, 0));
  for (int f = 0; f < mesh.nFaces(); ++f) {
    bool fixed = false;
    for (int k = 0; k < 3 && !fixed; ++k) {
      const Halfedge h{3 * f + k};
      if (!mesh.isBoundary(mesh.twin(h))) continue;
      // Aligned with the boundary edge up to its adjustment y: the jump out of the face,
      // wrap(0 − 4(φ − a(h))), is then y.
      const double y = adjustment.size() ? adjustment[mesh.edge(h)] : 0.0;
      s.fixed_value[f] = std::polar(1.0, 4 * frame[h] - y);
      fixed = true;
    }
    if (!fixed) s.unknown_index[f] = s.unknowns++;
  }
  std::vector<Triplet> t;
  s.rhs = Eigen::VectorXd::Zero(2 * s.unknowns);
  s.mass = Eigen::VectorXd::Zero(2 * s.unknowns);
  for (int f = 0; f < mesh.nFaces(); ++f)
    if (s.unknown_index[f] >= 0) s.mass[2 * s.unknown_index[f]] = s.mass[2 * s.unknown_index[f] + 1] = area[f];
  for (int e = 0; e < mesh.nEdges(); ++e) {
    const Halfedge h = mesh.halfedge(Edge{e}), o = mesh.twin(h);
    if (mesh.isBoundary(o)) continue;
    const int f = mesh.face(h).idx, g = mesh.face(o).idx;
    const double w = lengths[e] * lengths[e] / std::max(area[f] + area[g], 1e-300);
    // u_g ≈ r·u_f: the 4-fold field angle relative to the edge is kept, plus the adjustment.
    const Complex r = std::polar(1.0, 4 * (frame[o] - frame[h]) + (adjustment.size() ? adjustment[e] : 0.0));
    // w·|u_g − r u_f|² = w(|u_f|² + |u_g|²) − 2w·Re(conj(u_g)·r·u_f).
    const int i = s.unknown_index[f], j = s.unknown_index[g];
    if (i >= 0) add_hermitian(t, i, i, w);
    if (j >= 0) add_hermitian(t, j, j, w);
    if (i >= 0 && j >= 0) {
      add_hermitian(t, j, i, -w * r);
      add_hermitian(t, i, j, -w * std::conj(r));
    } else if (i >= 0 && j < 0) {
      const Complex c = w * std::conj(r) * s.fixed_value[g];   // −(A_ij u_j) with A_ij = −w·conj(r)
      s.rhs[2 * i] += c.real(), s.rhs[2 * i + 1] += c.imag();
    } else if (j >= 0 && i < 0) {
      const Complex c = w * r * s.fixed_value[f];
      s.rhs[2 * j] += c.real(), s.rhs[2 * j + 1] += c.imag();
    }
  }
  s.energy.resize(2 * s.unknowns, 2 * s.unknowns);
  s.energy.setFromTriplets(t.begin(), t.end());
  return s;
}

class Factorization {
 public:
  explicit Factorization(const SparseMatrix& A) {
    solver_.compute(A);
    if (solver_.info() != Eigen::Success)
      throw NumericalError("cross field: the connection Laplacian could not be factorized (" +
                           std::to_string(A.rows() / 2) + " faces); the mesh may have degenerate faces");
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const { return solver_.solve(b); }

 private:
  Eigen::CholmodSupernodalLLT<SparseMatrix> solver_;
};

/// A deterministic start vector for inverse iteration, not orthogonal to any eigenvector in
/// practice (a low-discrepancy sequence of phases).
Eigen::VectorXd start_vector(int n) {
  Eigen::VectorXd x(2 * n);
  for (int i = 0; i < n; ++i) {
    const double phase = 2 * M_PI * std::fmod(0.6180339887498949 * (i + 1), 1.0);
    x[2 * i] = std::cos(phase), x[2 * i + 1] = std::sin(phase);
  }
  return x;
}

double mass_norm(const Eigen::VectorXd& x, const Eigen::VectorXd& mass) {
  return std::sqrt(x.dot(mass.cwiseProduct(x)));
}

}  // namespace

CrossField smoothest_cross_field(const Mesh& mesh, const Eigen::MatrixXd& V, const SmoothestFieldOptions& options) {
  if (mesh.nFaces() == 0) throw InputError("cross field: the mesh has no faces");
  if (V.rows() != mesh.nVertices() || V.cols() != 3)
    throw InputError("cross field: positions must be #V×3 with #V = " + std::to_string(mesh.nVertices()));
  if (options.connection_adjustment.size() && static_cast<int>(options.connection_adjustment.size()) != mesh.nEdges())
    throw InputError("cross field: the connection adjustment needs one value per edge");
  const EdgeData<double> lengths = edge_lengths(mesh, V);
  CrossField field;
  field.corner_angles = corner_angles(mesh, lengths);
  const HalfedgeData<double> frame = halfedge_frame_angles(mesh, field.corner_angles);
  const FaceData<double> area = face_areas(mesh, lengths);
  const FieldSystem s = build_system(mesh, lengths, area, frame, options.connection_adjustment);

  Eigen::VectorXd x;
  if (s.unknowns > 0) {
    const bool closed = s.unknowns == mesh.nFaces();
    double mean_diagonal = 0, mean_mass = 0;
    for (int i = 0; i < s.energy.rows(); ++i) mean_diagonal += s.energy.coeff(i, i), mean_mass += s.mass[i];
    mean_diagonal /= s.energy.rows(), mean_mass /= s.energy.rows();
    double t = 0;
    if (options.align_curvature) {
      if (!(options.curvature_length > 0))
        throw InputError("cross field: the curvature alignment length must be positive");
      t = 1.0 / (options.curvature_length * options.curvature_length);
    }
    // A tiny shift keeps a flat connection (whose energy has a null space) factorizable.
    const double shift = std::max(t, 1e-10 * mean_diagonal / std::max(mean_mass, 1e-300));
    SparseMatrix K = s.energy;
    for (int i = 0; i < K.rows(); ++i) K.coeffRef(i, i) += shift * s.mass[i];
    const Factorization solver(K);
    if (options.align_curvature) {
      const std::vector<Complex> q_all = principal_curvature_field(mesh, V, frame);
      std::vector<Complex> q(static_cast<std::size_t>(s.unknowns));
      for (int f = 0; f < mesh.nFaces(); ++f)
        if (s.unknown_index[f] >= 0) q[s.unknown_index[f]] = q_all[f];
      x = solver.solve(s.rhs + t * s.mass.cwiseProduct(to_real(q)));
    } else if (closed) {
      x = start_vector(s.unknowns);
      for (int it = 0; it < kInverseIterations; ++it) {
        x = solver.solve(s.mass.cwiseProduct(x));
        x /= mass_norm(x, s.mass);
      }
    } else {
      x = solver.solve(s.rhs);
    }
    if (!x.allFinite()) throw NumericalError("cross field: the solve produced non-finite values");
  }
  field.angle = FaceData<double>(static_cast<std::size_t>(mesh.nFaces()));
  for (int f = 0; f < mesh.nFaces(); ++f) {
    const int i = s.unknown_index[f];
    const Complex u = i < 0 ? s.fixed_value[f] : Complex(x[2 * i], x[2 * i + 1]);
    field.angle[f] = std::arg(u) / 4;
  }
  return field;
}

EdgeData<double> cone_connection(const Mesh& mesh, const CornerData<double>& corner_angles, const VertexData<int>& valence) {
  const int n = mesh.nVertices();
  if (static_cast<int>(valence.size()) != n) throw InputError("cross field: one valence per vertex is needed");
  // b_v = 4Θ_v − 2π·k_v; the rows of the edge–vertex incidence (+1 at head(halfedge(e)), −1 at
  // its tail) applied to the adjustment must give b (cross_field.h, field_valences).
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  for (int c = 0; c < mesh.nCorners(); ++c) b[mesh.vertex(Corner{c}).idx] += 4 * corner_angles[c];
  for (int v = 0; v < n; ++v) b[v] -= 2 * M_PI * valence[v];
  if (std::abs(b.sum()) > 1e-6 * (1 + b.cwiseAbs().sum()))
    throw InputError("cross field: the valences violate Gauss–Bonnet (off by " + std::to_string(b.sum() / (M_PI / 2)) +
                     " quarter turns); fix the cone set");
  const LaplacianPattern pattern = laplacian_pattern(mesh, {0});
  std::vector<double> values(static_cast<std::size_t>(pattern.nonzeros()), 0.0);
  auto inverse_weight = [&](int e) { return mesh.isBoundary(Edge{e}) ? 1.0 / kBoundaryEdgeWeight : 1.0; };
  for (int e = 0; e < mesh.nEdges(); ++e) {
    const Halfedge h = mesh.halfedge(Edge{e});
    const int i = mesh.tail(h).idx, j = mesh.head(h).idx;
    const double w = inverse_weight(e);
    if (pattern.edge_slot[e] >= 0) values[pattern.edge_slot[e]] -= w;
    if (!pattern.pinned[i]) values[pattern.diagonal_slot[i]] += w;
    if (!pattern.pinned[j]) values[pattern.diagonal_slot[j]] += w;
  }
  values[pattern.diagonal_slot[0]] = 1.0;
  SparseCholesky solver(pattern, LinearSolver::Auto);
  if (!solver.factorize(values))
    throw NumericalError("cross field: the vertex graph Laplacian is singular at vertex " +
                         std::to_string(solver.failed_row()) + " (is the mesh connected?)");
  b[0] = 0;
  const Eigen::VectorXd lambda = solver.solve(b);
  EdgeData<double> x(static_cast<std::size_t>(mesh.nEdges()));
  for (int e = 0; e < mesh.nEdges(); ++e) {
    const Halfedge h = mesh.halfedge(Edge{e});
    x[e] = inverse_weight(e) * (lambda[mesh.head(h).idx] - lambda[mesh.tail(h).idx]);
  }
  return x;
}

std::optional<CrossField> cross_field_with_valences(const Mesh& mesh, const Eigen::MatrixXd& V, const VertexData<int>& valence) {
  SmoothestFieldOptions options;
  options.connection_adjustment = cone_connection(mesh, corner_angles(mesh, edge_lengths(mesh, V)), valence);
  CrossField field = smoothest_cross_field(mesh, V, options);
  if (field_valences(mesh, field).raw() != valence.raw()) return std::nullopt;
  return field;
}

}  // namespace rq
