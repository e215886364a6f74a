// Valences of the sectors a feature curve cuts a vertex's corner fan into (docs/design.md §4):
// each sector's angle rounded to a multiple of π/2, so the curve turns there by quarter turns.
#pragma once
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/mesh/feature_edges.h"
#include "ricciquad/mesh/mesh.h"

namespace rq {

/// Valence of each of `sectors` (feature_sectors at one vertex): its angle θ in V (#V×3) rounded
/// to k = round(θ/(π/2)) ≥ 1. When `total` is given the valences are moved, one quarter turn at a
/// time on the sector whose rounding is farthest in that direction, until they sum to it (a
/// prescribed cone on a feature). Throws InputError when total < #sectors (each needs ≥ 1).
std::vector<int> rounded_sector_valences(const Mesh& mesh, const Eigen::MatrixXd& V, const std::vector<Sector>& sectors,
                                         std::optional<int> total = std::nullopt);

/// The sector valences at every vertex on a feature (`feature`, per edge of `mesh`): rounded,
/// with the vertex's valence as total where `prescribed` gives one (> 0), sorted by vertex.
std::vector<SectorValence> sector_valences(const Mesh& mesh, const Eigen::MatrixXd& V, const EdgeData<char>& feature,
                                           const VertexData<int>& prescribed);

/// `previous` sector valences (of a triangulation before a rebuild, refinement or flips over the
/// same vertices) for the sectors of `mesh` with features `feature`: a sector keeps the valence
/// of the one bounded by the same edge, or by the edge it is a piece of (its far end lies on that
/// edge in V, #V×3, after a midpoint split); a vertex that had no sectors (a midpoint on a feature)
/// gets its rounded ones. Throws std::logic_error when a sector of a vertex that had sectors has
/// no such predecessor (a bug: a stage moved a feature edge).
std::vector<SectorValence> carry_sector_valences(const std::vector<SectorValence>& previous, const Mesh& mesh,
                                                 const Eigen::MatrixXd& V, const EdgeData<char>& feature);

}  // namespace rq
