// Minimal-norm Newton on edge log-lengths for angle-sum and quarter-turn holonomy constraints.
#include "ricciquad/seamless/seamless.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "ricciquad/conformal/degenerate_triangles.h"
#include "ricciquad/conformal/delaunay_flips.h"
#include "ricciquad/core/error.h"
#include "ricciquad/mesh/feature_edges.h"
#include "ricciquad/mesh/intrinsic_geometry.h"
#include "ricciquad/mesh/topology.h"
#include "ricciquad/seamless/angle_barrier.h"
#include "ricciquad/seamless/angle_rows.h"
#include "ricciquad/seamless/angle_jacobian.h"
#include "ricciquad/seamless/field_holonomy.h"
#include "ricciquad/seamless/holonomy_loops.h"
#include "ricciquad/seamless/vertex_space_step.h"

namespace rq {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

constexpr int kMaxHalvings = 40;
// A chord step (old factorization) that needs more halvings than this is dropped for a fresh one.
constexpr int kMaxChordHalvings = 3;
// Chord steps continue while each step shrinks max |constraint| at least by this factor.
constexpr double kChordReduction = 0.25;
// Weight of |d|² against the angle change |D·d|² in the step norm (vertex_space_step.h).
constexpr double kStepNormIdentityWeight = 1e-2;
// Corner angles below this are pushed open by a barrier (angle_barrier.h), 10°.
constexpr double kBarrierAngle = M_PI / 18;
// A fresh step cut this many times because triangles would degenerate triggers Delaunay flips.
constexpr int kThinHalvingsBeforeFlips = 6;
// Below this max |constraint| (radians) the barrier only shapes the step norm.
constexpr double kBarrierResidual = 1e-6;

/// The constraints as a linear map of the corner angles: F(λ) = C·θ(λ) − target.
struct Constraints {
  SparseMatrix C;          // #rows × #corners
  Eigen::VectorXd target;  // per row
  int vertex_rows = 0;     // rows 0..vertex_rows−1 are the kept angle rows; then one row per loop
  AngleRows angles;        // the angle rows (kept ones in row order) and those implied
  std::vector<HolonomyLoop::Kind> loop_kinds;
};

/// Loop targets: the field's own holonomy when one is given, else each loop's rotation under
/// `angles` rounded to the nearest quarter turn.
Constraints build_constraints(const Mesh& mesh, const VertexData<double>& target_angles,
                              const std::vector<HolonomyLoop>& loops, const CornerData<double>& angles,
                              const std::optional<CrossField>& field, const SeamlessOptions& options) {
  Constraints k;
  // The corners of a region sum to π per face for any metric, so one angle row per region follows
  // from the others (without features: the last vertex's, Σ_v Θ_v = π·#F).
  k.angles = angle_rows(mesh, target_angles, options.feature, options.sectors);
  k.vertex_rows = static_cast<int>(k.angles.kept.size());
  const int rows = k.vertex_rows + static_cast<int>(loops.size());
  std::vector<Eigen::Triplet<double>> entries;
  k.target.resize(rows);
  for (int r = 0; r < k.vertex_rows; ++r) {
    const AngleRow& row = k.angles.kept[static_cast<std::size_t>(r)];
    for (const Corner c : row.corners) entries.emplace_back(r, c.idx, 1.0);
    k.target[r] = row.target;
  }
  if (field && (static_cast<int>(field->angle.size()) != mesh.nFaces() ||
                static_cast<int>(field->corner_angles.size()) != mesh.nCorners()))
    throw std::logic_error("internal error: seamless: the holonomy field lives on another mesh");
  const std::vector<double> field_targets = field ? field_loop_rotations(mesh, loops, *field) : std::vector<double>();
  for (std::size_t i = 0; i < loops.size(); ++i) {
    const int row = k.vertex_rows + static_cast<int>(i);
    for (const SignedCorner& t : loops[i].terms) entries.emplace_back(row, t.corner.idx, double(t.sign));
    k.target[row] = field ? field_targets[i] : nearest_quarter_turn(loop_rotation(loops[i], angles));
    k.loop_kinds.push_back(loops[i].kind);
  }
  k.C.resize(rows, mesh.nCorners());
  k.C.setFromTriplets(entries.begin(), entries.end());
  return k;
}

/// Max |angle sum − target| over `rows` under corner angles `angles`.
double max_row_error(const std::vector<AngleRow>& rows, const CornerData<double>& angles) {
  double worst = 0;
  for (const AngleRow& row : rows) {
    double sum = 0;
    for (const Corner c : row.corners) sum += angles[c];
    worst = std::max(worst, std::abs(sum - row.target));
  }
  return worst;
}

EdgeData<double> lengths_from_logs(const Eigen::VectorXd& lambda) {
  EdgeData<double> l(static_cast<std::size_t>(lambda.size()));
  for (int e = 0; e < lambda.size(); ++e) l[e] = std::exp(lambda[e]);
  return l;
}

Eigen::VectorXd residual(const Constraints& k, const CornerData<double>& angles) {
  const Eigen::Map<const Eigen::VectorXd> theta(angles.raw().data(), static_cast<Eigen::Index>(angles.size()));
  return k.C * theta - k.target;
}

/// The face with the smallest relative triangle-inequality margin, and that margin.
std::pair<int, double> thinnest_triangle(const Mesh& mesh, const EdgeData<double>& lengths) {
  std::pair<int, double> worst{-1, 1.0};
  for (int f = 0; f < mesh.nFaces(); ++f) {
    const double a = lengths[mesh.edge(Halfedge{3 * f})], b = lengths[mesh.edge(Halfedge{3 * f + 1})],
                 c = lengths[mesh.edge(Halfedge{3 * f + 2})];
    const double margin = std::min({b + c - a, a + c - b, a + b - c}) / (a + b + c);
    if (!(margin >= worst.second)) worst = {f, margin};
  }
  return worst;
}

void check_inputs(const Mesh& mesh, const EdgeData<double>& lengths, const VertexData<double>& targets) {
  if (static_cast<int>(lengths.size()) != mesh.nEdges())
    throw InputError("seamless: got " + std::to_string(lengths.size()) + " edge lengths for a mesh with " +
                     std::to_string(mesh.nEdges()) + " edges; pass the Ricci-flow lengths of this mesh");
  if (static_cast<int>(targets.size()) != mesh.nVertices())
    throw InputError("seamless: got " + std::to_string(targets.size()) + " target angles for a mesh with " +
                     std::to_string(mesh.nVertices()) + " vertices; pass one target per vertex");
  for (int e = 0; e < mesh.nEdges(); ++e)
    if (!(lengths[e] > 0) || !std::isfinite(lengths[e]))
      throw InputError("seamless: edge " + std::to_string(e) + " has length " + std::to_string(lengths[e]) +
                       "; every edge length must be positive and finite");
  double total = 0;
  for (int v = 0; v < mesh.nVertices(); ++v) total += targets[v];
  const double required = M_PI * mesh.nFaces();
  if (std::abs(total - required) > 1e-9 * required) {
    std::ostringstream s;
    s << "seamless: the target angle sums add up to " << total << " but a triangulation with " << mesh.nFaces()
      << " faces needs π·#F = " << required << " (Gauss–Bonnet); fix the cone valences";
    throw InputError(s.str());
  }
  const auto [face, margin] = thinnest_triangle(mesh, lengths);
  if (margin < min_triangle_margin)
    throw NumericalError("seamless: face " + std::to_string(face) +
                         " of the input metric is degenerate (triangle inequality fails or nearly); "
                         "run the Ricci flow first or refine around that face");
}

double max_abs(const Eigen::VectorXd& x) { return x.size() ? x.cwiseAbs().maxCoeff() : 0.0; }

/// Max |residual| over the rows of one loop kind.
double max_loop_error(const Constraints& k, const Eigen::VectorXd& F, HolonomyLoop::Kind kind) {
  double m = 0;
  for (std::size_t i = 0; i < k.loop_kinds.size(); ++i)
    if (k.loop_kinds[i] == kind) m = std::max(m, std::abs(F[k.vertex_rows + static_cast<int>(i)]));
  return m;
}

/// Names the constraint row with the largest residual: a vertex angle sum, a handle loop or the
/// alignment of a boundary loop.
std::string worst_constraint(const Constraints& k, const Eigen::VectorXd& F) {
  Eigen::Index row = 0;
  F.cwiseAbs().maxCoeff(&row);
  if (row < k.vertex_rows) {
    const AngleRow& r = k.angles.kept[static_cast<std::size_t>(row)];
    return r.after < 0 ? "the angle sum at vertex " + std::to_string(r.vertex)
                       : "the angle at feature vertex " + std::to_string(r.vertex) + " of the sector after vertex " +
                             std::to_string(r.after);
  }
  const std::size_t loop = static_cast<std::size_t>(row - k.vertex_rows);
  int index = 0;
  for (std::size_t i = 0; i < loop; ++i) index += k.loop_kinds[i] == k.loop_kinds[loop];
  switch (k.loop_kinds[loop]) {
    case HolonomyLoop::Kind::Handle: return "the rotation of handle loop " + std::to_string(index);
    case HolonomyLoop::Kind::BoundaryPath: return "the alignment of boundary loop " + std::to_string(index + 1) + " with loop 0";
    case HolonomyLoop::Kind::FeaturePath: break;
  }
  return "the alignment of feature group " + std::to_string(index + 1) + " with the first one";
}

std::string failure_message(const Constraints& k, const Eigen::VectorXd& F, int iterations, const std::string& why) {
  std::ostringstream s;
  s << "seamless: the holonomy condition (angle sums at their targets, handle loops and boundary alignments "
       "rounded to multiples of π/2) cannot be met with this cone set on this triangulation: "
    << why << " after " << iterations << " iterations; worst is " << worst_constraint(k, F) << ", off by "
    << max_abs(F) << " rad; use more cones of smaller angle (e.g. on the genus-2 eight four of valence 6 or eight "
       "of valence 5, examples/eight-4 or eight-8 instead of one of valence 12), move them, or refine the mesh "
       "(refine_around_cones / loop_subdivision)";
  return s.str();
}

/// With feature curves the sector rows can imply some loop rows (a closed feature curve around a
/// handle fixes that handle's rotation): removes from `loops` and returns those the first step's
/// system finds dependent (VertexSpaceSolver::dependent_dense_rows), so the Jacobian keeps full
/// rank. Without features nothing is removed and nothing is factorized.
std::vector<HolonomyLoop> split_dependent_loops(const Mesh& mesh, const EdgeData<double>& lengths,
                                                const CornerData<double>& angles, const Constraints& k,
                                                const EdgeData<char>& feature, std::vector<HolonomyLoop>& loops) {
  if (loops.empty() || feature.raw().empty() || !any_feature(feature)) return {};
  const SparseMatrix D = corner_angle_jacobian(mesh, lengths);
  const AngleBarrier barrier = small_angle_barrier(angles, kBarrierAngle);
  VertexSpaceSolver solver;
  solver.factorize(diagonal_angle_change_norm(D, (barrier.curvature.array() + 1.0).matrix(), kStepNormIdentityWeight),
                   k.C * D, static_cast<int>(loops.size()));
  const std::vector<int> dependent = solver.dependent_dense_rows();
  std::vector<HolonomyLoop> implied, kept;
  std::size_t next = 0;
  for (int i = 0; i < static_cast<int>(loops.size()); ++i) {
    const bool drop = next < dependent.size() && dependent[next] == i;
    next += drop;
    (drop ? implied : kept).push_back(std::move(loops[static_cast<std::size_t>(i)]));
  }
  loops = std::move(kept);
  return implied;
}

/// Newton's method from the Ricci-flow lengths and their corner `angles` (see seamless_metric).
/// When a full step would degenerate a triangle, the triangulation is made intrinsically
/// Delaunay by metric-preserving flips (recorded in result.flips) and the loops are carried
/// through them, keeping their targets.
SeamlessMetric newton(Mesh& mesh, const EdgeData<double>& ricci_lengths, CornerData<double> angles,
                      const VertexData<double>& target_angles, const SeamlessOptions& options,
                      std::vector<HolonomyLoop> loops, std::vector<HolonomyLoop> implied_loops, Constraints k) {
  auto solver = std::make_unique<VertexSpaceSolver>();
  SeamlessMetric result;
  for (const HolonomyLoop& loop : loops) {
    result.handle_loops += loop.kind == HolonomyLoop::Kind::Handle;
    result.boundary_paths += loop.kind == HolonomyLoop::Kind::BoundaryPath;
    result.feature_paths += loop.kind == HolonomyLoop::Kind::FeaturePath;
  }
  result.dependent_loops = static_cast<int>(implied_loops.size());
  EdgeData<double> lengths = ricci_lengths;
  Eigen::VectorXd lambda(mesh.nEdges());
  for (int e = 0; e < mesh.nEdges(); ++e) lambda[e] = std::log(ricci_lengths[e]);
  Eigen::VectorXd F = residual(k, angles);
  {
    const VertexData<double> sums = angle_sums(mesh, angles);
    for (int v = 0; v < mesh.nVertices(); ++v)
      result.initial_angle_error = std::max(result.initial_angle_error, std::abs(sums[v] - target_angles[v]));
  }
  // Rounding to the nearest quarter turn puts the initial loop residuals in [0, π/4] (a field's
  // own holonomy may be farther from the input metric's).
  result.initial_rotation_error = max_loop_error(k, F, HolonomyLoop::Kind::Handle);
  result.initial_alignment_error = max_loop_error(k, F, HolonomyLoop::Kind::BoundaryPath);
  result.residual_history.push_back(max_abs(F));

  // Newton steps re-use the last factorization (chord steps) while they keep converging fast;
  // a slow or damped step, or a failed chord step, triggers a fresh Jacobian.
  bool fresh_jacobian_needed = true;
  while (max_abs(F) > options.tolerance) {
    if (result.iterations >= options.max_iterations)
      throw NumericalError(failure_message(k, F, result.iterations, "Newton did not converge"));
    const SparseMatrix D = corner_angle_jacobian(mesh, lengths);
    // Steps change the corner angles as little as possible (as-conformal-as-possible), closing a
    // small angle costs extra by the barrier's curvature, and far from convergence the barrier's
    // gradient also opens small angles within the constraints' null space (near convergence it
    // is dropped so the Newton iteration converges quadratically).
    const AngleBarrier barrier = small_angle_barrier(angles, kBarrierAngle);
    const bool fresh = fresh_jacobian_needed;
    const Eigen::VectorXd g = max_abs(F) > kBarrierResidual ? Eigen::VectorXd(D.transpose() * barrier.gradient)
                                                            : Eigen::VectorXd::Zero(mesh.nEdges());
    Eigen::VectorXd step;
    try {
      if (fresh)
        solver->factorize(diagonal_angle_change_norm(D, (barrier.curvature.array() + 1.0).matrix(), kStepNormIdentityWeight),
                          k.C * D, static_cast<int>(loops.size()));
      step = solver->solve(g, F);
    } catch (const NumericalError&) {
      throw NumericalError(failure_message(k, F, result.iterations,
                                           "the constraint Jacobian lost rank (the linearized holonomy "
                                           "constraints have no solution)"));
    }
    if (!step.allFinite())
      throw NumericalError(failure_message(k, F, result.iterations, "the Newton step is not finite"));

    double t = 1;
    int halvings = 0, thin_face = -1;
    int thin_halvings = 0;   // halvings because a triangle degenerated
    bool accepted = false, plain_step = g.isZero();
    for (; halvings <= (fresh ? kMaxHalvings : kMaxChordHalvings); t *= 0.5, ++halvings) {
      const Eigen::VectorXd trial = lambda + t * step;
      EdgeData<double> trial_lengths = lengths_from_logs(trial);
      const auto [face, margin] = thinnest_triangle(mesh, trial_lengths);
      if (margin < min_triangle_margin) {
        thin_face = face;
        ++thin_halvings;
        continue;
      }
      CornerData<double> trial_angles = corner_angles(mesh, trial_lengths);
      Eigen::VectorXd trial_F = residual(k, trial_angles);
      if (trial_F.norm() < F.norm()) {
        const double reduction = max_abs(trial_F) / max_abs(F);
        fresh_jacobian_needed = t < 1 || reduction > kChordReduction;
        lambda = trial;
        lengths = std::move(trial_lengths);
        angles = std::move(trial_angles);
        F = std::move(trial_F);
        accepted = true;
        break;
      }
      if (halvings == 0 && !plain_step) {
        // The barrier's push along the constraints' null space overshot: try the plain Newton
        // step (no gradient) from t = 1 before backtracking, or the iteration crawls at t = 1/2.
        plain_step = true;
        step = solver->solve(Eigen::VectorXd::Zero(mesh.nEdges()), F);
        t = 2;
        halvings = -1;
      }
    }
    if (!accepted && !fresh) {
      fresh_jacobian_needed = true;
      continue;
    }
    // Triangles degenerating in the way cut the step to 1/64 or less: flip to the intrinsic
    // Delaunay triangulation of the current metric (it stays the same flat surface) and go on
    // there. Milder cuts are left to the barrier, so the input triangulation is kept wherever
    // it carries the deformation.
    if (fresh && thin_halvings >= kThinHalvingsBeforeFlips) {
      Mesh before = mesh;
      const std::size_t first_flip = result.flips.flips.size();
      if (flip_to_delaunay(mesh, lengths, result.flips, options.feature) > 0) {
        for (int e = 0; e < mesh.nEdges(); ++e) lambda[e] = std::log(lengths[e]);
        angles = corner_angles(mesh, lengths);
        Mesh before_implied = before;
        transport_loops(before, result.flips, first_flip, loops);
        transport_loops(before_implied, result.flips, first_flip, implied_loops);
        const Eigen::VectorXd targets = k.target;
        k = build_constraints(mesh, target_angles, loops, angles, std::nullopt, options);
        k.target = targets;   // the same curves: the same rotations to reach
        // The flips keep the metric and the loops keep their curves, so no residual may change.
        const Eigen::VectorXd moved = residual(k, angles);
        if (!(max_abs(moved - F) <= 1e-9 * (1 + max_abs(F))))
          throw std::logic_error("internal error: seamless: the Delaunay flips changed the constraints by " +
                                 std::to_string(max_abs(moved - F)));
        F = moved;
        solver = std::make_unique<VertexSpaceSolver>();
        fresh_jacobian_needed = true;
        if (!accepted) continue;
      }
    }
    if (!accepted) {
      const std::string why = thin_face >= 0 ? "every step toward the rounded targets degenerates face " +
                                                   std::to_string(thin_face)
                                             : "the line search found no decrease";
      throw NumericalError(failure_message(k, F, result.iterations, why));
    }
    ++result.iterations;
    result.residual_history.push_back(max_abs(F));
    if (options.progress) {
      std::ostringstream s;
      s << "seamless: iteration " << result.iterations << (fresh ? "" : " (chord)") << ", max constraint error "
        << max_abs(F) << ", step " << t;
      options.progress(s.str());
    }
  }
  result.lengths = std::move(lengths);
  result.max_constraint_error = max_abs(F);
  {
    // The dropped angle rows hold by Gauss–Bonnet per region, the dropped loops follow from the
    // other rows; confirm it rather than assume it.
    const double bound = 1e3 * std::max(options.tolerance, 1e-15) * mesh.nVertices();
    const double row_error = max_row_error(k.angles.implied, angles);
    if (row_error > bound)
      throw NumericalError("seamless: an angle sum left out as implied (per region, Gauss–Bonnet) misses its target "
                           "by " + std::to_string(row_error) + " rad although every other constraint holds; check "
                           "that the cones of every region between feature curves satisfy Gauss–Bonnet");
    result.max_constraint_error = std::max(result.max_constraint_error, row_error);
    for (const HolonomyLoop& loop : implied_loops) {
      const double rotation = loop_rotation(loop, angles);
      const double error = std::abs(rotation - nearest_quarter_turn(rotation));
      if (error > bound)
        throw NumericalError("seamless: a loop implied by the feature curves' sector angles has rotation " +
                             std::to_string(rotation) + ", not a multiple of π/2");
      result.max_constraint_error = std::max(result.max_constraint_error, error);
    }
  }
  return result;
}


}  // namespace

Mesh seamless_mesh(const Mesh& input, const SeamlessMetric& metric) {
  return metric.flips.flips.empty() ? input : Mesh(input.nVertices(), metric.faces);
}

double nearest_quarter_turn(double angle) { return M_PI_2 * std::round(angle / M_PI_2); }

SeamlessMetric seamless_metric(const Mesh& mesh, const EdgeData<double>& ricci_lengths,
                               const VertexData<double>& target_angles, const SeamlessOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  check_inputs(mesh, ricci_lengths, target_angles);
  std::vector<HolonomyLoop> loops = holonomy_loops(mesh, options.feature);
  CornerData<double> angles = corner_angles(mesh, ricci_lengths);
  Constraints k = build_constraints(mesh, target_angles, loops, angles, options.holonomy_field, options);
  std::vector<HolonomyLoop> implied = split_dependent_loops(mesh, ricci_lengths, angles, k, options.feature, loops);
  if (!implied.empty()) k = build_constraints(mesh, target_angles, loops, angles, options.holonomy_field, options);
  Mesh working = mesh;
  SeamlessMetric result = newton(working, ricci_lengths, std::move(angles), target_angles, options, std::move(loops),
                                 std::move(implied), std::move(k));
  if (!result.flips.flips.empty()) {
    if (!is_simplicial(working))
      throw NumericalError("seamless: the Delaunay flips that kept the deformation from degenerating a triangle "
                           "joined two vertices by two edges, which the later stages cannot take; refine the mesh "
                           "(loop_subdivision) or move the cones");
    // Renumbered for Mesh(#V, faces): same faces and corners, so interior halfedge h is edge(h) in both.
    result.faces = working.faces();
    const Mesh renumbered(mesh.nVertices(), result.faces);
    EdgeData<double> lengths(static_cast<std::size_t>(renumbered.nEdges()));
    for (int h = 0; h < renumbered.nInteriorHalfedges(); ++h)
      lengths[renumbered.edge(Halfedge{h})] = result.lengths[working.edge(Halfedge{h})];
    result.lengths = std::move(lengths);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace rq
