// Boundary loops of a polygon mesh traced along its boundary halfedges, named for the
// finite-element writers: outer boundary and holes of a planar domain, numbered loops of a surface.
#include "ricciquad/io/boundary_groups.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <stdexcept>

#include "ricciquad/core/error.h"
#include "ricciquad/metrics/polygon_edges.h"

namespace rq {

namespace {

/// Twice the signed xy area of the closed chain of halfedges (shoelace).
double twice_signed_area(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const std::vector<int>& halfedges) {
  double sum = 0;
  for (int h : halfedges) {
    const int a = polygon_halfedge_tail(F, h), b = polygon_halfedge_head(F, h);
    sum += V(a, 0) * V(b, 1) - V(b, 0) * V(a, 1);
  }
  return sum;
}

/// Twice the total signed xy area of the faces.
double twice_faces_area(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  std::vector<int> all(static_cast<std::size_t>(F.size()));
  std::iota(all.begin(), all.end(), 0);
  return twice_signed_area(V, F, all);
}

std::string edge_text(const Eigen::MatrixXi& F, int h) {
  return std::to_string(polygon_halfedge_tail(F, h)) + "–" + std::to_string(polygon_halfedge_head(F, h));
}

/// The boundary halfedges of F, each vertex's outgoing one; refuses what makes loops ambiguous.
std::vector<int> outgoing_boundary_halfedges(const std::string& path, const Eigen::MatrixXi& F, int n_vertices) {
  const EdgeGroups edges = group_polygon_edges(F);
  std::vector<int> outgoing(static_cast<std::size_t>(n_vertices), -1);
  for (int g = 0; g < edges.size(); ++g) {
    const int h = edges.halfedge(g, 0);
    if (edges.count(g) > 2)
      throw InputError("cannot write " + path + ": edge " + edge_text(F, h) + " belongs to " +
                       std::to_string(edges.count(g)) + " faces (non-manifold), so its boundary groups are undefined");
    if (edges.count(g) == 2) {
      if (polygon_halfedge_tail(F, edges.halfedge(g, 1)) == polygon_halfedge_tail(F, h))
        throw InputError("cannot write " + path + ": the two faces at edge " + edge_text(F, h) +
                         " are oriented oppositely (orient the faces consistently)");
      continue;
    }
    int& out = outgoing[polygon_halfedge_tail(F, h)];
    if (out >= 0)
      throw InputError("cannot write " + path + ": boundary loops touch at vertex " +
                       std::to_string(polygon_halfedge_tail(F, h)) + " (non-manifold vertex)");
    out = h;
  }
  return outgoing;
}

/// Every loop of boundary halfedges, each starting at its lowest halfedge.
std::vector<std::vector<int>> trace_loops(const std::string& path, const Eigen::MatrixXi& F,
                                          const std::vector<int>& outgoing) {
  std::vector<int> starts;
  for (int h : outgoing)
    if (h >= 0) starts.push_back(h);
  std::sort(starts.begin(), starts.end());
  std::vector<char> visited(static_cast<std::size_t>(F.size()), 0);
  std::vector<std::vector<int>> loops;
  for (int start : starts) {
    if (visited[start]) continue;
    std::vector<int>& loop = loops.emplace_back();
    for (int h = start; !visited[h]; h = outgoing[polygon_halfedge_head(F, h)]) {
      visited[h] = 1;
      loop.push_back(h);
      // Every face enters each of its vertices once and leaves it once, so with consistent
      // interior edges a vertex has as many incoming boundary halfedges as outgoing ones.
      if (outgoing[polygon_halfedge_head(F, h)] < 0)
        throw std::logic_error("internal error: boundary loop of " + path + " ends at vertex " +
                               std::to_string(polygon_halfedge_head(F, h)));
    }
  }
  return loops;
}

/// Orders loops by the centroid of their tail vertices (x, then y, then z).
void sort_by_centroid(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, std::vector<std::vector<int>>& loops) {
  auto centroid = [&](const std::vector<int>& loop) {
    Eigen::RowVector3d sum = Eigen::RowVector3d::Zero();
    for (int h : loop) sum += V.row(polygon_halfedge_tail(F, h));
    const Eigen::RowVector3d c = sum / static_cast<double>(loop.size());
    return std::array<double, 3>{c(0), c(1), c(2)};
  };
  std::stable_sort(loops.begin(), loops.end(),
                   [&](const std::vector<int>& a, const std::vector<int>& b) { return centroid(a) < centroid(b); });
}

/// Appends the loops named `stem` (alone) or `stem_1`, `stem_2`, … (numbered, or more than one).
void append_named(std::vector<BoundaryLoop>& out, std::vector<std::vector<int>>& loops, const std::string& stem,
                  bool always_number) {
  for (std::size_t i = 0; i < loops.size(); ++i)
    out.push_back({always_number || loops.size() > 1 ? stem + "_" + std::to_string(i + 1) : stem,
                   std::move(loops[i])});
}

}  // namespace

MeshGroups group_boundary_loops(const std::string& path, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  MeshGroups groups;
  groups.planar = V.rows() > 0 && (V.col(2).array() == 0.0).all();
  groups.surface_name = groups.planar ? "domain" : "surface";
  groups.F = F;
  if (groups.planar && twice_faces_area(V, F) < 0) groups.F = F.rowwise().reverse();
  std::vector<std::vector<int>> loops =
      trace_loops(path, groups.F, outgoing_boundary_halfedges(path, groups.F, static_cast<int>(V.rows())));
  if (!groups.planar) {
    sort_by_centroid(V, groups.F, loops);
    append_named(groups.loops, loops, "boundary", true);
    return groups;
  }
  std::vector<std::vector<int>> outer, holes;
  for (std::vector<int>& loop : loops)
    (twice_signed_area(V, groups.F, loop) > 0 ? outer : holes).push_back(std::move(loop));
  sort_by_centroid(V, groups.F, outer);
  sort_by_centroid(V, groups.F, holes);
  append_named(groups.loops, outer, "outer", false);
  append_named(groups.loops, holes, "hole", true);
  return groups;
}

}  // namespace rq
