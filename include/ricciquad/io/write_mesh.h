// Mesh writers: OBJ (with per-corner uv), OFF, PLY, and the finite-element formats MSH, VTK,
// VTU, Abaqus INP; triangles or quads. Writes are atomic.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "ricciquad/io/boundary_groups.h"

namespace rq {

/// Writes a file atomically: `write` fills a temporary file next to `path`, which is renamed
/// onto `path` only when everything succeeded; a failure leaves no partial file. Throws
/// InputError when the folder is not writable.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

/// Writes a polygon mesh (#V×3 positions, #F×k indices, k = 3 or 4) by extension: .obj .off .ply,
/// or the finite-element formats .msh (Gmsh 4.1) .vtk (legacy) .vtu (XML) .inp (Abaqus) with the
/// boundary loops as named groups (group_boundary_loops, element_formats.h). Values are written
/// at full double precision (17 significant digits); non-finite values, and for the
/// finite-element formats a mesh without well-defined boundary loops, are refused with
/// InputError before anything is written. `surface_tags` is empty or holds per face the CAD
/// surface it lies on (MeshGroups::face_surface): .msh then writes a physical surface per CAD
/// surface besides the whole surface's; `curve_edges` the edges on each CAD curve
/// (MeshGroups::cad_curves), which .msh writes as a physical curve per CAD curve; the other
/// formats ignore both.
void write_mesh(const std::string& path, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                const std::vector<int>& surface_tags = {}, const std::vector<CadCurveEdges>& curve_edges = {});

/// Writes an OBJ with per-corner texture coordinates: #F·k × 2 `uv`, row 3f+j (k·f+j) for
/// corner j of face f, emitted as `vt` lines and `f v/vt` faces. A finite-element extension
/// (.msh .vtk .vtu .inp) is refused with InputError: they have no per-corner uv.
void write_obj_with_uv(const std::string& path, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                       const Eigen::MatrixXd& uv);

/// Writes polylines (each a k×3 point list) as an OBJ of `v` and `l` records; a finite-element
/// extension is refused with InputError.
void write_polylines_obj(const std::string& path, const std::vector<Eigen::MatrixXd>& polylines);

}  // namespace rq
