// Topology and conformity of a quad mesh (docs/design.md §11), checked independently of the pipeline.
#pragma once
#include <Eigen/Core>

namespace rq {

/// Topology summary of a quad mesh. Vertices counts only the vertices some quad references.
struct QuadTopology {
  int vertices = 0, edges = 0, faces = 0;
  int euler = 0;                  // χ = V − E + F
  int components = 0;             // edge-connected components
  int boundary_loops = 0;         // cycles of boundary edges (meaningful when manifold)
  int unreferenced_vertices = 0;  // rows of V no quad uses
  int degenerate_quads = 0;       // quads repeating a vertex index
  int non_manifold_edges = 0;     // edges of more than two quads
  int inconsistent_edges = 0;     // edges whose two quads traverse them in the same direction
  int non_manifold_vertices = 0;  // vertices whose quads form more than one fan (pinched)
  int duplicated_vertices = 0;    // referenced vertices within 1e-12·diagonal of a lower-index one
  int t_junctions = 0;            // vertices lying in the interior of an edge they do not belong to
  bool manifold = false;          // no degenerate quad, non-manifold or inconsistent edge or pinched vertex
  bool conforming = false;        // manifold, no duplicated vertex and no T-junction
};

/// Topology of the quad mesh V (#V×3), Q (#Q×4): edges grouped by sorting, fans and boundary
/// loops by union–find, duplicated vertices by rq::weld_coincident_vertices and T-junctions by
/// t_junction_vertices, both with tolerance 1e-12 × bounding-box diagonal. A hanging vertex that
/// was moved onto a curved surface lies off the straight edge and is not a geometric T-junction
/// here; its crack still shows as extra boundary edges (boundary_loops, non_manifold_vertices
/// differ from the input's). Throws InputError for malformed arrays (check_face_arrays).
QuadTopology quad_topology(const Eigen::MatrixXd& V, const Eigen::MatrixXi& Q);

}  // namespace rq
