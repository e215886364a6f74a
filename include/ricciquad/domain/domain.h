// Planar domains (docs/design.md §2): outer polygon with polygon or circle holes, triangulated by Gmsh.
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

/// Vertex count aimed at when a domain spec gives neither mesh_size nor target_vertices.
constexpr int kDefaultDomainVertices = 10000;
/// Largest vertex count a domain spec may ask for, directly or through its mesh_size.
constexpr int kMaxDomainVertices = 5000000;

/// Parses a domain spec from JSON text; throws InputError on unknown keys, bad shapes,
/// self-intersecting polygons, holes outside the outer boundary or overlapping holes, cones
/// outside the domain, corner positions off the boundary. Keys: outer{polygon}, holes[{polygon} |
/// {circle{center, radius}}], mesh_size | target_vertices (default kDefaultDomainVertices),
/// cones, corners (as in a cone spec; positions only, 2D or z = 0).
DomainSpec parse_domain_spec(const std::string& json_text, const std::string& where);
/// Reads and parses a domain-spec file.
DomainSpec read_domain_spec(const std::string& path);
/// The geometric checks of parse_domain_spec for a spec built in code (triangulate_domain runs
/// them too): valid polygons and circles, no polygon point within domain_tolerance() of an edge
/// it is not on, holes strictly inside and disjoint (clear of each other and of the outer
/// boundary by more than domain_tolerance()), cones strictly inside, corners on the boundary,
/// exactly one size setting within kMaxDomainVertices.
/// Throws InputError prefixed by `where`.
void check_domain_spec(const DomainSpec& spec, const std::string& where);
/// Distance under which a point counts as on the boundary (or two points as one): 1e-6 times
/// the outer polygon's bounding-box diagonal.
double domain_tolerance(const DomainSpec& spec);

/// Area of the domain: the outer polygon minus its holes.
double domain_area(const DomainSpec& spec);
/// Total length of the boundary loops (outer polygon and holes).
double domain_boundary_length(const DomainSpec& spec);
/// Vertex count of an equilateral triangulation with edge length h, by Euler's formula with
/// boundary: V ≈ 2A/(√3·h²) + L/(2h) + χ (F ≈ 4A/(√3·h²), L/h boundary edges, χ = 1 − #holes).
double expected_vertices(const DomainSpec& spec, double h);
/// The edge length h whose expected_vertices() is n (positive root of the quadratic in 1/h).
double mesh_size_for_vertices(const DomainSpec& spec, int n);

/// The triangulated domain (z = 0) and its cone spec with every position turned into the
/// index of the mesh vertex inserted there.
struct DomainMesh {
  Eigen::MatrixXd V;   // #V×3
  Eigen::MatrixXi F;   // #F×3, counter-clockwise
  ConeSpec cones;
};

/// Triangulates the domain with the Gmsh C++ API (Frontal-Delaunay, uniform size), inserting
/// every cone position as an embedded point and every corner position as a boundary point, so
/// each becomes exactly a mesh vertex; circle holes are Gmsh circle arcs (boundary vertices lie on
/// the circle). With target_vertices the size comes from mesh_size_for_vertices() and is
/// corrected once when the count is off by more than 5%. Gmsh keeps global state and is not
/// thread-safe: calls are serialized by a mutex, and nothing else in the process may use Gmsh
/// concurrently. Throws InputError when Gmsh refuses the geometry, NumericalError when it
/// produces no or degenerate triangles.
DomainMesh triangulate_domain(const DomainSpec& spec, const ProgressSink& progress = {});

}  // namespace rq
