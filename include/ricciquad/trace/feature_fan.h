// Feature curves in the vertex fans of a seamless map (docs/design.md §8): the sectors a vertex's
// fan is cut into by feature and boundary edges, and which vertices on features are skeleton nodes.
#pragma once
#include <vector>

#include "ricciquad/mesh/mesh.h"
#include "ricciquad/trace/prong_path.h"
#include "ricciquad/trace/uv_fan.h"

namespace rq {

/// A sector of a vertex fan: the corners from one wall (a feature or boundary edge)
/// counter-clockwise to the next (feature_sectors, mesh/feature_edges.h).
struct FanSector {
  int first = 0;        // fan index of its first corner, whose first edge is the wall
  int corners = 0;      // number of corners
  double start = 0;     // fan angle of the wall
  double angle = 0;     // uv angle of the sector
  int quarters = 0;     // the angle in quarter turns
};

/// The sectors of `fan` between the edges flagged in `feature` (per edge) and the boundary, in
/// fan order; empty when no feature edge meets the vertex. Throws std::logic_error when a
/// sector's uv angle is not a positive multiple of π/2 (within 1e-6 rad): the upstream stages
/// guarantee it, and prongs from such a sector would not follow the map's axes.
std::vector<FanSector> fan_sectors(const Mesh& mesh, const EdgeData<char>& feature, const VertexFan& fan);

/// Fills in.feature from `feature` (SeamlessMap::feature, empty or all zero for none: then
/// nothing is set) and in.feature_vertex: a vertex on a feature is a Node when it is singular,
/// when the feature and boundary edges at it are not exactly 2, or when one of its sectors is not
/// π (the curve turns there). Throws std::logic_error when a feature edge is a boundary edge or
/// not an iso-line of the map (its two uv ends differ in both coordinates by more than 1e-6 of
/// its length), or a sector angle is not a multiple of π/2.
void set_features(TraceInput& in, const EdgeData<char>& feature);

}  // namespace rq
