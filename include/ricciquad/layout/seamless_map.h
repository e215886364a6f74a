// The seamless map as one typed hand-off from flatten to the skeleton tracer and the extractor
// (docs/design.md §7, §8): the triangulation, its cut, the layout and every chart transition.
#pragma once
#include "ricciquad/cut/cut_graph.h"
#include "ricciquad/layout/layout.h"
#include "ricciquad/mesh/mesh.h"

namespace rq {

/// A seamless map: per-corner uv of `mesh` cut along `cut`, whose charts meet across every cut
/// edge by a rotation of k·π/2 plus a translation.
struct SeamlessMap {
  Mesh mesh;
  CutGraph cut;
  Layout layout;
  /// Per halfedge h, the k in {0, 1, 2, 3} of the rotation by k·π/2 taking directions in the
  /// chart of face(h) to the chart of face(twin(h)); 0 across edges that are not cut and on
  /// boundary halfedges. quarter_turns[twin(h)] = (4 − quarter_turns[h]) mod 4.
  HalfedgeData<int> quarter_turns;
  /// Per edge of `mesh`, 1 on a feature curve (feature_edges.h): an iso-line of the map that
  /// the skeleton must contain. Empty when the input has no features.
  EdgeData<char> feature;
};

/// Largest distance (radians) of a cut segment's rotation to k·π/2 that seamless_map accepts.
constexpr double kSeamlessRotationTolerance = 1e-6;

/// The seamless map of `layout`, whose transitions are those `holonomy` measured on it: every
/// halfedge of a cut segment gets the segment's quarter turns (its side) or their inverse (the
/// other side). The transitions are fixed here once; the later stages read them. Throws
/// InputError when the layout, cut or holonomy do not fit the mesh, NumericalError when a cut
/// segment's rotation is more than kSeamlessRotationTolerance from a multiple of π/2 (the map is
/// not seamless).
SeamlessMap seamless_map(Mesh mesh, CutGraph cut, Layout layout, const Holonomy& holonomy);

/// seamless_map with the holonomy measured on `layout` here, segments split at `singular`
/// (cones and corners, as for holonomy()).
SeamlessMap seamless_map(Mesh mesh, CutGraph cut, Layout layout, const VertexData<char>& singular);

}  // namespace rq
