// The features the isotropic remesher keeps (isotropic_remesh.h): boundary and sharp edges, the
// vertices fixed among them, and the nearest points of the input surface and of its feature edges.
#pragma once
#include <Eigen/Core>
#include <optional>
#include <utility>
#include <vector>

#include "remesh_mesh.h"
#include "ricciquad/mesh/mesh.h"
#include "ricciquad/metrics/triangle_tree.h"

namespace rq::remesh {

/// The input's feature edges (boundary and sharp) as vertex pairs, and how many are sharp.
struct InputFeatures {
  std::vector<std::pair<int, int>> edges;
  int sharp_edges = 0;
  int fixed_vertices = 0;
};

/// Marks on `mesh` (just built from V and input's faces) the boundary vertices, the feature
/// edges — boundary edges and interior edges whose face normals differ by more than
/// `sharp_angle` radians — and the vertex kinds: `kept` vertices Fixed, vertices on exactly two
/// feature edges that turn by at most `sharp_angle` Feature, other vertices on feature edges
/// (corners, ends, junctions) Fixed, the rest Free.
InputFeatures mark_features(RemeshMesh& mesh, const Mesh& input, const Eigen::MatrixXd& V, double sharp_angle,
                            const std::vector<int>& kept);

/// Nearest points on the input triangles and on the input's feature edges (TriangleTree; each
/// feature edge is a degenerate triangle, whose nearest point is that of the segment).
class SurfaceProjector {
 public:
  SurfaceProjector(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const std::vector<std::pair<int, int>>& features);
  /// p moved to the nearest point of what a vertex of `kind` lives on: the surface for Free, the
  /// feature edges for Feature; a Fixed vertex is not projected (p itself).
  Eigen::Vector3d project(VertexKind kind, const Eigen::Vector3d& p) const;
  const TriangleTree& surface() const { return surface_; }

 private:
  TriangleTree surface_;
  std::optional<TriangleTree> features_;
};

}  // namespace rq::remesh
