// Named boundary loops of a polygon mesh, the groups the finite-element writers (MSH, VTK, Abaqus)
// attach boundary conditions to (docs/formats.md, "Finite-element meshes").
#pragma once
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace rq {

/// One boundary loop: its name and its edges as polygon halfedges k·f+i of MeshGroups::F (from
/// F(f,i) to F(f,(i+1)%k)), in order along the loop (the head of one is the tail of the next).
struct BoundaryLoop {
  std::string name;
  std::vector<int> halfedges;
};

/// The edges of a mesh on one CAD curve: its entity tag and vertex pairs of the written mesh.
struct CadCurveEdges {
  int tag = 0;
  std::vector<std::array<int, 2>> edges;
};

/// A mesh's faces as the finite-element writers write them, with its named groups.
struct MeshGroups {
  Eigen::MatrixXi F;                // the input faces; a clockwise planar mesh reversed to counter-clockwise
  bool planar = false;              // every vertex has z = 0 exactly (a domain spec's mesh)
  std::string surface_name;         // the group of all faces: "domain" (planar) or "surface"
  std::vector<BoundaryLoop> loops;  // planar: "outer" then "hole_1", "hole_2", …; else "boundary_1", …
  /// Empty, or per face (row of F) the tag of the CAD surface it lies on: the MSH writer then
  /// writes one surface entity per tag, each also in its physical surface "cad_surface_<tag>".
  std::vector<int> face_surface;
  /// Empty, or the mesh's edges on each CAD curve: the MSH writer then writes a curve entity per
  /// CAD curve, its edges as line elements in the physical curve "cad_curve_<tag>".
  std::vector<CadCurveEdges> cad_curves;
};

/// The boundary loops of the #F×k polygons F over the #V×3 vertices V, traced along their
/// edges (rq::group_polygon_edges) and named. Planar: a loop of positive signed area (counter-
/// clockwise once the mesh is) is the outer boundary, "outer" (or "outer_1", … for several
/// components), a negative one a hole, "hole_1", …; a surface's loops are "boundary_1", …; each
/// kind numbered by the centroid of its vertices, by increasing x, then y, then z. A closed
/// surface has none. Throws InputError naming `path` and the edge or vertex when the mesh is not
/// manifold and consistently oriented (an edge of three faces or traversed twice the same way, a
/// vertex where two boundary loops touch), since its boundary loops are then ambiguous.
MeshGroups group_boundary_loops(const std::string& path, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

}  // namespace rq
