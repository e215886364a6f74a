// Gauss–Bonnet on every region between feature curves (docs/design.md §4): each region, cut
// open along the curves, is flat with its cones and must balance its own curvature.
#pragma once
#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/mesh/mesh.h"

namespace rq {

/// Throws InputError naming the first region (by a face in it) whose cones and sector valences
/// break Gauss–Bonnet on the region cut open along the feature curves (`feature`, per edge):
/// Σ(4−k) over its inner vertices + Σ(2−k) over its border vertices and sectors = 4χ(region),
/// with the fix. Nothing to check without features (require_gauss_bonnet covers the surface).
void require_region_gauss_bonnet(const Mesh& mesh, const ConeSet& cones, const EdgeData<char>& feature);

}  // namespace rq
