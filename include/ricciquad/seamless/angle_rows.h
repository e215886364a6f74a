// The angle-sum constraints of the seamless stage (docs/design.md §7): one per vertex, or one per
// sector where feature curves cut a vertex's fan, with the rows every region implies dropped.
#pragma once
#include <vector>

#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/mesh/mesh.h"

namespace rq {

/// One angle-sum row: the corners whose angles must add up to `target`.
struct AngleRow {
  int vertex = -1;
  int after = -1;    // the sector's Sector::after, or −1 for the whole fan
  std::vector<Corner> corners;
  double target = 0;
};

/// The independent angle-sum rows, and the ones left out because they follow from the rest.
struct AngleRows {
  std::vector<AngleRow> kept;
  std::vector<AngleRow> implied;
};

/// A row per vertex (its whole fan, target_angles[v]) or, at a vertex on a feature (`feature`, per
/// edge; empty for none), per sector (valence·π/2 from `sectors`, keyed by vertex and Sector::after).
/// Feature curves cut the surface into regions; the rows of a region partition its corners, whose
/// angles sum to π per face whatever the metric, so the last row of each region is implied (Gauss–
/// Bonnet per region) and left out: without features that is the last vertex's row. Throws
/// std::logic_error when a sector has no valence in `sectors`.
AngleRows angle_rows(const Mesh& mesh, const VertexData<double>& target_angles, const EdgeData<char>& feature,
                     const std::vector<SectorValence>& sectors);

}  // namespace rq
