// Feature curves (docs/design.md §2a): interior edges the quad mesh must follow as chains of quad
// edges — sharp creases, CAD curves, or edges the cone spec lists — and the sectors they cut the
// corner fan of a vertex into.
#pragma once
#include <Eigen/Core>
#include <utility>
#include <vector>

#include "ricciquad/mesh/mesh.h"

namespace rq {

/// Feature edges as undirected vertex pairs (i < j), sorted and unique: they survive a rebuild
/// of the mesh from its faces and every flip that leaves them alone (no stage flips them).
struct FeatureCurves {
  std::vector<std::pair<int, int>> edges;
  bool empty() const { return edges.empty(); }
};

/// The pairs as FeatureCurves: each ordered (min, max), sorted, duplicates dropped. Throws
/// InputError for a pair with equal or negative vertices.
FeatureCurves make_feature_curves(std::vector<std::pair<int, int>> pairs);

/// The angle (radians) between the normals in V (#V×3) of the two faces of edge e: 0 where the
/// surface is flat across it, and 0 on a boundary edge (or where a face has no normal).
double dihedral_angle(const Mesh& mesh, const Eigen::MatrixXd& V, Edge e);

/// Interior edges of `mesh` whose two face normals in V (#V×3) differ by more than
/// `dihedral_threshold` radians (the angle between the normals, 0 on a flat surface).
FeatureCurves sharp_edges(const Mesh& mesh, const Eigen::MatrixXd& V, double dihedral_threshold);

/// Per edge of `mesh`, 1 on the interior edges `features` lists, 0 elsewhere (a listed boundary
/// edge is already a boundary and gets 0). Throws InputError naming the first pair that is not
/// an edge of the mesh.
EdgeData<char> feature_edge_flags(const Mesh& mesh, const FeatureCurves& features);

/// The union of two feature sets.
FeatureCurves merge_feature_curves(const FeatureCurves& a, const FeatureCurves& b);

/// The features after the edges (i, j) that are no longer edges of `mesh` were split at their
/// midpoints (V_m = (V_i + V_j)/2, as split_opposite_edges makes them), recursively: each such
/// pair becomes the chain of edges through those midpoints. Throws std::logic_error when a pair
/// is neither an edge nor split (a stage flipped a feature edge: a bug).
FeatureCurves carry_features_through_splits(const FeatureCurves& features, const Mesh& mesh, const Eigen::MatrixXd& V);

/// A sector of the corner fan at a vertex on a feature: the corners from one feature or boundary
/// edge counter-clockwise to the next.
struct Sector {
  int vertex = -1;
  int after = -1;                // far end of the feature/boundary edge on the sector's clockwise side
  std::vector<Corner> corners;   // counter-clockwise
};

/// The sectors at vertex v when a feature edge (`feature`, per edge of `mesh`) meets it, in
/// counter-clockwise order starting, on the boundary, at the boundary edge; empty when no feature
/// edge meets v. A feature that ends at an interior vertex gives one sector holding every corner.
std::vector<Sector> feature_sectors(const Mesh& mesh, const EdgeData<char>& feature, Vertex v);

/// Face regions of `mesh` between feature edges (`feature`, per edge; empty for none): per face, a
/// region index 0..#regions−1, numbered by first face.
std::vector<int> feature_regions(const Mesh& mesh, const EdgeData<char>& feature);

/// Whether any edge is flagged.
bool any_feature(const EdgeData<char>& feature);

}  // namespace rq
