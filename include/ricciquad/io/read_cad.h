// CAD models (STEP, IGES, BRep, Gmsh .geo) read and triangulated by Gmsh's OpenCASCADE kernel
// (docs/design.md §2, "CAD input").
#pragma once
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "ricciquad/core/diagnostics.h"

namespace rq {

/// Triangles over a CAD model's area when no quad size is given.
constexpr double kDefaultCadTriangles = 20000;
/// Most triangles a CAD model is meshed with; a smaller quad size is refused.
constexpr double kMaxCadTriangles = 2e6;
/// The triangle edge is the quad edge divided by this (about 9 triangles per quad).
constexpr double kCadTrianglesPerQuadEdge = 2;

/// The quad size of the command (--size or --faces; both 0 when neither was given), from which
/// a CAD model's triangle size is derived.
struct CadMeshSize {
  double quad_size = 0;   // quad edge length in model units (--size)
  int quad_faces = 0;     // approximate quad count (--faces)
};

/// One CAD curve as the mesh edges along it.
struct CadCurve {
  int tag = 0;                              // the curve's entity tag in the CAD model
  std::vector<int> surfaces;                // tags of the CAD surfaces it bounds (one for a seam or an open edge)
  std::vector<std::array<int, 2>> edges;    // vertex pairs (indices into V), in Gmsh's order along the curve
};

/// A triangulated CAD model: every CAD surface meshed, nodes on shared curves shared.
struct CadMesh {
  Eigen::MatrixXd V;               // #V×3, the nodes the triangles use, in increasing Gmsh node tag
  Eigen::MatrixXi F;               // #F×3 as Gmsh orients each surface (not yet consistent across surfaces)
  std::vector<int> face_surface;   // #F: the CAD surface tag of each triangle
  std::vector<int> surfaces;       // every CAD surface tag, increasing
  std::vector<CadCurve> curves;    // every CAD curve with mesh edges, by increasing tag
  double triangle_size = 0;        // the size Gmsh was asked for (model units)
  Warnings warnings;               // curves bounding no surface, which were left out
};

/// True when `path` names a CAD model by its extension: .step .stp .iges .igs .brep .geo.
bool is_cad_path(const std::string& path);

/// The triangle edge length for a CAD model of surface `area` (the size rule, docs/cli.md): the
/// quad edge (`size.quad_size`, else sqrt(area / quad_faces)) over kCadTrianglesPerQuadEdge,
/// but never coarser than the edge of kDefaultCadTriangles equilateral triangles, which is the
/// size when neither is given. Throws InputError when the size asks for more than
/// kMaxCadTriangles triangles, or `area` is not positive and finite.
double cad_triangle_size(double area, const CadMeshSize& size);

/// Opens the CAD model at `path` with Gmsh (OpenCASCADE for STEP, IGES and BRep; a .geo is a
/// Gmsh script, run as Gmsh runs it, so open only trusted ones) and triangulates every surface
/// (Frontal-Delaunay, cad_triangle_size, finer where curvature asks for it). Throws InputError
/// naming the file, and the entity when known, when the file is missing or not a readable CAD
/// model, has no surfaces, or a surface cannot be meshed; Gmsh is finalized either way.
CadMesh read_cad(const std::string& path, const CadMeshSize& size = {}, const ProgressSink& progress = {});

}  // namespace rq
