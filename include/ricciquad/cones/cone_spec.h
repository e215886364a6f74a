// Cone spec (docs/design.md §4): the user's singularities, resolved to per-vertex target angles.
#pragma once
#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ricciquad/mesh/mesh.h"

namespace rq {

/// One cone as the user wrote it: a vertex index or a position, and a valence k ≥ 1.
struct ConeEntry {
  std::optional<int> vertex;
  std::optional<Eigen::Vector3d> position;
  int valence = 4;
};

/// The parsed spec: interior cones and the boundary-corner rule, or the request to place the
/// cones automatically (auto_cones.h).
struct ConeSpec {
  enum class Corners { Auto, None, List };
  std::vector<ConeEntry> cones;
  Corners corners = Corners::Auto;
  std::vector<ConeEntry> corner_list;   // when corners == List
  bool automatic = false;               // no cones given: the pipeline chooses them (then the rest is empty)
  /// "features": edges (vertex pairs, consecutive vertices of the listed polylines) the quads must
  /// follow, in addition to the sharp edges the pipeline detects (feature_edges.h).
  std::vector<std::pair<int, int>> features;
  std::string source;                   // where it came from: a file path, "domain", "none" or "auto"
};

/// Parses a cone spec from JSON text; `where` names the source in error messages. Throws
/// InputError on unknown keys, a valence < 1, an entry with neither or both of vertex/position.
ConeSpec parse_cone_spec(const std::string& json_text, const std::string& where);
/// Reads and parses a cone-spec file.
ConeSpec read_cone_spec(const std::string& path);
/// The spec as JSON text parse_cone_spec reads back: each entry with its "vertex" or, when it
/// has none, its "position"; corners "auto", "none" or the list.
std::string cone_spec_json(const ConeSpec& spec);

/// One singular vertex after resolution (interior cone or boundary corner).
struct Cone {
  int vertex = -1;
  int valence = 4;
  bool boundary = false;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

/// The valence of one sector of a vertex on a feature curve (feature_edges.h): the sector's
/// corners sum to valence·π/2 in the seamless map, so the curve turns there by a multiple of π/2.
struct SectorValence {
  int vertex = -1;
  int after = -1;    // Sector::after: the far end of the edge on the sector's clockwise side
  int valence = 2;   // ≥ 1
};

/// Every prescribed singular vertex and the target angle sum valence·π/2 at every vertex
/// (2π inside and π on the boundary where nothing is prescribed).
struct ConeSet {
  std::vector<Cone> cones;            // sorted by vertex
  VertexData<int> valence;            // 4 inside, 2 on the boundary unless prescribed
  VertexData<double> target_angle;    // valence·π/2
  /// At every vertex on a feature curve, one entry per sector (feature_sectors order), whose
  /// valences sum to the vertex's; sorted by vertex. Empty without features.
  std::vector<SectorValence> sectors;
};

/// Boundary corners read off the geometry ("corners": "auto"): a boundary vertex whose interior
/// angle θ (sum of its corner angles) lies within π/8 of k·π/2 for an integer k ≥ 1, k ≠ 2, is a
/// corner of valence k. Angles farther than π/8 from every multiple count as straight, so a coarse
/// polygonal circle (e.g. 120° at a hexagon's vertices) gets no corners; list such vertices in
/// `corners` to decide. V is #V×3. Sorted by vertex.
std::vector<Cone> auto_corners(const Mesh& mesh, const Eigen::MatrixXd& V);

/// Boundary vertices whose interior angle in V (#V×3) differs from their target valence·π/2 by
/// more than π/8: where the flat metric straightens (or bends) the input's boundary, so a quad
/// vertex must sit there to keep the shape (e.g. the corners of a rectangle with "corners":
/// "none", Chen et al. 2017 §5.1). Sorted.
std::vector<int> boundary_features(const Mesh& mesh, const Eigen::MatrixXd& V, const VertexData<int>& valence);

/// Snaps positions to the nearest vertex, applies the corner rule ("auto": boundary vertices
/// whose angle rounds to k·π/2 with k ≠ 2) and checks: vertex index in range, position not far
/// from the surface, no two cones on one vertex, no interior cone on a boundary vertex,
/// corners only on boundary vertices. Throws InputError naming the cone and the fix.
/// A position snaps when the nearest vertex is within max(1% of the bounding-box diagonal, the
/// mean edge length): a point on the surface is always about an edge length from some vertex.
/// With feature curves (`feature`, per edge; empty for none) every vertex on them gets sector
/// valences (sector_valences.h): rounded sector angles, moved to the vertex's valence where a cone
/// or corner is prescribed; elsewhere the vertex's valence is their sum, and it becomes a cone or
/// corner when that is not regular (a box corner: three sectors of 90°, valence 3). The "auto"
/// corner rule skips vertices on features.
ConeSet resolve_cones(const ConeSpec& spec, const Mesh& mesh, const Eigen::MatrixXd& V,
                      const EdgeData<char>& feature = {});

/// Gauss–Bonnet totals in units of π/2: Σ(4−k) inside + Σ(2−k) on the boundary vs 4χ.
struct GaussBonnet {
  int prescribed = 0;
  int required = 0;
  bool ok() const { return prescribed == required; }
};

/// Gauss–Bonnet totals of a resolved cone set on `mesh`.
GaussBonnet gauss_bonnet(const Mesh& mesh, const ConeSet& cones);

/// Throws InputError when Gauss–Bonnet fails, stating both totals in units of π/2 and a fix
/// (e.g. "add cones whose valences sum to 4 more").
void require_gauss_bonnet(const Mesh& mesh, const ConeSet& cones);

}  // namespace rq
