// The smoothest cross field of Knöppel, Crane, Pinkall, Schröder 2013 ("Globally optimal
// direction fields"), face-based, with boundary alignment and optional curvature alignment.
#pragma once
#include <Eigen/Core>
#include <optional>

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
};

/// The cross field u (per face, in the 4-fold representation u = e^{4iφ}) minimising the
/// discrete connection Dirichlet energy Σ_e w_e |u_g − r_e u_f|², w_e = l_e²/(A_f + A_g), r_e the
/// transport across e. Faces with a boundary edge are fixed to that edge's direction (hard
/// constraints; one sparse solve of the interior); a closed surface takes the smallest
/// eigenvector of the energy against the face areas (inverse iteration with one CHOLMOD
/// factorization). V is #V×3. Throws InputError for a mesh without faces or V of the wrong
/// size, NumericalError when the system cannot be factorized.
CrossField smoothest_cross_field(const Mesh& mesh, const Eigen::MatrixXd& V, const SmoothestFieldOptions& options = {});

/// The smallest connection adjustment (least squares over the edges, boundary edges weighted
/// 100× to keep the field aligned there) after which a field parallel for the adjusted
/// connection has exactly the valences `valence` (Crane, Desbrun, Schröder 2010, "Trivial
/// connections on discrete surfaces"): Σ around v = 4Θ_v − 2π·k_v at every vertex. One solve
/// of a weighted graph Laplacian. Throws InputError when the valences violate Gauss–Bonnet.
EdgeData<double> cone_connection(const Mesh& mesh, const CornerData<double>& corner_angles, const VertexData<int>& valence);

/// The smoothest cross field whose valences are exactly `valence` (per vertex; 4 inside, 2 on
/// the boundary where regular): smoothest_cross_field for the connection adjusted by
/// cone_connection (Knöppel et al. 2013 §5, prescribed singularities). Empty when the field's
/// valences come out different (the adjustment is too large for the field to follow it, e.g.
/// very close cones of opposite sign), so the caller can fall back. V is #V×3.
std::optional<CrossField> cross_field_with_valences(const Mesh& mesh, const Eigen::MatrixXd& V, const VertexData<int>& valence);

}  // namespace rq
