// Nodes and arcs of the skeleton from the resolved motorcycle graph (docs/design.md §8).
#pragma once
#include "ricciquad/trace/motorcycle_graph.h"
#include "ricciquad/trace/skeleton.h"

namespace rq {

/// Fills skeleton.nodes and skeleton.arcs: a node at every singular vertex, at every point
/// where a prong stopped on a trail (T-junction) or at the boundary; trails split at the
/// nodes lying on them, head-on pairs joined into one cone-to-cone arc, a Feature node at each
/// listed boundary vertex that is not singular, and every boundary loop split at its nodes
/// into boundary arcs. With features (TraceInput::feature): a FeatureCorner node at every feature
/// node that is not singular, a FeatureHit where a prong stopped on a feature (a 2π node in the
/// chart of the face it arrived from, shared by a prong arriving at the same point from the other
/// side), and every feature curve split at its nodes into Feature arcs (a closed one without any
/// node gets a FeatureLoopPoint). Every arc end carries its direction in the
/// node's frame (fan angle at a vertex, chart angle elsewhere) for the patch traversal.
void skeleton_graph(const TraceInput& input, const MotorcycleGraph& graph, const std::vector<int>& boundary_features,
                    Skeleton& skeleton);

}  // namespace rq
