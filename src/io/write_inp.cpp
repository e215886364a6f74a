// Abaqus input text of a polygon mesh: nodes, plane-stress or shell elements, and per boundary
// loop a node set, an element set and an element-based surface of its edges.
#include <algorithm>
#include <vector>

#include "ricciquad/io/element_formats.h"
#include "ricciquad/io/number_text.h"
#include "ricciquad/metrics/polygon_edges.h"

namespace rq {

namespace {

constexpr std::size_t kSetEntriesPerLine = 16;   // Abaqus's limit for *NSET / *ELSET data lines

/// Appends the 1-based numbers of `indices` (sorted, distinct), at most 16 to a line.
void append_set(std::string& out, std::vector<int> indices) {
  std::sort(indices.begin(), indices.end());
  indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  for (std::size_t i = 0; i < indices.size(); ++i) {
    append_integer(out, indices[i] + 1LL);
    out += (i + 1) % kSetEntriesPerLine == 0 || i + 1 == indices.size() ? "\n" : ", ";
  }
}

std::string element_type(const MeshGroups& groups) {
  return std::string(groups.planar ? "CPS" : "S") + std::to_string(groups.F.cols());
}

}  // namespace

std::string inp_text(const Eigen::MatrixXd& V, const MeshGroups& groups) {
  const Eigen::MatrixXi& F = groups.F;
  const int k = static_cast<int>(F.cols());
  const int dimensions = groups.planar ? 2 : 3;
  std::string out = "*HEADING\nricciquad mesh\n*NODE\n";
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    append_integer(out, v + 1);
    for (int c = 0; c < dimensions; ++c) {
      out += ", ";
      append_real(out, V(v, c), 17);
    }
    out += '\n';
  }
  out += "*ELEMENT, TYPE=" + element_type(groups) + ", ELSET=" + groups.surface_name + "\n";
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    append_integer(out, f + 1);
    for (int c = 0; c < k; ++c) {
      out += ", ";
      append_integer(out, F(f, c) + 1LL);
    }
    out += '\n';
  }
  for (const BoundaryLoop& loop : groups.loops) {
    std::vector<int> nodes, faces;
    for (int h : loop.halfedges) {
      nodes.push_back(polygon_halfedge_tail(F, h));
      faces.push_back(h / k);
    }
    out += "*NSET, NSET=" + loop.name + "\n";
    append_set(out, nodes);
    out += "*ELSET, ELSET=" + loop.name + "\n";
    append_set(out, faces);
    out += "*SURFACE, TYPE=ELEMENT, NAME=" + loop.name + "_edges\n";
    for (int h : loop.halfedges) {   // edge i of a face (node i to node i+1) is its face label S(i+1)
      append_integer(out, h / k + 1LL);
      out += ", S" + std::to_string(h % k + 1) + "\n";
    }
  }
  return out;
}

}  // namespace rq
