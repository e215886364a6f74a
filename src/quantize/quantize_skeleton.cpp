// Integer arc lengths of the skeleton by mixed-integer programming with GLPK.
#include <glpk.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/quantize/patch_sides.h"
#include "ricciquad/quantize/quantize.h"

namespace rq {
namespace {

/// Guard for glp_intopt: GLPK's own tm_lim is not checked in every phase, so the branch-and-cut
/// callback stops the search once the deadline has passed, or once the incumbent has not
/// improved over `stall_nodes` further subproblems (the real lengths solve the relaxation, so its
/// bound is near 0 and a relative gap to it is seldom proven: without this every search ran to
/// the deadline). Counting subproblems, not seconds, keeps the result independent of the load.
struct SearchLimits {
  std::chrono::steady_clock::time_point end;
  int stall_nodes = 0;
  int nodes_at_improvement = 0;
  bool has_incumbent = false;
};

void stop_search(glp_tree* tree, void* info) {
  auto* limits = static_cast<SearchLimits*>(info);
  int active = 0, current = 0, total = 0;
  glp_ios_tree_size(tree, &active, &current, &total);
  if (glp_ios_reason(tree) == GLP_IBINGO) {
    limits->has_incumbent = true;
    limits->nodes_at_improvement = total;
  }
  if (std::chrono::steady_clock::now() > limits->end ||
      (limits->has_incumbent && total - limits->nodes_at_improvement > limits->stall_nodes))
    glp_ios_terminate(tree);
}

/// Owns a GLPK problem object.
struct ProblemDeleter {
  void operator()(glp_prob* p) const { glp_delete_prob(p); }
};
using Problem = std::unique_ptr<glp_prob, ProblemDeleter>;

/// Column of arc a's integer length; its over/under deviations follow it.
int length_column(int a) { return 3 * a + 1; }

/// Adds the row Σ side_a − Σ side_b = 0 (coefficients merged per arc, so an arc on both sides cancels).
void add_equal_sides(glp_prob* lp, const std::vector<SideDart>& side_a, const std::vector<SideDart>& side_b) {
  std::map<int, double> coefficient;
  for (const SideDart& d : side_a) coefficient[d.arc] += 1;
  for (const SideDart& d : side_b) coefficient[d.arc] -= 1;
  std::vector<int> index{0};
  std::vector<double> value{0};
  for (const auto& [arc, c] : coefficient)
    if (c != 0) index.push_back(length_column(arc)), value.push_back(c);
  if (index.size() == 1) return;
  const int row = glp_add_rows(lp, 1);
  glp_set_row_bnds(lp, row, GLP_FX, 0, 0);
  glp_set_mat_row(lp, row, static_cast<int>(index.size()) - 1, index.data(), value.data());
}

/// The longest stretch of boundary, in target sizes, that vanishing arcs may glue into one quad
/// vertex: features half a quad apart may share one, a whole quad edge may not.
constexpr double kLongestGluedStretch = 0.75;

/// Adds the row Σ n ≥ 1 over the length columns of `run_arcs`.
void add_at_least_one_row(glp_prob* lp, const std::vector<int>& run_arcs) {
  std::vector<int> index{0};
  std::vector<double> value{0};
  for (int b : run_arcs) index.push_back(length_column(b)), value.push_back(1);
  const int row = glp_add_rows(lp, 1);
  glp_set_row_bnds(lp, row, GLP_LO, 1, 0);
  glp_set_mat_row(lp, row, static_cast<int>(index.size()) - 1, index.data(), value.data());
}

/// For every run of boundary arcs through boundary features between two other nodes (corners,
/// prong ends, seeds; possibly the same one around a loop): the row Σ n ≥ 1, so vanishing
/// arcs never join two such nodes; and the same row for every stretch of the run at least
/// kLongestGluedStretch target sizes long in uv (the shortest from each arc on), so vanishing
/// arcs never glue most of a quad edge of boundary into one vertex — where the metric shrinks a
/// bent boundary, such a stretch can be many quads long on the surface.
void add_feature_run_rows(glp_prob* lp, const Skeleton& skeleton, double target_size) {
  const double longest = kLongestGluedStretch * target_size;
  const int arcs = static_cast<int>(skeleton.arcs.size());
  std::vector<int> next_boundary_arc(skeleton.nodes.size(), -1);   // the boundary arc leaving each node
  for (int a = 0; a < arcs; ++a)
    if (skeleton.arcs[static_cast<std::size_t>(a)].kind == ArcKind::Boundary)
      next_boundary_arc[static_cast<std::size_t>(skeleton.arcs[static_cast<std::size_t>(a)].from)] = a;
  auto feature = [&](int node) { return skeleton.nodes[static_cast<std::size_t>(node)].kind == NodeKind::Feature; };
  for (int a = 0; a < arcs; ++a) {
    const SkeletonArc& first = skeleton.arcs[static_cast<std::size_t>(a)];
    if (first.kind != ArcKind::Boundary || feature(first.from) || !may_vanish(skeleton, a)) continue;
    std::vector<int> run;
    for (int b = a; b >= 0 && static_cast<int>(run.size()) < arcs;) {
      run.push_back(b);
      const int to = skeleton.arcs[static_cast<std::size_t>(b)].to;
      b = feature(to) ? next_boundary_arc[static_cast<std::size_t>(to)] : -1;
    }
    add_at_least_one_row(lp, run);
    std::size_t end = 0;
    double length = 0;   // uv length of run[i, end)
    for (std::size_t i = 0; i < run.size(); ++i) {
      while (end < run.size() && length < longest)
        length += skeleton.arcs[static_cast<std::size_t>(run[end++])].uv_length;
      if (length < longest) break;
      add_at_least_one_row(lp, std::vector<int>(run.begin() + static_cast<long>(i), run.begin() + static_cast<long>(end)));
      length -= skeleton.arcs[static_cast<std::size_t>(run[i])].uv_length;
    }
  }
}

/// Two arcs between the same two nodes close a loop, which takes 3 quad edges to be a polygon
/// (2 would be a doubled edge): the row n_a + n_b ≥ 3 for each such pair.
void add_bigon_rows(glp_prob* lp, const Skeleton& skeleton) {
  std::map<std::pair<int, int>, std::vector<int>> between;
  for (int a = 0; a < static_cast<int>(skeleton.arcs.size()); ++a) {
    const SkeletonArc& arc = skeleton.arcs[static_cast<std::size_t>(a)];
    if (arc.from != arc.to) between[{std::min(arc.from, arc.to), std::max(arc.from, arc.to)}].push_back(a);
  }
  for (const auto& [ends, arcs] : between)
    for (std::size_t i = 0; i < arcs.size(); ++i)
      for (std::size_t j = i + 1; j < arcs.size(); ++j) {
        const int index[] = {0, length_column(arcs[i]), length_column(arcs[j])};
        const double value[] = {0, 1, 1};
        const int row = glp_add_rows(lp, 1);
        glp_set_row_bnds(lp, row, GLP_LO, 3, 0);
        glp_set_mat_row(lp, row, 2, index, value);
      }
}

}  // namespace

bool may_vanish(const Skeleton& skeleton, int arc) {
  const SkeletonArc& a = skeleton.arcs[static_cast<std::size_t>(arc)];
  return a.kind == ArcKind::Boundary && (skeleton.nodes[static_cast<std::size_t>(a.from)].kind == NodeKind::Feature ||
                                         skeleton.nodes[static_cast<std::size_t>(a.to)].kind == NodeKind::Feature);
}

std::vector<char> collapsible_arcs(const Skeleton& skeleton, double target_size) {
  std::vector<char> collapsible(skeleton.arcs.size(), 0);
  auto singular = [&](int node) {
    const NodeKind k = skeleton.nodes[static_cast<std::size_t>(node)].kind;
    return k == NodeKind::Cone || k == NodeKind::Corner;
  };
  auto on_boundary = [&](int node) {
    const SkeletonNode& n = skeleton.nodes[static_cast<std::size_t>(node)];
    return n.kind == NodeKind::BoundaryHit || n.kind == NodeKind::Corner || n.kind == NodeKind::LoopPoint ||
           n.kind == NodeKind::Feature || (n.kind == NodeKind::Seed && n.total_angle < 1.5 * M_PI);
  };
  auto touches_boundary = [&](const std::vector<SideDart>& side) {
    for (const SideDart& d : side)
      if (skeleton.arcs[static_cast<std::size_t>(d.arc)].kind == ArcKind::Boundary) return true;
    return false;
  };
  auto has_singular = [&](const std::vector<SideDart>& side) {
    for (const SideDart& d : side) {
      const SkeletonArc& arc = skeleton.arcs[static_cast<std::size_t>(d.arc)];
      if (singular(arc.from) || singular(arc.to)) return true;
    }
    return false;
  };
  // A patch at a feature never collapses: gluing its sides would move quad vertices off it.
  auto at_feature = [&](const SkeletonPatch& patch) {
    for (int a : patch.arcs) {
      const SkeletonArc& arc = skeleton.arcs[static_cast<std::size_t>(a)];
      if (arc.kind == ArcKind::Feature) return true;
      for (const int node : {arc.from, arc.to}) {
        const NodeKind k = skeleton.nodes[static_cast<std::size_t>(node)].kind;
        if (k == NodeKind::FeatureCorner || k == NodeKind::FeatureHit || k == NodeKind::FeatureLoopPoint) return true;
      }
    }
    return false;
  };
  for (int p = 0; p < static_cast<int>(skeleton.patches.size()); ++p) {
    const SkeletonPatch& patch = skeleton.patches[static_cast<std::size_t>(p)];
    if (!patch.rectangle || at_feature(patch)) continue;
    const PatchSides sides = patch_sides(patch, p);
    for (int s = 0; s < 2; ++s) {
      const double short_a = side_uv_length(skeleton, sides[s]), short_b = side_uv_length(skeleton, sides[s + 2]);
      const double long_a = side_uv_length(skeleton, sides[s + 1]), long_b = side_uv_length(skeleton, sides[(s + 3) % 4]);
      if (std::max(short_a, short_b) >= 0.25 * target_size || std::min(long_a, long_b) < 0.5 * target_size) continue;
      bool ok = true;
      for (const int side : {s, s + 2})
        for (const SideDart& d : sides[static_cast<std::size_t>(side)]) {
          const SkeletonArc& arc = skeleton.arcs[static_cast<std::size_t>(d.arc)];
          ok = ok && arc.kind != ArcKind::Boundary && !(singular(arc.from) && singular(arc.to)) && arc.from != arc.to &&
               !(singular(arc.from) && on_boundary(arc.to)) && !(singular(arc.to) && on_boundary(arc.from));
        }
      // Collapsing glues the long sides point by point: never a cone or corner onto the
      // boundary (it would become a boundary vertex, pinched), nor two boundary runs together.
      const std::vector<SideDart>& side_a = sides[static_cast<std::size_t>(s + 1)];
      const std::vector<SideDart>& side_b = sides[static_cast<std::size_t>((s + 3) % 4)];
      if (touches_boundary(side_a) && (has_singular(side_b) || touches_boundary(side_b))) continue;
      if (touches_boundary(side_b) && has_singular(side_a)) continue;
      if (!ok) continue;
      for (const int side : {s, s + 2})
        for (const SideDart& d : sides[static_cast<std::size_t>(side)]) collapsible[static_cast<std::size_t>(d.arc)] = 1;
    }
  }
  return collapsible;
}

Quantization quantize_skeleton(const Skeleton& skeleton, double target_size, const QuantizeOptions& options) {
  if (!(target_size > 0) || !std::isfinite(target_size))
    throw InputError("quantize: target size " + std::to_string(target_size) +
                     " must be positive and finite (--size H with H > 0, or --faces N with N ≥ 1)");
  if (options.min_segments < 0)
    throw InputError("quantize: min_segments must be ≥ 0, got " + std::to_string(options.min_segments));
  const int arcs = static_cast<int>(skeleton.arcs.size());
  Quantization result;
  result.target_size = target_size;
  if (arcs == 0) return result;

  const std::vector<char> collapsible = collapsible_arcs(skeleton, target_size);
  result.may_be_zero.assign(static_cast<std::size_t>(arcs), 0);
  Problem lp(glp_create_prob());
  glp_set_obj_dir(lp.get(), GLP_MIN);
  glp_add_cols(lp.get(), 3 * arcs);
  std::vector<double> target(static_cast<std::size_t>(arcs));
  for (int a = 0; a < arcs; ++a) {
    const double length = skeleton.arcs[static_cast<std::size_t>(a)].uv_length;
    if (!(length > 0) || !std::isfinite(length))
      throw InputError("quantize: skeleton arc " + std::to_string(a) + " has uv length " + std::to_string(length) +
                       "; every arc needs a positive, finite length (re-trace the skeleton)");
    const double t = length / target_size;
    target[static_cast<std::size_t>(a)] = t;
    const double weight = 1 / std::max(t, 1.0);
    const int n = length_column(a);
    glp_set_col_kind(lp.get(), n, GLP_IV);
    const SkeletonArc& arc = skeleton.arcs[static_cast<std::size_t>(a)];
    const bool zero = may_vanish(skeleton, a) || collapsible[static_cast<std::size_t>(a)];
    result.may_be_zero[static_cast<std::size_t>(a)] = zero;
    const int lowest = zero ? 0 : options.min_segments;
    // An arc from a node back to itself closes a loop, which takes 3 quad edges to be a polygon.
    glp_set_col_bnds(lp.get(), n, GLP_LO, arc.from == arc.to ? std::max(lowest, 3) : lowest, 0);
    for (int dev = n + 1; dev <= n + 2; ++dev) {
      glp_set_col_bnds(lp.get(), dev, GLP_LO, 0, 0);
      glp_set_obj_coef(lp.get(), dev, weight);
    }
    const int row = glp_add_rows(lp.get(), 1);   // n − over + under = t
    glp_set_row_bnds(lp.get(), row, GLP_FX, t, t);
    const int index[] = {0, n, n + 1, n + 2};
    const double value[] = {0, 1, -1, 1};
    glp_set_mat_row(lp.get(), row, 3, index, value);
  }
  add_feature_run_rows(lp.get(), skeleton, target_size);
  add_bigon_rows(lp.get(), skeleton);
  for (int p = 0; p < static_cast<int>(skeleton.patches.size()); ++p) {
    const PatchSides sides = patch_sides(skeleton.patches[static_cast<std::size_t>(p)], p);
    add_equal_sides(lp.get(), sides[0], sides[2]);
    add_equal_sides(lp.get(), sides[1], sides[3]);
  }

  glp_iocp parm;
  glp_init_iocp(&parm);
  parm.presolve = GLP_OFF;   // GLPK's MIP presolver looped on 40-arc skeletons: solve the relaxation first
  glp_smcp simplex;
  glp_init_smcp(&simplex);
  simplex.msg_lev = GLP_MSG_OFF;
  if (glp_simplex(lp.get(), &simplex) != 0 || glp_get_status(lp.get()) != GLP_OPT)
    throw std::logic_error("internal error: quantize: even the LP relaxation of the arc-length problem has no "
                           "solution (" + std::to_string(skeleton.patches.size()) +
                           " patches): the skeleton's side equations force an arc below its lower bound, which a "
                           "seamless map's positive arc lengths rule out");
  parm.msg_lev = GLP_MSG_OFF;
  parm.mir_cuts = GLP_ON;    // mixed-integer rounding and Gomory cuts tighten the L1 relaxation
  parm.gmi_cuts = GLP_OFF;   // Gomory cut generation ignores tm_lim and ran for minutes on 100-patch skeletons
  parm.fp_heur = GLP_OFF;
  parm.mip_gap = options.relative_gap;
  parm.tm_lim = static_cast<int>(std::min(options.time_limit_seconds * 1000, 2.0e9));
  SearchLimits limits;
  limits.end = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long long>(parm.tm_lim));
  limits.stall_nodes = std::max(0, options.stall_nodes);
  parm.cb_func = stop_search;
  parm.cb_info = &limits;
  const int code = glp_intopt(lp.get(), &parm);
  const int status = glp_mip_status(lp.get());
  if (code == GLP_ENOPFS || code == GLP_ENODFS || status == GLP_NOFEAS)
    throw std::logic_error("internal error: quantize: no integer arc lengths ≥ " + std::to_string(options.min_segments) +
                           " make opposite sides of every patch equal (" + std::to_string(skeleton.patches.size()) +
                           " patches, " + std::to_string(arcs) +
                           " arcs): the skeleton is inconsistent, since a seamless map's arc lengths are a positive "
                           "solution of the same equations and a multiple of a positive rational one is integral");
  if (status != GLP_OPT && status != GLP_FEAS)
    throw NumericalError("quantize: GLPK branch-and-bound failed (glp_intopt code " + std::to_string(code) +
                         ") within " + std::to_string(options.time_limit_seconds) + " s");

  result.proven_optimal = status == GLP_OPT && code == 0;
  result.segments.resize(static_cast<std::size_t>(arcs));
  for (int a = 0; a < arcs; ++a) {
    const int n = static_cast<int>(std::lround(glp_mip_col_val(lp.get(), length_column(a))));
    const double t = target[static_cast<std::size_t>(a)];
    result.segments[static_cast<std::size_t>(a)] = n;
    const double relative = std::abs(n - t) / std::max(t, 1.0);
    result.objective += relative;
    result.max_relative_error = std::max(result.max_relative_error, relative);
  }
  for (int p = 0; p < static_cast<int>(skeleton.patches.size()); ++p) {
    const PatchSides sides = patch_sides(skeleton.patches[static_cast<std::size_t>(p)], p);
    for (int side = 0; side < 2; ++side) {
      int n = 0;
      for (const SideDart& d : sides[static_cast<std::size_t>(side)]) n += result.segments[static_cast<std::size_t>(d.arc)];
      result.collapsed_patches += n == 0;
    }
  }
  return result;
}

}  // namespace rq
