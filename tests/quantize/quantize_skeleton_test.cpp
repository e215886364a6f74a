// Tests of quantize_skeleton over the synthetic skeletons.
#include "ricciquad/quantize/quantize.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "quantize_cases.h"
#include "ricciquad/core/error.h"
#include "ricciquad/quantize/patch_sides.h"

namespace rq {
namespace {

int side_sum(const Quantization& q, const std::vector<SideDart>& side) {
  int n = 0;
  for (const SideDart& d : side) n += q.segments[static_cast<std::size_t>(d.arc)];
  return n;
}

void expect_consistent(const Skeleton& s, const Quantization& q, int min_segments) {
  ASSERT_EQ(q.segments.size(), s.arcs.size());
  for (int n : q.segments) EXPECT_GE(n, min_segments);
  for (int p = 0; p < static_cast<int>(s.patches.size()); ++p) {
    const PatchSides sides = patch_sides(s.patches[static_cast<std::size_t>(p)], p);
    EXPECT_EQ(side_sum(q, sides[0]), side_sum(q, sides[2])) << "patch " << p;
    EXPECT_EQ(side_sum(q, sides[1]), side_sum(q, sides[3])) << "patch " << p;
  }
}

TEST(QuantizeSkeleton, ExactTargetsAreReproducedWithZeroCost) {
  // The staircase's arcs have uv lengths 1, 2, 3, ...; h = 1/3 gives integer targets that are
  // already consistent (they come from a real rectangle decomposition).
  const test::TracedCase c = test::traced(
      "staircase", test::cell_domain(4, 4, 3, [](int i, int j) { return !((j == 3 && i <= 1) || (i == 3 && j == 0)); }));
  const Quantization q = quantize_skeleton(c.skeleton, 1.0 / 3);
  expect_consistent(c.skeleton, q, 1);
  EXPECT_NEAR(q.objective, 0, 1e-9);
  for (std::size_t a = 0; a < c.skeleton.arcs.size(); ++a)
    EXPECT_EQ(q.segments[a], std::lround(c.skeleton.arcs[a].uv_length * 3));
}

TEST(QuantizeSkeleton, OppositeSidesEqualAndLengthsNearTargetsOnEveryCase) {
  for (const test::TracedCase& c : test::traced_cases())
    for (double h : {0.37, 0.13, 0.061}) {
      SCOPED_TRACE(c.name + " h=" + std::to_string(h));
      const Quantization q = quantize_skeleton(c.skeleton, h);
      expect_consistent(c.skeleton, q, 1);
      EXPECT_EQ(q.target_size, h);
      // The maps are seamless rectangles, so the real lengths nearly satisfy the constraints:
      // rounding error stays below one segment per arc (plus one where the n ≥ 1 bound binds).
      for (std::size_t a = 0; a < c.skeleton.arcs.size(); ++a) {
        const double t = c.skeleton.arcs[a].uv_length / h;
        EXPECT_LE(std::abs(q.segments[a] - t), std::max(1.0, 1.0 - t + 1e-9) + 1e-9) << "arc " << a;
      }
    }
}

TEST(QuantizeSkeleton, ObjectiveIsMinimalAgainstScaledCellCounts) {
  // The staircase's arcs are whole cells long; n_a = r·len_a is feasible for every integer r ≥ 1.
  const test::TracedCase c = test::traced(
      "staircase", test::cell_domain(4, 4, 3, [](int i, int j) { return !((j == 3 && i <= 1) || (i == 3 && j == 0)); }));
  for (double h : {0.29, 0.41, 0.7, 1.6}) {
    SCOPED_TRACE("h=" + std::to_string(h));
    const Quantization q = quantize_skeleton(c.skeleton, h);
    double recomputed = 0;
    for (std::size_t a = 0; a < c.skeleton.arcs.size(); ++a) {
      const double t = c.skeleton.arcs[a].uv_length / h;
      recomputed += std::abs(q.segments[a] - t) / std::max(t, 1.0);
    }
    EXPECT_NEAR(q.objective, recomputed, 1e-9);
    for (int r = 1; r <= 6; ++r) {
      double scaled = 0;
      for (const SkeletonArc& arc : c.skeleton.arcs) {
        const double t = arc.uv_length / h;
        scaled += std::abs(r * std::round(arc.uv_length) - t) / std::max(t, 1.0);
      }
      EXPECT_LE(q.objective, scaled + 1e-9) << "r=" << r;
    }
  }
}

TEST(QuantizeSkeleton, RejectsArcsWithoutLength) {
  test::TracedCase c = test::traced("rectangle", test::cell_domain(3, 2, 4, [](int, int) { return true; }));
  c.skeleton.arcs[2].uv_length = 0;
  EXPECT_THROW(quantize_skeleton(c.skeleton, 0.5), InputError);
  c.skeleton.arcs[2].uv_length = std::nan("");
  EXPECT_THROW(quantize_skeleton(c.skeleton, 0.5), InputError);
}

TEST(QuantizeSkeleton, ShortArcsStayAtLeastOneSegment) {
  const test::TracedCase c = test::traced("cone_disk_5", test::cone_disk(5, 4, 0.0, 0.2));
  const Quantization q = quantize_skeleton(c.skeleton, 10.0);   // every target ≪ 1
  expect_consistent(c.skeleton, q, 1);
  for (int n : q.segments) EXPECT_EQ(n, 1);
}

TEST(QuantizeSkeleton, MinimumZeroAllowsCollapsingArcs) {
  const test::TracedCase c = test::traced("rectangle", test::cell_domain(3, 2, 4, [](int, int) { return true; }));
  QuantizeOptions options;
  options.min_segments = 0;
  const Quantization q = quantize_skeleton(c.skeleton, 100.0, options);
  expect_consistent(c.skeleton, q, 0);
  for (int n : q.segments) EXPECT_EQ(n, 0);
}

TEST(QuantizeSkeleton, RejectsBadTargetSizesAndNonRectangles) {
  const test::TracedCase c = test::traced("rectangle", test::cell_domain(3, 2, 4, [](int, int) { return true; }));
  EXPECT_THROW(quantize_skeleton(c.skeleton, 0.0), InputError);
  EXPECT_THROW(quantize_skeleton(c.skeleton, -1.0), InputError);
  EXPECT_THROW(quantize_skeleton(c.skeleton, std::nan("")), InputError);
  Skeleton broken = c.skeleton;
  broken.patches[0].rectangle = false;
  EXPECT_THROW(quantize_skeleton(broken, 0.5), InputError);
}

TEST(QuantizeSkeleton, AnInconsistentSkeletonIsABugNotBadInput) {
  // Side 2 of one patch gets side 0's arc as well: then its other arcs must sum to 0, which no
  // lengths ≥ 1 do. A traced skeleton never does this (its real lengths solve the equations),
  // so the solver's "infeasible" is reported as an internal error.
  test::TracedCase c = test::traced("rectangle", test::cell_domain(3, 2, 4, [](int, int) { return true; }));
  SkeletonPatch& patch = c.skeleton.patches[0];
  ASSERT_EQ(patch.sides.size(), 4u);
  const int first = patch.sides[0].front();
  patch.arcs.push_back(patch.arcs[static_cast<std::size_t>(first)]);
  patch.forward.push_back(!patch.forward[static_cast<std::size_t>(first)]);
  patch.sides[2] = std::vector<int>(patch.sides[0].begin(), patch.sides[0].end());
  patch.sides[2].push_back(static_cast<int>(patch.arcs.size()) - 1);
  try {
    quantize_skeleton(c.skeleton, 0.5);
    FAIL() << "an infeasible program was solved";
  } catch (const InputError&) {
    FAIL() << "reported as bad input";
  } catch (const NumericalError&) {
    FAIL() << "reported as a numerical failure";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("internal error"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rq

namespace rq {
namespace {

TEST(QuantizeSkeleton, ArcsAtBoundaryFeaturesMayVanish) {
  const test::TracedCase c = test::rectangle_with_features_near_a_corner();
  int feature_arcs = 0;
  for (int a = 0; a < static_cast<int>(c.skeleton.arcs.size()); ++a) feature_arcs += may_vanish(c.skeleton, a);
  EXPECT_EQ(feature_arcs, 3);   // corner–f1, f1–f2, f2–next corner
  const Quantization q = quantize_skeleton(c.skeleton, 1.0);   // the features are a quarter quad apart
  expect_consistent(c.skeleton, q, 0);
  int vanished = 0;
  for (int a = 0; a < static_cast<int>(c.skeleton.arcs.size()); ++a) {
    if (!may_vanish(c.skeleton, a)) { EXPECT_GE(q.segments[static_cast<std::size_t>(a)], 1) << a; }
    vanished += q.segments[static_cast<std::size_t>(a)] == 0;
  }
  EXPECT_EQ(vanished, 2);   // both short arcs; the long one keeps the side's 3 quads
}

TEST(QuantizeSkeleton, VanishingArcsNeverGlueMostOfAQuadEdge) {
  // The two short arcs (a quarter of a unit each) are 0.5 long together: at h = 1 both vanish
  // (above), at h = 0.6 they make 0.83 h of boundary, more than three quarters of a quad edge,
  // so one of them keeps a segment although rounding would give both 0.
  const test::TracedCase c = test::rectangle_with_features_near_a_corner();
  const Quantization q = quantize_skeleton(c.skeleton, 0.6);
  expect_consistent(c.skeleton, q, 0);
  int vanished = 0;
  for (int a = 0; a < static_cast<int>(c.skeleton.arcs.size()); ++a) vanished += q.segments[static_cast<std::size_t>(a)] == 0;
  EXPECT_EQ(vanished, 1);
}

TEST(QuantizeSkeleton, VanishingArcsNeverJoinTwoCorners) {
  const test::TracedCase c = test::rectangle_with_features_near_a_corner();
  const Quantization q = quantize_skeleton(c.skeleton, 100.0);   // every target ≪ 1
  expect_consistent(c.skeleton, q, 0);
  int bottom = 0;   // the segments from corner (0, 0) to corner (3, 0), through the features
  for (int a = 0; a < static_cast<int>(c.skeleton.arcs.size()); ++a)
    if (may_vanish(c.skeleton, a)) bottom += q.segments[static_cast<std::size_t>(a)];
  EXPECT_GE(bottom, 1);
}

}  // namespace
}  // namespace rq

namespace rq {
namespace {

TEST(QuantizeSkeleton, ClosedLoopsGetAtLeastThreeSegments) {
  // The flat torus's seed skeleton: one node, two arcs from it back to itself. However coarse
  // the target, each loop needs three quad edges to be a polygon.
  const test::TracedCase c = test::traced("torus", test::flat_torus(8, 5));
  const Quantization q = quantize_skeleton(c.skeleton, 100.0);
  expect_consistent(c.skeleton, q, 1);
  for (std::size_t a = 0; a < c.skeleton.arcs.size(); ++a)
    if (c.skeleton.arcs[a].from == c.skeleton.arcs[a].to) { EXPECT_GE(q.segments[a], 3) << a; }
}

}  // namespace
}  // namespace rq
