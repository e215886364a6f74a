// Smoothest cross field (Knöppel et al. 2013) and the trivial-connection adjustment for
// prescribed cones (Crane et al. 2010); docs/design.md §4a.
#include "ricciquad/field/smoothest_field.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Sparse>
#include <cmath>
#include <complex>
#include <map>
#include <string>
#include <utility>
#include <vector>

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

FieldSystem build_system(const Mesh& mesh, const EdgeData<double>& lengths, const CornerData<double>& corner_angles,
                         const FaceData<double>& area, const HalfedgeData<double>& frame,
                         const EdgeData<double>& adjustment, const EdgeData<char>& feature) {
  FieldSystem s;
  s.unknown_index.assign(mesh.nFaces(), -1);
  s.fixed_value.assign(mesh.nFaces(), Complex(0, 0));
  for (int f = 0; f < mesh.nFaces(); ++f) {
    const Halfedge h = constraint_halfedge(mesh, corner_angles, feature, Face{f});
    if (h.idx < 0) {
      s.unknown_index[f] = s.unknowns++;
      continue;
    }
    // Aligned with a boundary edge up to its adjustment y: the jump out of the face,
    // wrap(0 − 4(φ − a(h))), is then y. Aligned with a feature edge exactly.
    const double y = adjustment.size() && mesh.isBoundary(mesh.edge(h)) ? adjustment[mesh.edge(h)] : 0.0;
    s.fixed_value[f] = std::polar(1.0, 4 * frame[h] - y);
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

/// Per vertex of `graph`, the smallest vertex connected to it through the edges `use` accepts.
template <class Use>
std::vector<int> component_roots(const Mesh& graph, Use use) {
  std::vector<int> parent(static_cast<std::size_t>(graph.nVertices()));
  for (int v = 0; v < graph.nVertices(); ++v) parent[v] = v;
  const auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (int e = 0; e < graph.nEdges(); ++e) {
    if (!use(e)) continue;
    const Halfedge h = graph.halfedge(Edge{e});
    const int a = find(graph.tail(h).idx), c = find(graph.head(h).idx);
    parent[std::max(a, c)] = std::min(a, c);
  }
  for (int v = 0; v < graph.nVertices(); ++v) parent[v] = find(v);
  return parent;
}

/// The least-squares edge adjustment x (Σ_e x_e²/inverse_weight_e, edges of inverse weight 0
/// held at 0) whose incidence sums (+1 at head(halfedge(e)), −1 at its tail) are b at every
/// vertex of `graph`: x = W⁻¹Dᵀλ with the weighted graph Laplacian D W⁻¹ Dᵀ λ = b, one vertex
/// pinned per component. Throws InputError when b does not sum to 0 over a component.
EdgeData<double> least_connection(const Mesh& graph, Eigen::VectorXd b, const EdgeData<double>& inverse_weight) {
  const int n = graph.nVertices();
  const std::vector<int> region = component_roots(graph, [](int) { return true; });
  std::vector<double> sum(static_cast<std::size_t>(n), 0.0), size(static_cast<std::size_t>(n), 0.0);
  for (int v = 0; v < n; ++v) sum[region[v]] += b[v], size[region[v]] += std::abs(b[v]);
  for (int r = 0; r < n; ++r) {
    if (region[r] != r || !(std::abs(sum[r]) > 1e-6 * (1 + size[r]))) continue;
    throw InputError("cross field: the valences violate Gauss–Bonnet (off by " + std::to_string(sum[r] / (M_PI / 2)) +
                     " quarter turns" + (r > 0 ? " on the region between feature curves around vertex " + std::to_string(r) : "") +
                     "); fix the cone set");
  }
  const std::vector<int> root = component_roots(graph, [&](int e) { return inverse_weight[e] > 0; });
  std::vector<int> pins;
  for (int v = 0; v < n; ++v)
    if (root[v] == v) pins.push_back(v);
  const LaplacianPattern pattern = laplacian_pattern(graph, pins);
  std::vector<double> values(static_cast<std::size_t>(pattern.nonzeros()), 0.0);
  for (int e = 0; e < graph.nEdges(); ++e) {
    const Halfedge h = graph.halfedge(Edge{e});
    const int i = graph.tail(h).idx, j = graph.head(h).idx;
    const double w = inverse_weight[e];
    if (pattern.edge_slot[e] >= 0) values[pattern.edge_slot[e]] -= w;
    if (!pattern.pinned[i]) values[pattern.diagonal_slot[i]] += w;
    if (!pattern.pinned[j]) values[pattern.diagonal_slot[j]] += w;
  }
  for (const int v : pins) values[pattern.diagonal_slot[v]] = 1.0, b[v] = 0;
  SparseCholesky solver(pattern, LinearSolver::Auto);
  if (!solver.factorize(values))
    throw NumericalError("cross field: the vertex graph Laplacian is singular at vertex " +
                         std::to_string(solver.failed_row()) + " (is the mesh connected?)");
  const Eigen::VectorXd lambda = solver.solve(b);
  EdgeData<double> x(static_cast<std::size_t>(graph.nEdges()));
  for (int e = 0; e < graph.nEdges(); ++e) {
    const Halfedge h = graph.halfedge(Edge{e});
    x[e] = inverse_weight[e] * (lambda[graph.head(h).idx] - lambda[graph.tail(h).idx]);
  }
  return x;
}

/// The mesh cut open along the feature edges: one vertex per sector of a vertex on a feature (the
/// first keeps the vertex's index, the others follow #V), the faces and their interior halfedges
/// as in `mesh`.
struct CutSurface {
  Mesh mesh;
  CornerData<int> node;   // per corner of `mesh`, its vertex in the cut
};

CutSurface cut_along_features(const Mesh& mesh, const EdgeData<char>& feature) {
  CornerData<int> node(static_cast<std::size_t>(mesh.nCorners()));
  for (int c = 0; c < mesh.nCorners(); ++c) node[c] = mesh.vertex(Corner{c}).idx;
  int nodes = mesh.nVertices();
  for (int v = 0; v < mesh.nVertices(); ++v) {
    const std::vector<Sector> sectors = feature_sectors(mesh, feature, Vertex{v});
    for (std::size_t i = 1; i < sectors.size(); ++i, ++nodes)
      for (const Corner c : sectors[i].corners) node[c] = nodes;
  }
  Eigen::MatrixXi F(mesh.nFaces(), 3);
  for (int f = 0; f < mesh.nFaces(); ++f)
    for (int k = 0; k < 3; ++k) F(f, k) = node[3 * f + k];
  return {Mesh(nodes, F), std::move(node)};
}

/// The jump, counter-clockwise around the sector's vertex, between face(h) and the "face" aligned
/// with its wall h (a feature edge; `leaving` when h is the sector's last wall) when face(h) is
/// fixed to another edge (constraint_halfedge, its adjustment taken as 0); else 0.
double fixed_wall_jump(const Mesh& mesh, const CornerData<double>& corner_angles, const EdgeData<char>& feature,
                       const HalfedgeData<double>& frame, Halfedge h, bool leaving) {
  if (!feature[mesh.edge(h)] || mesh.isBoundary(mesh.edge(h))) return 0;
  const Halfedge fixed = constraint_halfedge(mesh, corner_angles, feature, mesh.face(h));
  if (fixed == h) return 0;
  const double jump = std::remainder(-4 * (frame[fixed] - frame[h]), 2 * M_PI);
  return leaving ? jump : -jump;
}

/// `sectors` (ConeSet::sectors) per vertex in feature_sectors order, as field_sector_valences
/// gives them.
VertexData<std::vector<int>> per_vertex(const Mesh& mesh, const EdgeData<char>& feature,
                                        const std::vector<SectorValence>& sectors) {
  std::map<std::pair<int, int>, int> valence;
  for (const SectorValence& s : sectors) valence[{s.vertex, s.after}] = s.valence;
  VertexData<std::vector<int>> out(static_cast<std::size_t>(mesh.nVertices()));
  for (int v = 0; v < mesh.nVertices(); ++v) {
    for (const Sector& s : feature_sectors(mesh, feature, Vertex{v})) {
      const auto it = valence.find({v, s.after});
      if (it == valence.end())
        throw InputError("cross field: the sector of vertex " + std::to_string(v) + " after vertex " +
                         std::to_string(s.after) + " has no valence");
      out[v].push_back(it->second);
    }
  }
  return out;
}

}  // namespace

CrossField smoothest_cross_field(const Mesh& mesh, const Eigen::MatrixXd& V, const SmoothestFieldOptions& options) {
  if (mesh.nFaces() == 0) throw InputError("cross field: the mesh has no faces");
  if (V.rows() != mesh.nVertices() || V.cols() != 3)
    throw InputError("cross field: positions must be #V×3 with #V = " + std::to_string(mesh.nVertices()));
  if (options.connection_adjustment.size() && static_cast<int>(options.connection_adjustment.size()) != mesh.nEdges())
    throw InputError("cross field: the connection adjustment needs one value per edge");
  if (options.feature.size() && static_cast<int>(options.feature.size()) != mesh.nEdges())
    throw InputError("cross field: the feature flags need one value per edge");
  const EdgeData<double> lengths = edge_lengths(mesh, V);
  CrossField field;
  field.corner_angles = corner_angles(mesh, lengths);
  const HalfedgeData<double> frame = halfedge_frame_angles(mesh, field.corner_angles);
  const FaceData<double> area = face_areas(mesh, lengths);
  const FieldSystem s =
      build_system(mesh, lengths, field.corner_angles, area, frame, options.connection_adjustment, options.feature);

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

EdgeData<double> cone_connection(const Mesh& mesh, const CornerData<double>& corner_angles, const VertexData<int>& valence,
                                 const EdgeData<char>& feature, const VertexData<std::vector<int>>& sector_valence) {
  if (static_cast<int>(valence.size()) != mesh.nVertices())
    throw InputError("cross field: one valence per vertex is needed");
  if (feature.size() && static_cast<int>(feature.size()) != mesh.nEdges())
    throw InputError("cross field: the feature flags need one value per edge");
  if (feature.raw().empty() || !any_feature(feature)) {
    // b_v = 4Θ_v − 2π·k_v; the rows of the edge–vertex incidence (+1 at head(halfedge(e)), −1 at
    // its tail) applied to the adjustment must give b (cross_field.h, field_valences).
    Eigen::VectorXd b = Eigen::VectorXd::Zero(mesh.nVertices());
    for (int c = 0; c < mesh.nCorners(); ++c) b[mesh.vertex(Corner{c}).idx] += 4 * corner_angles[c];
    for (int v = 0; v < mesh.nVertices(); ++v) b[v] -= 2 * M_PI * valence[v];
    EdgeData<double> inverse_weight(static_cast<std::size_t>(mesh.nEdges()), 1.0);
    for (int e = 0; e < mesh.nEdges(); ++e)
      if (mesh.isBoundary(Edge{e})) inverse_weight[e] = 1.0 / kBoundaryEdgeWeight;
    return least_connection(mesh, b, inverse_weight);
  }
  const CutSurface cut = cut_along_features(mesh, feature);
  const HalfedgeData<double> frame = halfedge_frame_angles(mesh, corner_angles);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(cut.mesh.nVertices());
  for (int v = 0; v < mesh.nVertices(); ++v) {
    const std::vector<Sector> sectors = feature_sectors(mesh, feature, Vertex{v});
    if (sectors.empty()) {
      b[v] -= 2 * M_PI * valence[v];
      continue;
    }
    if (sector_valence.size() != valence.size() || sector_valence[v].size() != sectors.size())
      throw InputError("cross field: vertex " + std::to_string(v) + " on a feature curve needs one valence per sector (" +
                       std::to_string(sectors.size()) + ")");
    for (std::size_t i = 0; i < sectors.size(); ++i) {
      const int node = cut.node[sectors[i].corners.front()];
      b[node] -= 2 * M_PI * sector_valence[v][i];
      // A face fixed to another edge than the sector's feature wall jumps there by a known amount
      // (its fixed field against the wall; the adjustment of a boundary edge it is fixed to is
      // taken as 0): those jumps are not the adjustment's to make.
      b[node] -= fixed_wall_jump(mesh, corner_angles, feature, frame, mesh.halfedge(sectors[i].corners.front()), false) +
                 fixed_wall_jump(mesh, corner_angles, feature, frame, mesh.prev(mesh.halfedge(sectors[i].corners.back())), true);
    }
  }
  for (int c = 0; c < mesh.nCorners(); ++c) b[cut.node[c]] += 4 * corner_angles[c];
  EdgeData<double> inverse_weight(static_cast<std::size_t>(cut.mesh.nEdges()), 1.0);
  for (int e = 0; e < cut.mesh.nEdges(); ++e) {
    const Edge original = mesh.edge(cut.mesh.halfedge(Edge{e}));   // interior halfedges keep their index
    if (feature[original]) inverse_weight[e] = 0;                   // held at 0: the field stays aligned
    else if (mesh.isBoundary(original)) inverse_weight[e] = 1.0 / kBoundaryEdgeWeight;
  }
  const EdgeData<double> y = least_connection(cut.mesh, b, inverse_weight);
  EdgeData<double> x(static_cast<std::size_t>(mesh.nEdges()), 0.0);
  for (int e = 0; e < mesh.nEdges(); ++e) {
    if (feature[e]) continue;
    const Halfedge h = mesh.halfedge(Edge{e});
    const Edge in_cut = cut.mesh.edge(h);
    x[e] = cut.mesh.halfedge(in_cut) == h ? y[in_cut] : -y[in_cut];
  }
  return x;
}

std::optional<CrossField> cross_field_with_valences(const Mesh& mesh, const Eigen::MatrixXd& V, const VertexData<int>& valence,
                                                    const EdgeData<char>& feature,
                                                    const std::vector<SectorValence>& sectors) {
  SmoothestFieldOptions options;
  options.feature = feature;
  const bool features = !feature.raw().empty() && any_feature(feature);
  const VertexData<std::vector<int>> sector_valence = features ? per_vertex(mesh, feature, sectors) : VertexData<std::vector<int>>();
  options.connection_adjustment =
      cone_connection(mesh, corner_angles(mesh, edge_lengths(mesh, V)), valence, feature, sector_valence);
  CrossField field = smoothest_cross_field(mesh, V, options);
  if (field_valences(mesh, field).raw() != valence.raw()) return std::nullopt;
  if (features && field_sector_valences(mesh, field, feature).raw() != sector_valence.raw()) return std::nullopt;
  return field;
}

}  // namespace rq
