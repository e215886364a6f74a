// Element quality of a quad mesh (docs/design.md §11): scaled Jacobian, angles, edge ratios, valences.
#pragma once
#include <Eigen/Core>
#include <map>

namespace rq {

/// Quality figures of a quad mesh; angles in degrees.
struct QuadQuality {
  Eigen::VectorXd scaled_jacobian;   // #Q, in [−1, 1]
  Eigen::VectorXd edge_ratio;        // #Q, longest / shortest edge, ≥ 1 (+∞ for a zero-length edge)
  double min_scaled_jacobian = 0, mean_scaled_jacobian = 0, max_scaled_jacobian = 0;
  double mean_angle_deviation = 0, max_angle_deviation = 0;   // |corner angle − 90°| over all corners
  double mean_edge_ratio = 0, max_edge_ratio = 0;
  int inverted = 0;                          // quads with scaled Jacobian ≤ 0
  std::map<int, int> interior_valence;       // edges at an interior vertex → number of vertices
  std::map<int, int> boundary_valence;       // edges at a boundary vertex → number of vertices
};

/// Scaled Jacobian of the quad p0 p1 p2 p3 (Verdict, Stimpson et al. 2007): the minimum over the
/// four corners of n·(e_next × e_prev)/(|e_next||e_prev|), the two corner edges normalised and
/// their cross product signed against the unit normal n. `reference` is n when non-zero;
/// otherwise n is the quad's own average (vector-area, Newell) normal (p2−p0)×(p3−p1), which for
/// a planar quad is its plane normal with the orientation of its corner order. 0 when an edge
/// has zero length or the normal vanishes (a symmetric bow-tie).
double quad_scaled_jacobian(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                            const Eigen::Vector3d& p3, const Eigen::Vector3d& reference = Eigen::Vector3d::Zero());

/// Quality of the quad mesh V (#V×3), Q (#Q×4, counter-clockwise): per-quad scaled Jacobian
/// (quad_scaled_jacobian) and edge ratio with min/mean/max, corner angle deviation from 90°
/// (a corner whose edges turn against the normal is reflex, its angle > 180°; a corner with a
/// zero-length edge counts as 90° off), inverted count, and valence histograms, where a vertex
/// is on the boundary when one of its edges has a single quad. `reference_normals` is empty
/// (every quad signed against its own average normal), 1×3 (one direction for all, e.g. +z for
/// a planar mesh: then a quad ordered clockwise counts as inverted) or #Q×3 (e.g. the input
/// surface normal at each quad). Throws InputError for malformed arrays (check_face_arrays).
QuadQuality quad_quality(const Eigen::MatrixXd& V, const Eigen::MatrixXi& Q,
                         const Eigen::MatrixXd& reference_normals = Eigen::MatrixXd());

}  // namespace rq
