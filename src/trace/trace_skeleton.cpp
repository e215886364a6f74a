// trace_skeleton: prongs from every singular vertex, motorcycle graph, arcs and patches.
#include <cmath>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/trace/motorcycle_graph.h"
#include "ricciquad/trace/skeleton.h"
#include "ricciquad/trace/skeleton_graph.h"
#include "ricciquad/trace/skeleton_patches.h"
#include "ricciquad/trace/uv_fan.h"

namespace rq {
namespace {

void require_sizes(const Mesh& mesh, const Layout& uv, const CutGraph& cut, const VertexData<int>& valence) {
  if (static_cast<int>(uv.uv.size()) != mesh.nCorners())
    throw InputError("trace: the seamless map has " + std::to_string(uv.uv.size()) + " corner uvs but the mesh has " +
                     std::to_string(mesh.nCorners()) + " corners; pass the layout of this mesh");
  if (static_cast<int>(cut.is_cut.size()) != mesh.nEdges())
    throw InputError("trace: the cut graph has " + std::to_string(cut.is_cut.size()) + " edges but the mesh has " +
                     std::to_string(mesh.nEdges()) + "; pass the cut graph of this mesh");
  if (static_cast<int>(valence.size()) != mesh.nVertices())
    throw InputError("trace: the valence array has " + std::to_string(valence.size()) + " entries but the mesh has " +
                     std::to_string(mesh.nVertices()) + " vertices; pass ConeSet::valence of this mesh");
  for (int v = 0; v < mesh.nVertices(); ++v)
    if (valence[v] < 1)
      throw InputError("trace: vertex " + std::to_string(v) + " has valence " + std::to_string(valence[v]) +
                       "; valences must be at least 1");
}

/// The prongs of singular vertex v: directions at fan angles θ0 + j·π/2 where θ0 is the
/// first axis direction of its first corner (j = 0..k−1 inside, 1..k−1 on the boundary);
/// throws NumericalError when the uv angle sum does not match the valence.
void add_prongs(const TraceInput& in, int v, std::vector<ProngStart>& starts) {
  const VertexFan fan = vertex_fan(in.mesh, in.uv, Vertex{v});
  const int k = in.valence[v];
  if (std::fabs(fan.total - k * M_PI / 2) > 1e-6 * k)
    throw NumericalError("trace: vertex " + std::to_string(v) + " has valence " + std::to_string(k) +
                         " but its angle in the seamless map is " + std::to_string(fan.total / (M_PI / 2)) +
                         "·π/2; the map does not realise the cone set");
  const Halfedge c0 = fan.corners.front();
  const Eigen::Vector2d e1 = in.uv[in.mesh.next(c0).idx] - in.uv[c0.idx];
  int q0 = 0;
  while (!(axis_side(e1, q0) >= 0 && axis_along(e1, q0) > 0)) ++q0;   // e1's quadrant: exactly one
  const Eigen::Vector2d a = axis_vector(q0);
  const double theta0 = std::atan2(e1.x() * a.y() - e1.y() * a.x(), e1.dot(a));
  for (int j = fan.boundary ? 1 : 0; j < k; ++j) {
    const double theta = theta0 + j * (M_PI / 2);
    const FanDirection d = locate_fan_direction(in.mesh, in.uv, fan, theta);
    starts.push_back({v, theta, d.corner, d.axis});
  }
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
  }
  return "unknown";
}

Skeleton trace_skeleton(const Mesh& mesh, const Layout& seamless_uv, const CutGraph& cut,
                        const VertexData<int>& valence, const TraceOptions& options) {
  require_sizes(mesh, seamless_uv, cut, valence);
  const TraceInput in{mesh, seamless_uv.uv, cut, valence};
  std::vector<ProngStart> starts;
  for (int v = 0; v < mesh.nVertices(); ++v) {
    if (in.singular(v)) {
      add_prongs(in, v, starts);
      continue;
    }
    const VertexFan fan = vertex_fan(mesh, in.uv, Vertex{v});
    const double expected = fan.boundary ? M_PI : 2 * M_PI;
    if (std::fabs(fan.total - expected) > 1e-6)
      throw NumericalError("trace: regular vertex " + std::to_string(v) + " has angle " + std::to_string(fan.total) +
                           " in the seamless map instead of " + std::to_string(expected) +
                           "; the map is not flat there (or the vertex needs a cone)");
  }
  const long budget = options.max_face_crossings > 0
                          ? options.max_face_crossings
                          : (8L * mesh.nFaces() + 4096) * static_cast<long>(std::max<std::size_t>(starts.size(), 1));
  const MotorcycleGraph graph = motorcycle_graph(in, starts, budget);

  Skeleton skeleton;
  skeleton.prongs = static_cast<int>(starts.size());
  skeleton_graph(in, graph, skeleton);
  for (SkeletonNode& node : skeleton.nodes)
    if (node.kind == NodeKind::TJunction && node.degree >= 4) node.kind = NodeKind::Crossing;
  for (const SkeletonNode& node : skeleton.nodes) skeleton.t_junctions += node.kind == NodeKind::TJunction;
  for (const SkeletonArc& arc : skeleton.arcs) skeleton.critical_arcs += arc.kind == ArcKind::Critical;
  skeleton_patches(skeleton);

  const int euler = mesh.nVertices() - mesh.nEdges() + mesh.nFaces();
  const int graph_euler = static_cast<int>(skeleton.nodes.size()) - static_cast<int>(skeleton.arcs.size()) +
                          static_cast<int>(skeleton.patches.size());
  skeleton.all_rectangles = !skeleton.patches.empty() && graph_euler == euler;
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
  return skeleton;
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
