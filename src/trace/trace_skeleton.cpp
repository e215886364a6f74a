// trace_skeleton: prongs from every singular vertex and feature node, motorcycle graph, arcs and patches.
#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/disjoint_sets.h"
#include "ricciquad/trace/feature_fan.h"
#include "ricciquad/trace/merge_near_nodes.h"
#include "ricciquad/trace/motorcycle_graph.h"
#include "ricciquad/trace/prong_starts.h"
#include "ricciquad/trace/skeleton.h"
#include "ricciquad/trace/skeleton_graph.h"
#include "ricciquad/trace/skeleton_patches.h"

namespace rq {
namespace {

void require_sizes(const Mesh& mesh, const Layout& uv, const CutGraph& cut, const VertexData<int>& valence) {
  if (static_cast<int>(uv.uv.size()) != mesh.nCorners())
    throw InputError("trace: the seamless map has " + std::to_string(uv.uv.size()) + " corner uvs but the mesh has " +
                     std::to_string(mesh.nCorners()) + " corners; pass the layout of this mesh");
  for (int c = 0; c < mesh.nCorners(); ++c)
    if (!uv.uv[c].allFinite())
      throw InputError("trace: the seamless map has a non-finite uv at corner " + std::to_string(c) + " (face " +
                       std::to_string(c / 3) + "); pass a complete layout");
  require_cut_matches(mesh, cut);
  if (static_cast<int>(valence.size()) != mesh.nVertices())
    throw InputError("trace: the valence array has " + std::to_string(valence.size()) + " entries but the mesh has " +
                     std::to_string(mesh.nVertices()) + " vertices; pass ConeSet::valence of this mesh");
  for (int v = 0; v < mesh.nVertices(); ++v)
    if (valence[v] < 1)
      throw InputError("trace: vertex " + std::to_string(v) + " has valence " + std::to_string(valence[v]) +
                       "; valences must be at least 1");
}

}  // namespace

std::string node_kind_name(NodeKind kind) {
  switch (kind) {
    case NodeKind::Cone: return "cone";
    case NodeKind::Corner: return "corner";
    case NodeKind::TJunction: return "t_junction";
    case NodeKind::Crossing: return "crossing";
    case NodeKind::BoundaryHit: return "boundary_hit";
    case NodeKind::LoopPoint: return "loop_point";
    case NodeKind::Feature: return "feature";
    case NodeKind::Seed: return "seed";
    case NodeKind::FeatureCorner: return "feature_corner";
    case NodeKind::FeatureHit: return "feature_hit";
    case NodeKind::FeatureLoopPoint: return "feature_loop_point";
  }
  return "unknown";
}

namespace {

/// Classifies the nodes, counts them, finds the patches and checks that they are rectangles
/// and that the graph has the surface's Euler characteristic.
void finish_skeleton(const Mesh& mesh, Skeleton& skeleton) {
  for (SkeletonNode& node : skeleton.nodes)
    if (node.kind == NodeKind::TJunction && node.degree >= 4) node.kind = NodeKind::Crossing;
  for (const SkeletonNode& node : skeleton.nodes) skeleton.t_junctions += node.kind == NodeKind::TJunction;
  for (const SkeletonNode& node : skeleton.nodes) skeleton.seeds += node.kind == NodeKind::Seed;
  for (const SkeletonArc& arc : skeleton.arcs) skeleton.critical_arcs += arc.kind == ArcKind::Critical;
  skeleton_patches(skeleton);

  const int euler = mesh.nVertices() - mesh.nEdges() + mesh.nFaces();
  const int graph_euler = static_cast<int>(skeleton.nodes.size()) - static_cast<int>(skeleton.arcs.size()) +
                          static_cast<int>(skeleton.patches.size());
  skeleton.all_rectangles = !skeleton.patches.empty() && graph_euler == euler;
  if (skeleton.nodes.empty())
    skeleton.warnings.add("trace: the surface has no cone, no corner and no boundary, so the skeleton is empty; "
                          "prescribe cones to get a quad layout");
  if (graph_euler != euler)
    skeleton.warnings.add("trace: the skeleton has nodes − arcs + patches = " + std::to_string(graph_euler) +
                          " but the surface has Euler characteristic " + std::to_string(euler) +
                          ": some patch is not a disk");
  for (std::size_t i = 0; i < skeleton.patches.size(); ++i)
    if (!skeleton.patches[i].rectangle) {
      skeleton.all_rectangles = false;
      skeleton.warnings.add("trace: skeleton patch " + std::to_string(i) + " has " +
                            std::to_string(skeleton.patches[i].corners) + " corners and " +
                            std::to_string(skeleton.patches[i].arcs.size()) + " sides; it is not a rectangle");
    }
}

/// Traces the prongs of `in` and builds the skeleton's nodes, arcs and patches: with the near
/// nodes merged (merge_near_nodes) when that gives rectangles; a merge can pinch a patch that is
/// thinner than the merge distance, so then with the largest smaller merge distance that gives
/// rectangles (each just above a shorter arc's length, so the round-off-length arcs of critical
/// trajectories, whose patches the extraction cannot stretch, are still contracted), then as
/// traced exactly, else merged.
Skeleton trace_once(const TraceInput& in, const Layout& seamless_uv, const TraceOptions& options) {
  const Mesh& mesh = in.mesh;
  const std::vector<ProngStart> starts = prong_starts(in);
  const long budget = options.max_face_crossings > 0
                          ? options.max_face_crossings
                          : (8L * mesh.nFaces() + 4096) * static_cast<long>(std::max<std::size_t>(starts.size(), 1));
  const MotorcycleGraph graph = motorcycle_graph(in, starts, budget);

  Skeleton exact;
  exact.prongs = static_cast<int>(starts.size());
  skeleton_graph(in, graph, options.boundary_features, exact);
  if (options.merge_fraction <= 0) {
    finish_skeleton(mesh, exact);
    return exact;
  }
  // Merge distances to try, largest first: the full one, then just above each shorter arc's
  // length (thresholds between two consecutive lengths merge the same arcs).
  const double distance = options.merge_fraction * median_uv_edge_length(mesh, seamless_uv.uv);
  std::vector<double> distances{distance};
  for (const SkeletonArc& arc : exact.arcs)
    if (arc.uv_length < distance) distances.push_back(arc.uv_length * (1 + 1e-9) + 1e-300);
  std::sort(distances.begin() + 1, distances.end(), std::greater<double>());
  distances.erase(std::unique(distances.begin(), distances.end()), distances.end());
  std::optional<Skeleton> first_merged;
  for (const double d : distances) {
    Skeleton merged = exact;
    const NodeMerges merges = merge_near_nodes(merged, d, mesh, seamless_uv.uv);
    merged.merged_nodes = merges.contracted_arcs;
    merged.duplicate_arcs = merges.duplicate_arcs + merges.shortened_arcs;
    finish_skeleton(mesh, merged);
    if (merged.all_rectangles || merges.contracted_arcs + merges.shortened_arcs + merges.duplicate_arcs == 0)
      return merged;
    if (!first_merged) first_merged = std::move(merged);
  }
  finish_skeleton(mesh, exact);
  return exact.all_rectangles ? exact : *first_merged;
}

/// Seeds for a skeleton that does not cut the surface into disks: a vertex node (a LoopPoint,
/// a Feature or a FeatureLoopPoint) of every boundary loop or closed feature curve that no
/// separatrix starts or ends on (a hole's rim as a feature: the cylinder between two rims), and
/// vertex 0 of a surface without any node at all (a torus without cones). Empty when there is
/// nothing to seed.
std::vector<char> seeds_for(const Mesh& mesh, const Skeleton& skeleton) {
  const int n = static_cast<int>(skeleton.nodes.size());
  DisjointSets loops(n);   // the nodes of one boundary loop are joined by its boundary arcs
  for (const SkeletonArc& arc : skeleton.arcs)
    if (arc.kind == ArcKind::Boundary || arc.kind == ArcKind::Feature) loops.unite(arc.from, arc.to);
  std::vector<char> reached(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    const NodeKind kind = skeleton.nodes[static_cast<std::size_t>(i)].kind;
    if (kind == NodeKind::Corner || kind == NodeKind::BoundaryHit || kind == NodeKind::Seed ||
        kind == NodeKind::Cone || kind == NodeKind::FeatureCorner || kind == NodeKind::FeatureHit)
      reached[static_cast<std::size_t>(loops.find(i))] = 1;
  }
  std::vector<char> seed(static_cast<std::size_t>(mesh.nVertices()), 0);
  bool any = false;
  for (int i = 0; i < n; ++i) {
    const SkeletonNode& node = skeleton.nodes[static_cast<std::size_t>(i)];
    const bool loop_vertex = (node.kind == NodeKind::LoopPoint || node.kind == NodeKind::Feature ||
                              node.kind == NodeKind::FeatureLoopPoint) &&
                             node.point.vertex >= 0;
    const std::size_t root = static_cast<std::size_t>(loops.find(i));
    if (!loop_vertex || reached[root]) continue;
    seed[static_cast<std::size_t>(node.point.vertex)] = 1;
    reached[root] = 1;
    any = true;
  }
  // A side of a closed feature curve no separatrix enters (the wall of a hole between its two
  // rims, hit only from outside): a seed at a vertex of the curve sends a prong into it.
  for (const SkeletonPatch& patch : skeleton.patches) {
    bool feature_cycle = patch.corners == 0 && !patch.arcs.empty(), on_feature = false;
    for (const int a : patch.arcs) {
      const ArcKind kind = skeleton.arcs[static_cast<std::size_t>(a)].kind;
      feature_cycle = feature_cycle && (kind == ArcKind::Feature || kind == ArcKind::Boundary);
      on_feature = on_feature || kind == ArcKind::Feature;
    }
    if (!feature_cycle || !on_feature) continue;
    for (const int a : patch.arcs) {
      const SkeletonArc& arc = skeleton.arcs[static_cast<std::size_t>(a)];
      const auto vertex = std::find_if(arc.points.begin(), arc.points.end(), [](const SurfacePoint& p) { return p.vertex >= 0; });
      if (arc.kind != ArcKind::Feature || vertex == arc.points.end()) continue;
      seed[static_cast<std::size_t>(vertex->vertex)] = 1;
      any = true;
      break;
    }
  }
  if (skeleton.nodes.empty() && mesh.nVertices() > 0) seed[0] = 1, any = true;
  return any ? seed : std::vector<char>{};
}

}  // namespace

Skeleton trace_skeleton(const SeamlessMap& map, const VertexData<int>& valence, const TraceOptions& options) {
  const Mesh& mesh = map.mesh;
  const Layout& seamless_uv = map.layout;
  require_sizes(mesh, seamless_uv, map.cut, valence);
  if (static_cast<int>(map.quarter_turns.size()) != mesh.nHalfedges())
    throw InputError("trace: the seamless map has " + std::to_string(map.quarter_turns.size()) +
                     " halfedge transitions but the mesh has " + std::to_string(mesh.nHalfedges()) +
                     " halfedges; build it with seamless_map()");
  TraceInput in{mesh, seamless_uv.uv, map.cut, map.quarter_turns, valence};
  set_features(in, map.feature);
  Skeleton skeleton = trace_once(in, seamless_uv, options);
  if (skeleton.all_rectangles) return skeleton;
  in.seed = seeds_for(mesh, skeleton);
  if (in.seed.empty()) return skeleton;
  set_features(in, map.feature);   // a seed on a feature is a feature node
  return trace_once(in, seamless_uv, options);
}

double median_uv_edge_length(const Mesh& mesh, const CornerData<Eigen::Vector2d>& uv) {
  std::vector<double> lengths;
  lengths.reserve(static_cast<std::size_t>(mesh.nCorners()));
  for (int h = 0; h < mesh.nCorners(); ++h) lengths.push_back((uv[mesh.next(Halfedge{h}).idx] - uv[h]).norm());
  if (lengths.empty()) return 0;
  auto middle = lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2);
  std::nth_element(lengths.begin(), middle, lengths.end());
  return *middle;
}

std::vector<Eigen::MatrixXd> skeleton_polylines(const Skeleton& skeleton, const Eigen::MatrixXd& V) {
  std::vector<Eigen::MatrixXd> lines;
  for (const SkeletonArc& arc : skeleton.arcs) {
    Eigen::MatrixXd P(static_cast<Eigen::Index>(arc.points.size()), 3);
    for (std::size_t i = 0; i < arc.points.size(); ++i)
      P.row(static_cast<Eigen::Index>(i)) = surface_position(arc.points[i], V).transpose();
    lines.push_back(P);
  }
  return lines;
}

}  // namespace rq
