// Polylines of surface points cut into straight pieces inside single faces, measured in a
// per-corner uv map (docs/design.md §8): skeleton arcs are such polylines.
#pragma once
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "ricciquad/layout/layout.h"
#include "ricciquad/mesh/mesh.h"
#include "ricciquad/trace/surface_point.h"

namespace rq {

/// Barycentric coordinates of `point` in face f (ordered as f's corners 0, 1, 2), or nothing
/// when the point does not lie on the closed face.
std::optional<Eigen::Vector3d> bary_in_face(const Mesh& mesh, const SurfacePoint& point, int f);

/// A face whose closure holds both points (searched around the vertices carrying p), or −1.
int common_face(const Mesh& mesh, const SurfacePoint& p, const SurfacePoint& q);

/// The uv of barycentric coordinates `bary` in face f's chart.
Eigen::Vector2d chart_uv(const CornerData<Eigen::Vector2d>& uv, int f, const Eigen::Vector3d& bary);

/// One straight piece of an arc's polyline, inside face `face`.
struct ArcPiece {
  int face = -1;
  Eigen::Vector3d from, to;   // barycentric coordinates in `face`
  double length = 0;          // uv length (the same in every chart: transitions are rigid)
};

/// The pieces of a polyline of surface points; throws NumericalError naming `arc` when two
/// consecutive points share no face.
std::vector<ArcPiece> arc_pieces(const Mesh& mesh, const CornerData<Eigen::Vector2d>& uv,
                                 const std::vector<SurfacePoint>& points, int arc);

}  // namespace rq
