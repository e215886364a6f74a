// The finite-element formats write_mesh writes by extension (docs/formats.md, "Finite-element
// meshes"): Gmsh MSH 4.1, legacy VTK, VTK XML UnstructuredGrid and Abaqus input, all ASCII, with
// the boundary loops of rq::group_boundary_loops as named groups. Callers check V (finite, #V×3)
// and the face indices first; the texts are written atomically by write_mesh.
#pragma once
#include <Eigen/Core>
#include <string>

#include "ricciquad/io/boundary_groups.h"

namespace rq {

/// Gmsh MSH 4.1 ASCII: one surface entity with the faces (element type 3 quads, 2 triangles) in
/// the physical surface `surface_name`, one curve entity per loop with its 2-node lines (type 1)
/// in a physical curve of the loop's name; physical tags 1…L for the loops, L+1 for the surface.
/// Nodes are tagged vertex index + 1 and classified on their loop's curve or on the surface.
std::string msh_text(const Eigen::MatrixXd& V, const MeshGroups& groups);

/// Legacy VTK (DataFile Version 3.0) ASCII unstructured grid: the faces (VTK_QUAD 9, VTK_TRIANGLE
/// 5), then one VTK_LINE (3) cell per boundary edge; cell array "boundary_id" is 0 on faces and
/// the loop's number 1…L on its lines; field data maps each group name to its boundary_id.
std::string vtk_legacy_text(const Eigen::MatrixXd& V, const MeshGroups& groups);

/// VTK XML UnstructuredGrid (.vtu) ASCII with the cells, "boundary_id" and field data of
/// vtk_legacy_text.
std::string vtu_text(const Eigen::MatrixXd& V, const MeshGroups& groups);

/// Abaqus input: *NODE (x, y for a planar mesh, else x, y, z), *ELEMENT of type CPS4/CPS3 (plane
/// stress, planar) or S4/S3 (shell) in ELSET `surface_name`, and per loop an *NSET and an *ELSET
/// of its name (its nodes; the faces with an edge on it) and an element-based *SURFACE
/// "<name>_edges" of those faces' edge labels S1…Sk. Nodes and elements are numbered from 1.
std::string inp_text(const Eigen::MatrixXd& V, const MeshGroups& groups);

}  // namespace rq
