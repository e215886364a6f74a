// Planar domains (DESIGN.md §4): outer polygon with polygon or circle holes, triangulated by Gmsh.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/core/diagnostics.h"

namespace rq {

/// A hole: either a polygon (#P×2, any orientation) or a circle.
struct DomainHole {
  Eigen::MatrixXd polygon;               // empty for a circle
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0;
};

/// A parsed domain spec; exactly one of mesh_size > 0 or target_vertices > 0 is set.
struct DomainSpec {
  Eigen::MatrixXd outer;                 // #P×2
  std::vector<DomainHole> holes;
  double mesh_size = 0;
  int target_vertices = 0;
  ConeSpec cones;                        // positions are 2D points (z = 0)
};

/// Parses a domain spec from JSON text; throws InputError on unknown keys, bad shapes,
/// self-intersecting polygons, holes outside the outer boundary or overlapping holes.
DomainSpec parse_domain_spec(const std::string& json_text, const std::string& where);
/// Reads and parses a domain-spec file.
DomainSpec read_domain_spec(const std::string& path);

/// The triangulated domain (z = 0) and its cone spec with every position turned into the
/// index of the mesh vertex inserted there.
struct DomainMesh {
  Eigen::MatrixXd V;   // #V×3
  Eigen::MatrixXi F;   // #F×3, counter-clockwise
  ConeSpec cones;
};

/// Triangulates the domain with the Gmsh C++ API, inserting every cone position (and corner
/// position) as a mesh vertex.
DomainMesh triangulate_domain(const DomainSpec& spec, const ProgressSink& progress = {});

}  // namespace rq
