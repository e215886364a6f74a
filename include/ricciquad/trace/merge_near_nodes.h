// Near-coincident skeleton nodes merged (docs/design.md §8): a discrete seamless map meets the
// critical trajectories that symmetry or trivial holonomy force (a separatrix from a cone back
// to a cone, two prongs on one line) only up to round-off and discretisation error, so exact
// tracing leaves T-junctions a hair's breadth from a cone and pairs of parallel arcs that are
// one separatrix. Merging them restores the skeleton the smooth map has.
#pragma once
#include "ricciquad/trace/skeleton.h"

namespace rq {

/// What merge_near_nodes changed.
struct NodeMerges {
  int contracted_arcs = 0;   // arcs shorter than the distance whose end nodes became one
  int shortened_arcs = 0;    // arcs that ran along a shorter one from its start, now starting at its far end
  int duplicate_arcs = 0;    // arcs that ran along another arc between the same node directions
};

/// Contracts every skeleton arc shorter than `distance` (uv units) whose ends are not both
/// prong origins (cones, corners, seeds, feature corners), lie both inside or both on the
/// boundary, and both off any feature or both on one with the arc a Feature arc: the kept node
/// (a prong origin, else a boundary feature, if there is one) takes the other node's arcs, their
/// directions carried into its frame by the straight contracted arc. Then, where two arcs leave
/// a node in one direction, shortens the longer (never a Feature arc) to start at the shorter's
/// far node (a T-junction or crossing it passes); removes every arc that joins the same two node
/// directions as another arc (both are the same separatrix; a cone-to-cone one becomes Critical,
/// a Feature arc is the one kept), and renumbers the nodes. Arc lengths (in the per-corner
/// map `uv` of `mesh`), polylines and node degrees are kept consistent.
NodeMerges merge_near_nodes(Skeleton& skeleton, double distance, const Mesh& mesh,
                            const CornerData<Eigen::Vector2d>& uv);

}  // namespace rq
