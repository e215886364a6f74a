// The chart changes of the integer-grid map between patch grids (docs/design.md §10).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "ricciquad/extract/extract_quads.h"

namespace rq {

/// A run of border edges that two patch grids share (or one grid with itself, around a
/// handle), and the chart change across it: integer point (i, j) of grid `from` is point
/// R^quarter_turns·(i, j) + translation of grid `to`, R the rotation by π/2.
struct GridTransition {
  int from = -1, to = -1;   // indices into QuadMesh::grids
  int quarter_turns = 0;    // 0..3
  Eigen::Vector2i translation = Eigen::Vector2i::Zero();
  int edges = 0;            // consecutive border edges of `from` along one side with this change
};

/// Every chart change of the quad mesh's integer-grid map: each border edge of a grid that is
/// also a border edge of a grid side elsewhere (same two quad vertices) gives the rotation by
/// k·π/2 and the integer translation taking its points in the one grid to their points in the
/// other, exactly (integer arithmetic); consecutive edges with the same change form one run. The
/// change must keep orientation — the first grid's side of the edge goes to the side away from
/// the second grid's cells — and no border edge may lie on more than two grid sides; otherwise
/// the extractor broke its own grids (std::logic_error). Each shared run appears once from
/// each side.
std::vector<GridTransition> grid_transitions(const QuadMesh& quads);

}  // namespace rq
