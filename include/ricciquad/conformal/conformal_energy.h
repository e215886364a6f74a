// The convex discrete-conformal energy in closed form (Springborn–Schröder–Pinkall 2008).
#pragma once
#include <Eigen/Core>

#include "ricciquad/mesh/mesh.h"

namespace rq {

/// Milnor's Lobachevsky function Л(θ) = −∫₀^θ log|2 sin t| dt = ½·Cl₂(2θ), to about 1e-15.
double lobachevsky(double theta);

/// E(u) = Σ_faces Σ_corners (2α·log l_opp + 2Л(α)) − π·Σ_corners u_vertex + Σ_v Θ̂_v·u_v for the
/// metric `lengths` = conformal_lengths(l⁰, u) with corner `angles`: convex, ∇E = Θ̂ − Θ(u),
/// ∇²E = cotan Laplacian (SSP 2008 eq. 4.8 in log-length form; extended to degenerate triangles,
/// where Л(0) = Л(π) = 0, Bobenko–Pinkall–Springborn 2015).
double conformal_energy(const Mesh& mesh, const EdgeData<double>& lengths, const CornerData<double>& angles,
                        const VertexData<double>& target_angles, const Eigen::VectorXd& u);

/// −2π·Σ_e log l⁰_e of the base lengths: added to conformal_energy it makes the energy one
/// function of u on every triangulation Ptolemy flips reach. The flip of a quadrilateral that
/// is cocircular in the metric at u (where the Delaunay triangulation changes) changes the
/// corner terms by 2π·log(l_kl / l_ij) and the −π·u terms by −π(u_k + u_l − u_i − u_j), which
/// sum to 2π·log(l⁰_kl / l⁰_ij) (Springborn 2020, the energy of the Delaunay triangulation).
double flip_invariant_offset(const Mesh& mesh, const EdgeData<double>& base_lengths);

}  // namespace rq
