// Unfolding the few quads a distorted map folds (docs/design.md §10): smart Laplacian smoothing of
// the free quad vertices near them, on the input surface.
#pragma once
#include <Eigen/Core>

#include "ricciquad/extract/extract_quads.h"
#include "ricciquad/mesh/mesh.h"

namespace rq {

/// Per quad, the unit normal of the input surface (#V×3 positions V of `mesh`) where the quad
/// lies: the sum of the normals at its four surface points (a face's normal, or at a mesh vertex
/// the area-weighted normals around it). The reference against which a quad counts as inverted.
Eigen::MatrixXd quad_surface_normals(const QuadMesh& quads, const Mesh& mesh, const Eigen::MatrixXd& V);

/// How far untangle_quads goes.
struct UntangleOptions {
  /// Quads whose scaled Jacobian is at most this are improved (the inverted ones, ≤ 0, and
  /// slivers); vertices of the other quads stay on their grid points.
  double target_jacobian = 0.3;
  int sweeps = 30;   // passes at most
};

/// What untangle_quads did.
struct Untangling {
  int inverted_before = 0, inverted_after = 0;           // quads with scaled Jacobian ≤ 0
  int below_target_before = 0, below_target_after = 0;   // quads at or below target_jacobian
  int moved_vertices = 0;                                // distinct quad vertices moved
};

/// Moves the free quad vertices (neither singular, nor on a feature arc, nor on the quad mesh's
/// boundary) of the quads
/// at or below options.target_jacobian (inverted ones and slivers) and of their neighbours, one
/// at a time, to the best of a few candidates —
/// toward the mean of their edge neighbours (smart Laplacian smoothing, Freitag, Jones,
/// Plassmann 1995), then a compass search in the tangent plane — each projected back onto the
/// input surface (the nearest point, kept only when it lies near the candidate, so it stays on
/// the same sheet), taking a move only when it raises the smallest scaled Jacobian of the
/// vertex's quads (signed against quad_surface_normals). Every other vertex stays exactly where
/// extraction put it, so the mesh keeps its connectivity, its singular vertices and its border;
/// the smallest scaled Jacobian at a moved vertex only rises. Runs at most options.sweeps passes
/// and stops when no quad is at or below the target or a pass moves nothing. `F` is #F×3, the
/// faces of `mesh`.
Untangling untangle_quads(QuadMesh& quads, const Mesh& mesh, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                          const UntangleOptions& options = {});

}  // namespace rq
