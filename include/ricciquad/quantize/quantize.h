// Quantization of the skeleton (docs/design.md §9): an integer length per arc so
// every rectangular patch becomes an integer rectangle.
#pragma once
#include <vector>

#include "ricciquad/trace/skeleton.h"

namespace rq {

/// Limits of the integer program.
struct QuantizeOptions {
  /// Smallest integer length of an arc; 1 keeps every node apart (no cone collapses onto a
  /// cone or the boundary). 0 is allowed but the extractor needs ≥ 1.
  int min_segments = 1;
  /// Branch-and-bound stops once the incumbent is within this relative gap of the bound
  /// (the L1 objective has many near-ties, whose optimality is slow to prove).
  double relative_gap = 0.02;
  /// Wall-clock limit of the GLPK branch-and-bound in seconds; the best solution found by then
  /// is returned (proven_optimal = false), none found is a NumericalError.
  double time_limit_seconds = 10;
  /// The search also stops once its best solution has not improved over this many further
  /// branch-and-bound subproblems: the real lengths solve the LP relaxation, whose bound
  /// therefore lies near 0, so the gap above is seldom proven and the search would otherwise
  /// always run to the time limit. A count, not a time, so results do not depend on the load.
  int stall_nodes = 300;
};

/// Integer arc lengths and what they cost.
struct Quantization {
  std::vector<int> segments;     // per skeleton arc: number of quad edges along it
  double target_size = 0;        // the h the targets len_a / h were computed with
  double objective = 0;          // Σ_a w_a |n_a − len_a/h|, w_a = 1 / max(len_a/h, 1)
  double max_relative_error = 0; // max_a |n_a − len_a/h| / max(len_a/h, 1)
  bool proven_optimal = false;   // GLPK proved the objective within relative_gap of optimal
  std::vector<char> may_be_zero; // per arc: the program allowed it 0 segments (may_vanish or collapsible_arcs)
  int collapsed_patches = 0;     // thin patches whose short sides got 0 segments
};

/// Solves the mixed-integer program of Campen–Bommes–Kobbelt 2015 (QGP) on the T-mesh with
/// GLPK: minimise Σ_a w_a |n_a − len_a/h| (w_a = 1/max(len_a/h, 1), a relative error, so long
/// arcs may deviate more in absolute terms) subject to equal integer sums on opposite sides of
/// every patch and n_a ≥ options.min_segments (≥ 0 where may_vanish or collapsible_arcs). With min_segments = 1 the program is feasible
/// whenever the uv lengths satisfy the side equations (a seamless map): the equations are
/// homogeneous with integer coefficients and have the positive real solution len_a, so they have
/// a positive rational one, and a multiple of it is integral and ≥ 1. Throws InputError for a
/// non-rectangular patch, a non-positive/non-finite arc length or target size; std::logic_error
/// (a bug of the skeleton, exit 1) when the program has no solution; NumericalError when GLPK
/// finds none within the time limit.
Quantization quantize_skeleton(const Skeleton& skeleton, double target_size, const QuantizeOptions& options = {});

/// Whether arc a may get 0 segments: a boundary arc at a boundary feature (NodeKind::Feature,
/// not a feature curve: Feature arcs keep at least min_segments like every separatrix),
/// which then shares its quad vertex with the arc's other end — where the quads are larger than
/// the spacing of the input's bends, not every bend can be a quad vertex. Every other arc keeps
/// at least QuantizeOptions::min_segments, so no cone or corner ever collapses onto another.
bool may_vanish(const Skeleton& skeleton, int arc);

/// Per arc, whether it is a short side of a thin patch that may collapse to a line: a rectangle
/// whose two opposite sides are both shorter than a quarter of `target_size` while the other two
/// are at least half of it (a near-saddle connection: two cones whose separatrices run a hair
/// apart, which no merge distance separates from a real thin patch). Only interior arcs whose
/// two ends are not both cones or corners, nor a cone or corner and a boundary node, qualify, so
/// no two singularities ever collapse and no cone moves onto the boundary, and
/// only patches whose long sides, glued, put no cone or corner onto the boundary and join no
/// two boundary runs, and no patch with a Feature arc or a node on a feature. One
/// row of quads across such a patch would be a sliver that folds; with 0 segments its two long
/// sides become one line of quad edges (extract_quads).
std::vector<char> collapsible_arcs(const Skeleton& skeleton, double target_size);

/// Total uv area of the patches (width × height, each the mean of two opposite sides).
double skeleton_uv_area(const Skeleton& skeleton);

/// Target size for about `faces` quads (`--faces N`): h = sqrt(uv area / N). Throws
/// InputError when faces < 1.
double target_size_for_faces(const Skeleton& skeleton, int faces);

/// Default target size when neither `--size` nor `--faces` is given: about half as many quads
/// as the input has triangles (so the quad mesh has roughly the input's vertex count), but at
/// least one quad per patch.
double default_target_size(const Skeleton& skeleton, int input_faces);

}  // namespace rq
