// Synthetic skeletons for the quantize and extract tests, traced from tests/trace's seamless maps.
#pragma once
#include <string>
#include <vector>

#include "../trace/synthetic_maps.h"
#include "ricciquad/trace/skeleton.h"

namespace rq::test {

/// A named seamless map with its traced skeleton.
struct TracedCase {
  std::string name;
  SeamlessCase map;
  Skeleton skeleton;
};

/// Traces `c` into a named case.
inline TracedCase traced(std::string name, SeamlessCase c) {
  Skeleton s = trace_skeleton(map_of(c), c.valence);
  return {std::move(name), std::move(c), std::move(s)};
}

/// The rectangle, L-shape, staircase (T-junctions), k squares around a cone, jittered (skewed
/// triangles) variants, and the flat and turned cube (oblique prongs). cone_disk with a turned
/// frame is left out: its boundary is not axis-aligned, so its patches are not uv rectangles.
inline std::vector<TracedCase> traced_cases() {
  std::vector<TracedCase> cases;
  cases.push_back(traced("rectangle", cell_domain(3, 2, 4, [](int, int) { return true; })));
  cases.push_back(traced("l_shape", cell_domain(2, 2, 5, [](int i, int j) { return !(i == 1 && j == 1); })));
  cases.push_back(traced("l_shape_jittered", cell_domain(2, 2, 6, [](int i, int j) { return !(i == 1 && j == 1); }, 0.25)));
  auto stair = [](int i, int j) { return !((j == 3 && i <= 1) || (i == 3 && j == 0)); };
  cases.push_back(traced("staircase", cell_domain(4, 4, 3, stair, 0.25)));
  for (int k : {3, 5, 6}) cases.push_back(traced("cone_disk_" + std::to_string(k), cone_disk(k, 4, 0.0, 0.2)));
  cases.push_back(traced("flat_cube", flat_cube(3)));
  cases.push_back(traced("turned_cube", flat_cube(5, 0.35)));
  cases.push_back(traced("turned_cube_jittered", flat_cube(5, 0.7, 0.2)));
  return cases;
}

/// The 3×2 rectangle (4×4 squares per cell) traced with boundary features at the two bottom
/// vertices next to its corner (0, 0), a quarter and a half square away.
inline TracedCase rectangle_with_features_near_a_corner() {
  SeamlessCase c = cell_domain(3, 2, 4, [](int, int) { return true; });
  TraceOptions options;
  for (int v = 0; v < c.mesh.nVertices(); ++v)
    if (c.V(v, 1) == 0 && c.V(v, 0) > 0 && c.V(v, 0) < 0.6) options.boundary_features.push_back(v);
  Skeleton s = trace_skeleton(map_of(c), c.valence, options);
  return {"rectangle_features", std::move(c), std::move(s)};
}

}  // namespace rq::test
