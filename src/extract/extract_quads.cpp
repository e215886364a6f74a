// Conforming quad mesh from the integer patch grids.
#include "ricciquad/extract/extract_quads.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/extract/arc_samples.h"
#include "ricciquad/extract/grid_embedding.h"
#include "ricciquad/extract/patch_chart.h"
#include "ricciquad/mesh/disjoint_sets.h"
#include "ricciquad/quantize/patch_sides.h"

namespace rq {
namespace {

/// Quad vertices created so far, with the shared ones (nodes, arc points) indexed once, and how
/// strongly each keeps its place when glued to another (glue_vertices).
struct VertexPool {
  const Eigen::MatrixXd& V;
  std::vector<Eigen::Vector3d> positions;
  std::vector<SurfacePoint> points;
  std::vector<int> rank;
  int add(const SurfacePoint& p, int keep_rank = 1) {
    positions.push_back(surface_position(p, V));
    points.push_back(p);
    rank.push_back(keep_rank);
    return static_cast<int>(positions.size()) - 1;
  }
};

/// Glue rank of a singular quad vertex: two of them may never become one.
constexpr int kSingularRank = 2;

/// Quad-vertex ids and patch-frame positions (along the side, from its start) of one side.
struct SideGrid {
  std::vector<int> ids;
  std::vector<double> along;
};

/// How strongly a node keeps its place when glued to another: a cone or corner over any other
/// point, a boundary feature last.
int node_rank(NodeKind kind) {
  if (kind == NodeKind::Cone || kind == NodeKind::Corner) return kSingularRank;
  return kind == NodeKind::Feature ? 0 : 1;
}

/// One quad vertex per node (the cones' and corners' appended to `singular`); the two ends of
/// every arc with 0 segments are added to `glued` (Quantization::may_be_zero: a boundary feature
/// and its neighbour, or the short sides of a collapsed thin patch). A zero count elsewhere is a
/// broken quantization contract (std::logic_error).
std::vector<int> node_vertices(const Skeleton& skeleton, const Quantization& quantization, VertexPool& pool,
                               std::vector<int>& singular, std::vector<std::pair<int, int>>& glued) {
  std::vector<int> id;
  for (const SkeletonNode& node : skeleton.nodes) {
    id.push_back(pool.add(node.point, node_rank(node.kind)));
    if (node_rank(node.kind) == kSingularRank) singular.push_back(id.back());
  }
  for (int a = 0; a < static_cast<int>(skeleton.arcs.size()); ++a) {
    const int n = quantization.segments[static_cast<std::size_t>(a)];
    if (n > 0) continue;
    if (n < 0 || quantization.may_be_zero.size() != skeleton.arcs.size() || !quantization.may_be_zero[static_cast<std::size_t>(a)])
      throw std::logic_error("internal error: extract: skeleton arc " + std::to_string(a) + " has " +
                             std::to_string(n) +
                             " segments; only boundary arcs at a boundary feature and the short sides of a thin "
                             "patch may have none (quantize_skeleton)");
    const SkeletonArc& arc = skeleton.arcs[static_cast<std::size_t>(a)];
    glued.emplace_back(id[static_cast<std::size_t>(arc.from)], id[static_cast<std::size_t>(arc.to)]);
  }
  return id;
}

/// Merges the glued pairs of quad vertices into one each, kept at the vertex of highest rank,
/// compacts the pool, renumbers `singular` and returns the new index of every old vertex.
/// Throws NumericalError when two singular vertices would become one.
std::vector<int> glue_vertices(VertexPool& pool, const std::vector<std::pair<int, int>>& glued, std::vector<int>& singular) {
  const int n = static_cast<int>(pool.positions.size());
  DisjointSets sets(n);
  for (const auto& [x, y] : glued) sets.unite(x, y);
  std::vector<int> keep(static_cast<std::size_t>(n), -1);   // per root: the vertex kept
  for (int v = 0; v < n; ++v) {
    int& k = keep[static_cast<std::size_t>(sets.find(v))];
    const int rank = pool.rank[static_cast<std::size_t>(v)];
    if (k >= 0 && rank == kSingularRank && pool.rank[static_cast<std::size_t>(k)] == kSingularRank)
      throw NumericalError("extract: vanished skeleton arcs or a collapsed thin patch would join two cones or corners "
                           "into one quad vertex; use a smaller --size or more --faces");
    if (k < 0 || rank > pool.rank[static_cast<std::size_t>(k)]) k = v;
  }
  std::vector<int> index(static_cast<std::size_t>(n), -1), new_of_kept(static_cast<std::size_t>(n), -1);
  VertexPool kept{pool.V, {}, {}, {}};
  for (int v = 0; v < n; ++v) {
    const std::size_t k = static_cast<std::size_t>(keep[static_cast<std::size_t>(sets.find(v))]);
    if (new_of_kept[k] < 0) {
      new_of_kept[k] = static_cast<int>(kept.positions.size());
      kept.positions.push_back(pool.positions[k]);
      kept.points.push_back(pool.points[k]);
      kept.rank.push_back(pool.rank[k]);
    }
    index[static_cast<std::size_t>(v)] = new_of_kept[k];
  }
  pool.positions = std::move(kept.positions);
  pool.points = std::move(kept.points);
  pool.rank = std::move(kept.rank);
  for (int& v : singular) v = index[static_cast<std::size_t>(v)];
  return index;
}

/// The axis direction (±u or ±v) nearest to d.
Eigen::Vector2d snapped_to_axis(const Eigen::Vector2d& d) {
  if (std::abs(d.x()) >= std::abs(d.y())) return Eigen::Vector2d(d.x() >= 0 ? 1 : -1, 0);
  return Eigen::Vector2d(0, d.y() >= 0 ? 1 : -1);
}

/// The frame of a patch: origin at the start of side 0, x along side 0's first arc, seeded in
/// the face of that arc's longest piece that crosses a face's interior (away from the arc's
/// ends, where a node merged by merge_near_nodes sits off the arc's line, and off mesh edges,
/// whose face may lie on the other side).
PatchFrame patch_frame(const Mesh& mesh, const CornerData<Eigen::Vector2d>& uv, const Skeleton& skeleton,
                       const PatchSides& sides, int patch) {
  const SideDart first = sides[0].front();
  std::vector<SurfacePoint> points = skeleton.arcs[static_cast<std::size_t>(first.arc)].points;
  if (!first.forward) std::reverse(points.begin(), points.end());
  const std::vector<ArcPiece> pieces = arc_pieces(mesh, uv, points, first.arc);
  int best = -1;
  bool best_inside = false;
  double before = 0, best_before = 0;   // uv length of the arc before each piece
  for (int i = 0; i < static_cast<int>(pieces.size()); ++i) {
    const ArcPiece& piece = pieces[static_cast<std::size_t>(i)];
    const bool inside = ((piece.from + piece.to) / 2).minCoeff() > 0;
    if (piece.length > 0 && (best < 0 || (inside && !best_inside) ||
                             (inside == best_inside && piece.length > pieces[static_cast<std::size_t>(best)].length)))
      best = i, best_inside = inside, best_before = before;
    before += piece.length;
  }
  if (best < 0) throw NumericalError("extract: the first arc of patch " + std::to_string(patch) + " has zero uv length");
  const ArcPiece& piece = pieces[static_cast<std::size_t>(best)];
  PatchFrame frame;
  frame.seed_face = piece.face;
  const Eigen::Vector2d from = chart_uv(uv, piece.face, piece.from), to = chart_uv(uv, piece.face, piece.to);
  // Separatrices run along the axes of every chart: the direction is snapped to its axis.
  frame.x_axis = snapped_to_axis(to - from);
  frame.origin = from - frame.x_axis * best_before;   // side 0 starts best_before back along the line
  frame.width = (side_uv_length(skeleton, sides[0]) + side_uv_length(skeleton, sides[2])) / 2;
  frame.height = (side_uv_length(skeleton, sides[1]) + side_uv_length(skeleton, sides[3])) / 2;
  return frame;
}

}  // namespace

QuadMesh extract_quads(const SeamlessMap& map, const Eigen::MatrixXd& V, const Skeleton& skeleton,
                       const Quantization& quantization) {
  const Mesh& mesh = map.mesh;
  const CornerData<Eigen::Vector2d>& uv = map.layout.uv;
  if (quantization.segments.size() != skeleton.arcs.size())
    throw std::logic_error("internal error: extract: the quantization has " + std::to_string(quantization.segments.size()) +
                           " arc lengths for " + std::to_string(skeleton.arcs.size()) + " skeleton arcs");
  if (uv.size() != static_cast<std::size_t>(mesh.nCorners()) || V.rows() != mesh.nVertices() || V.cols() != 3)
    throw std::logic_error("internal error: extract: the seamless map or the positions do not fit the mesh");
  if (skeleton.patches.empty())
    throw InputError("extract: the skeleton has no patches (a closed surface without cones has no separatrices); "
                     "prescribe cones so the surface splits into rectangles");
  VertexPool pool{V, {}, {}, {}};
  QuadMesh out;
  std::vector<std::pair<int, int>> glued;   // quad vertices that are one: vanished arcs, collapsed patches
  const std::vector<int> node_id = node_vertices(skeleton, quantization, pool, out.singular_vertices, glued);
  std::vector<std::vector<int>> arc_ids(skeleton.arcs.size());   // from node .. to node
  for (int a = 0; a < static_cast<int>(skeleton.arcs.size()); ++a) {
    const int n = quantization.segments[static_cast<std::size_t>(a)];
    std::vector<int>& ids = arc_ids[static_cast<std::size_t>(a)];
    ids.push_back(node_id[static_cast<std::size_t>(skeleton.arcs[static_cast<std::size_t>(a)].from)]);
    if (n > 0) {
      const std::vector<SurfacePoint> samples = arc_subdivision(mesh, uv, skeleton, a, n);
      for (int k = 1; k < n; ++k) ids.push_back(pool.add(samples[static_cast<std::size_t>(k)]));
    }
    ids.push_back(node_id[static_cast<std::size_t>(skeleton.arcs[static_cast<std::size_t>(a)].to)]);
  }

  VertexData<char> cone(static_cast<std::size_t>(mesh.nVertices()), 0);   // the walk never turns around these
  for (const SkeletonNode& n : skeleton.nodes)
    if (n.kind == NodeKind::Cone && n.point.vertex >= 0) cone[n.point.vertex] = 1;
  std::vector<Eigen::Vector4i> quads;
  for (int p = 0; p < static_cast<int>(skeleton.patches.size()); ++p) {
    const PatchSides sides = patch_sides(skeleton.patches[static_cast<std::size_t>(p)], p);
    const PatchFrame frame = patch_frame(mesh, uv, skeleton, sides, p);
    std::array<SideGrid, 4> grid;
    for (int s = 0; s < 4; ++s) {
      const double side_length = side_uv_length(skeleton, sides[static_cast<std::size_t>(s)]);
      const double scale = (s % 2 == 0 ? frame.width : frame.height) / side_length;
      SideGrid& g = grid[static_cast<std::size_t>(s)];
      double offset = 0;
      for (const SideDart& d : sides[static_cast<std::size_t>(s)]) {
        std::vector<int> ids = arc_ids[static_cast<std::size_t>(d.arc)];
        if (!d.forward) std::reverse(ids.begin(), ids.end());
        const double length = skeleton.arcs[static_cast<std::size_t>(d.arc)].uv_length * scale;
        const int n = quantization.segments[static_cast<std::size_t>(d.arc)];
        // A vanished arc adds no grid point: its two ends are one quad vertex.
        for (int k = g.ids.empty() ? 0 : 1; k <= n; ++k) {
          g.ids.push_back(ids[static_cast<std::size_t>(k)]);
          g.along.push_back(g.ids.size() == 1 ? 0.0 : offset + length * k / n);
        }
        offset += length;
      }
      // When the side's last arc vanished, its last point is glued to the corner: it stands there.
      g.along.back() = s % 2 == 0 ? frame.width : frame.height;
    }
    const int a = static_cast<int>(grid[0].ids.size()) - 1, b = static_cast<int>(grid[1].ids.size()) - 1;
    if (static_cast<int>(grid[2].ids.size()) - 1 != a || static_cast<int>(grid[3].ids.size()) - 1 != b)
      throw std::logic_error("internal error: extract: opposite sides of patch " + std::to_string(p) +
                             " have different integer lengths; quantize the skeleton with quantize_skeleton()");
    if (a == 0 || b == 0) {   // a collapsed thin patch (collapsible_arcs): its long sides are one line
      if (a == 0 && b == 0)
        throw NumericalError("extract: patch " + std::to_string(p) + " collapsed to a point; use a smaller --size");
      const std::size_t s = a == 0 ? 1 : 0;
      const std::vector<int>& side = grid[s].ids;
      const std::vector<int>& opposite = grid[s + 2].ids;
      for (std::size_t k = 0; k < side.size(); ++k) glued.emplace_back(side[k], opposite[side.size() - 1 - k]);
      continue;
    }
    // Border positions in the frame: x of the bottom/top points, y of the right/left points;
    // sides 2 and 3 run backwards.
    GridBorder border{frame.width, frame.height, {}, {}, {}, {}};
    for (int i = 0; i <= a; ++i) {
      border.bottom_x.push_back(grid[0].along[static_cast<std::size_t>(i)]);
      border.top_x.push_back(frame.width - grid[2].along[static_cast<std::size_t>(a - i)]);
    }
    for (int j = 0; j <= b; ++j) {
      border.right_y.push_back(grid[1].along[static_cast<std::size_t>(j)]);
      border.left_y.push_back(frame.height - grid[3].along[static_cast<std::size_t>(b - j)]);
    }
    std::vector<int> id(static_cast<std::size_t>((a + 1) * (b + 1)), -1);
    auto at = [&](int i, int j) -> int& { return id[static_cast<std::size_t>(j * (a + 1) + i)]; };
    for (int i = 0; i <= a; ++i) at(i, 0) = grid[0].ids[static_cast<std::size_t>(i)], at(i, b) = grid[2].ids[static_cast<std::size_t>(a - i)];
    for (int j = 0; j <= b; ++j) at(a, j) = grid[1].ids[static_cast<std::size_t>(j)], at(0, j) = grid[3].ids[static_cast<std::size_t>(b - j)];
    if (a > 1 && b > 1) {
      const Eigen::MatrixX2d position = embed_grid(border);
      const PatchChart chart = develop_patch(mesh, uv, frame, 1e-9 * std::min(frame.width, frame.height), cone);
      for (int j = 1; j < b; ++j)
        for (int i = 1; i < a; ++i) {
          const Eigen::Vector2d q = position.row(j * (a + 1) + i).transpose();
          // Between the grid points on its left and below (border points at i = 1, j = 1): on
          // the sheet the patch continues on.
          const Eigen::Vector3d near = (pool.positions[static_cast<std::size_t>(at(i - 1, j))] +
                                        pool.positions[static_cast<std::size_t>(at(i, j - 1))]) / 2;
          const std::optional<SurfacePoint> point = locate_in_patch(mesh, chart, frame, q, V, near);
          if (!point)
            throw NumericalError("extract: grid point (" + std::to_string(i) + ", " + std::to_string(j) + ") of patch " +
                                 std::to_string(p) + " lies in no developed face");
          at(i, j) = pool.add(*point);
        }
    }
    for (int j = 0; j < b; ++j)
      for (int i = 0; i < a; ++i) quads.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
    out.grids.push_back({p, a, b, std::move(id)});
  }
  for (int a = 0; a < static_cast<int>(skeleton.arcs.size()); ++a)
    if (skeleton.arcs[static_cast<std::size_t>(a)].kind == ArcKind::Feature)
      out.feature_vertices.insert(out.feature_vertices.end(), arc_ids[static_cast<std::size_t>(a)].begin(),
                                  arc_ids[static_cast<std::size_t>(a)].end());
  const std::vector<int> index = glue_vertices(pool, glued, out.singular_vertices);
  for (int& v : out.feature_vertices) v = index[static_cast<std::size_t>(v)];
  std::sort(out.feature_vertices.begin(), out.feature_vertices.end());
  out.feature_vertices.erase(std::unique(out.feature_vertices.begin(), out.feature_vertices.end()),
                             out.feature_vertices.end());
  out.V.resize(static_cast<Eigen::Index>(pool.positions.size()), 3);
  for (std::size_t v = 0; v < pool.positions.size(); ++v) out.V.row(static_cast<Eigen::Index>(v)) = pool.positions[v].transpose();
  out.points = std::move(pool.points);
  out.Q.resize(static_cast<Eigen::Index>(quads.size()), 4);
  for (std::size_t q = 0; q < quads.size(); ++q)
    for (int k = 0; k < 4; ++k) out.Q(static_cast<Eigen::Index>(q), k) = index[static_cast<std::size_t>(quads[q][k])];
  for (PatchGrid& g : out.grids)
    for (int& v : g.vertex) v = index[static_cast<std::size_t>(v)];
  return out;
}

}  // namespace rq
