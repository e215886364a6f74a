// Hand-made skeleton graphs for the tests of the graph stages (patches, merges).
#pragma once
#include "ricciquad/trace/skeleton.h"

namespace rq::test {

/// An arc of the given kind between nodes with its end directions (node frames) and uv length.
inline SkeletonArc skeleton_arc(ArcKind kind, int from, int to, double from_angle, double to_angle,
                                double uv_length = 0) {
  SkeletonArc a;
  a.kind = kind;
  a.from = from;
  a.to = to;
  a.from_angle = from_angle;
  a.to_angle = to_angle;
  a.uv_length = uv_length;
  return a;
}

}  // namespace rq::test
