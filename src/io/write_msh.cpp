// Gmsh MSH 4.1 ASCII text of a polygon mesh with its boundary loops as physical curves.
#include <vector>

#include "ricciquad/io/element_formats.h"
#include "ricciquad/io/number_text.h"
#include "ricciquad/metrics/polygon_edges.h"

namespace rq {

namespace {

/// Appends integers separated by spaces, then a newline.
void append_line(std::string& out, std::initializer_list<long long> values) {
  bool first = true;
  for (long long v : values) {
    if (!first) out += ' ';
    append_integer(out, v);
    first = false;
  }
  out += '\n';
}

/// Appends " minX minY minZ maxX maxY maxZ" of the given vertices (all zero when there are none).
void append_box(std::string& out, const Eigen::MatrixXd& V, const std::vector<int>& vertices) {
  Eigen::RowVector3d lo = Eigen::RowVector3d::Zero(), hi = Eigen::RowVector3d::Zero();
  if (!vertices.empty()) lo = hi = V.row(vertices.front());
  for (int v : vertices) {
    lo = lo.cwiseMin(V.row(v));
    hi = hi.cwiseMax(V.row(v));
  }
  for (const Eigen::RowVector3d* corner : {&lo, &hi})
    for (int k = 0; k < 3; ++k) {
      out += ' ';
      append_real(out, (*corner)(k), 17);
    }
}

void append_node_block(std::string& out, const Eigen::MatrixXd& V, int dim, int entity, const std::vector<int>& nodes) {
  append_line(out, {dim, entity, 0, static_cast<long long>(nodes.size())});
  for (int v : nodes) append_line(out, {v + 1LL});
  for (int v : nodes) append_row(out, "", V, v);
}

}  // namespace

std::string msh_text(const Eigen::MatrixXd& V, const MeshGroups& groups) {
  const Eigen::MatrixXi& F = groups.F;
  const long long nLoops = static_cast<long long>(groups.loops.size());
  const long long surfaceTag = nLoops + 1;
  std::vector<std::vector<int>> loopNodes(groups.loops.size());
  std::vector<char> onLoop(static_cast<std::size_t>(V.rows()), 0);
  long long nLines = 0;
  for (std::size_t l = 0; l < groups.loops.size(); ++l) {
    for (int h : groups.loops[l].halfedges) {
      loopNodes[l].push_back(polygon_halfedge_tail(F, h));
      onLoop[polygon_halfedge_tail(F, h)] = 1;
    }
    nLines += static_cast<long long>(groups.loops[l].halfedges.size());
  }
  std::vector<int> surfaceNodes, allNodes;
  for (int v = 0; v < V.rows(); ++v) {
    if (!onLoop[v]) surfaceNodes.push_back(v);
    allNodes.push_back(v);
  }

  std::string out = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n";
  append_line(out, {nLoops + 1});
  for (long long l = 0; l < nLoops; ++l) out += "1 " + std::to_string(l + 1) + " \"" + groups.loops[l].name + "\"\n";
  out += "2 " + std::to_string(surfaceTag) + " \"" + groups.surface_name + "\"\n$EndPhysicalNames\n$Entities\n";
  append_line(out, {0, nLoops, 1, 0});
  for (long long l = 0; l < nLoops; ++l) {
    append_integer(out, l + 1);
    append_box(out, V, loopNodes[l]);
    out += " 1 " + std::to_string(l + 1) + " 0\n";
  }
  out += '1';
  append_box(out, V, allNodes);
  out += " 1 " + std::to_string(surfaceTag) + " " + std::to_string(nLoops);
  for (long long l = 0; l < nLoops; ++l) out += " " + std::to_string(l + 1);
  out += "\n$EndEntities\n$Nodes\n";

  const long long nodeBlocks = nLoops + (surfaceNodes.empty() ? 0 : 1);
  append_line(out, {nodeBlocks, static_cast<long long>(V.rows()), V.rows() > 0 ? 1 : 0, V.rows()});
  for (long long l = 0; l < nLoops; ++l) append_node_block(out, V, 1, static_cast<int>(l + 1), loopNodes[l]);
  if (!surfaceNodes.empty()) append_node_block(out, V, 2, 1, surfaceNodes);
  out += "$EndNodes\n$Elements\n";

  const long long nElements = F.rows() + nLines;
  append_line(out, {nLoops + 1, nElements, nElements > 0 ? 1 : 0, nElements});
  append_line(out, {2, 1, F.cols() == 4 ? 3 : 2, F.rows()});
  long long tag = 1;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    append_integer(out, tag++);
    for (Eigen::Index k = 0; k < F.cols(); ++k) {
      out += ' ';
      append_integer(out, F(f, k) + 1LL);
    }
    out += '\n';
  }
  for (long long l = 0; l < nLoops; ++l) {
    append_line(out, {1, l + 1, 1, static_cast<long long>(groups.loops[l].halfedges.size())});
    for (int h : groups.loops[l].halfedges)
      append_line(out, {tag++, polygon_halfedge_tail(F, h) + 1LL, polygon_halfedge_head(F, h) + 1LL});
  }
  out += "$EndElements\n";
  return out;
}

}  // namespace rq
