// Triangulations that are valid but ugly, as CAD exports and scans are (docs/design.md §13): needle
// fans, high-valence poles, long CAD-like strips and random non-Delaunay flips of good meshes. The
// robustness tests and bench/bad_triangulation_sweep run the pipeline on them.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "ricciquad/mesh/generators.h"

namespace rq::test {

/// The unit square with n vertices on its bottom side, 2 on its top side and none inside: the
/// middle triangles form a fan of needles from the top corners (aspect ratio about n). A disk.
TriangleArrays needle_fan_square(int n);

/// The unit sphere as a longitude–latitude grid of `segments` × `rings` (CAD's tessellation of a
/// sphere): each pole has valence `segments`, its triangles are needles when segments ≫ rings.
TriangleArrays uv_sphere(int segments, int rings);

/// A closed cylinder tessellated the way CAD exports it: each side facet a rectangle of height
/// `height` split into two long triangles, each cap polygon a fan from one rim vertex (needles
/// of valence `segments` − 1 at that vertex). Genus 0 with two sharp rims.
TriangleArrays cad_cylinder(int segments, double radius, double height);

/// `mesh` with random edge flips: edges are visited in random order and flipped when the new
/// edge's two opposite angles sum above π (the flip makes it non-Delaunay), both new triangles keep the
/// orientation of the pair (normals within 45° of theirs) and are not slivers (twice their area
/// at least 1e-4 of the quad's squared diagonals), the pair's dihedral is below 20° (the
/// shape barely changes), the new edge is not already an edge and both old endpoints keep
/// valence ≥ 4. At most `fraction` of the edges are flipped. Returns the mesh and the count.
TriangleArrays randomly_flipped(const TriangleArrays& mesh, double fraction, unsigned seed, int* flipped = nullptr);

/// Largest ratio of longest edge to the height on it over the triangles (1.15 for equilateral).
double max_aspect_ratio(const TriangleArrays& mesh);

/// Largest number of triangles at one vertex.
int max_valence(const TriangleArrays& mesh);

/// Edges of the mesh (inside a surface: with two triangles) whose two opposite angles sum
/// above π + 1e-9: not intrinsically Delaunay.
int non_delaunay_edges(const TriangleArrays& mesh);

}  // namespace rq::test
