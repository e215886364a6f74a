// The smoothest cross field of Knöppel, Crane, Pinkall, Schröder 2013 ("Globally optimal
// direction fields"), face-based, with boundary alignment and optional curvature alignment.
#pragma once
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/field/cross_field.h"
#include "ricciquad/mesh/mesh.h"

namespace rq {

struct SmoothestFieldOptions {
  /// Also align to principal curvature directions (Knöppel et al. 2013 §6.2): the field is then
  /// the solution of (A + t·M) u = t·M q, q the curvature cross field with magnitude |κ1 − κ2|.
  bool align_curvature = false;
  /// Smoothing length of the curvature alignment in input units (t = 1/length²); > 0.
  double curvature_length = 1.0;
  /// Per edge (the orientation of halfedge(e)): an adjustment, added to the Levi-Civita
  /// transport of the 4-fold representation across the edge, that moves the field's
  /// singularities (see cone_connection); empty for none.
  EdgeData<double> connection_adjustment;
  /// Per edge, 1 on feature edges (feature_edge_flags); empty for none. The faces on both sides of
  /// a feature edge are fixed to its direction, as faces with a boundary edge are to theirs
  /// (constraint_halfedge decides for a face with two such edges).
  EdgeData<char> feature;
};

/// The cross field u (per face, in the 4-fold representation u = e^{4iφ}) minimising the
/// discrete connection Dirichlet energy Σ_e w_e |u_g − r_e u_f|², w_e = l_e²/(A_f + A_g), r_e the
/// transport across e. Faces with a boundary or feature edge are fixed to that edge's direction
/// (hard constraints, constraint_halfedge; one sparse solve of the others); a closed surface
/// without features takes the smallest eigenvector of the energy against the face areas (inverse
/// iteration with one CHOLMOD factorization). V is #V×3. Throws InputError for a mesh without
/// faces, V, the adjustment or the feature flags of the wrong size, NumericalError when the
/// system cannot be factorized.
CrossField smoothest_cross_field(const Mesh& mesh, const Eigen::MatrixXd& V, const SmoothestFieldOptions& options = {});

/// The smallest connection adjustment (least squares over the edges, boundary edges weighted
/// 100× to keep the field aligned there, feature edges (`feature`, per edge, empty for none) held
/// at 0) after which a field parallel for the adjusted connection has exactly the valences
/// `valence` (Crane, Desbrun, Schröder 2010, "Trivial connections on discrete surfaces"):
/// Σ around v = 4Θ_v − 2π·k_v at every vertex, and at a vertex on a feature the same per sector
/// (`sector_valence[v]`, in feature_sectors order; what field_sector_valences reads back), the
/// sums taken on the surface cut open along the features. A face fixed to one wall of a sector
/// but touching another (constraint_halfedge) enters with its fixed jump there. One solve of a
/// weighted graph Laplacian (of the cut surface's vertices). Throws InputError when the valences
/// violate Gauss–Bonnet on the surface or on a region between feature curves.
EdgeData<double> cone_connection(const Mesh& mesh, const CornerData<double>& corner_angles, const VertexData<int>& valence,
                                 const EdgeData<char>& feature = {},
                                 const VertexData<std::vector<int>>& sector_valence = {});

/// The smoothest cross field whose valences are exactly `valence` (per vertex; 4 inside, 2 on
/// the boundary where regular): smoothest_cross_field for the connection adjusted by
/// cone_connection (Knöppel et al. 2013 §5, prescribed singularities), aligned on both sides with
/// the feature edges `feature` (per edge, empty for none), with the sector valences `sectors`
/// at the vertices on them (ConeSet::sectors: every sector of every such vertex, sorted by
/// vertex). Empty when the field's valences or sector valences come out different (the
/// adjustment is too large for the field to follow it, e.g. very close cones of opposite sign, or
/// a sector of one triangle corner whose valence is not that corner's angle rounded), so the
/// caller can fall back. V is #V×3. Throws InputError when a sector of a vertex on a feature has
/// no valence in `sectors`.
std::optional<CrossField> cross_field_with_valences(const Mesh& mesh, const Eigen::MatrixXd& V, const VertexData<int>& valence,
                                                    const EdgeData<char>& feature = {},
                                                    const std::vector<SectorValence>& sectors = {});

}  // namespace rq
