// Gmsh MSH 4.1 ASCII text of a polygon mesh with its boundary loops as physical curves and, for a
// mesh of a CAD model, one physical surface per CAD surface and one physical curve per CAD curve.
#include <algorithm>
#include <array>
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
  const long long surfacePhysical = nLoops + 1;
  std::vector<std::vector<int>> loopNodes(groups.loops.size());
  std::vector<char> onCurveEntity(static_cast<std::size_t>(V.rows()), 0);
  long long nLines = 0;
  for (std::size_t l = 0; l < groups.loops.size(); ++l) {
    for (int h : groups.loops[l].halfedges) {
      loopNodes[l].push_back(polygon_halfedge_tail(F, h));
      onCurveEntity[polygon_halfedge_tail(F, h)] = 1;
    }
    nLines += static_cast<long long>(groups.loops[l].halfedges.size());
  }
  // CAD curves: curve entities after the loops; a node not on a loop goes with its first curve.
  const long long nCurves = static_cast<long long>(groups.cad_curves.size());
  std::vector<std::vector<int>> curveNodes(groups.cad_curves.size()), curveVertices(groups.cad_curves.size());
  for (std::size_t c = 0; c < groups.cad_curves.size(); ++c) {
    for (const auto& edge : groups.cad_curves[c].edges)
      for (const int v : edge) {
        curveVertices[c].push_back(v);
        if (!onCurveEntity[v]) curveNodes[c].push_back(v), onCurveEntity[v] = 1;
      }
    nLines += static_cast<long long>(groups.cad_curves[c].edges.size());
  }

  // Surface entities: one (tag 1) holding every face, or one per CAD surface tag, in increasing tag order.
  std::vector<int> entityTags{1};
  std::vector<int> entityOfFace(static_cast<std::size_t>(F.rows()), 0);
  if (!groups.face_surface.empty()) {
    entityTags = groups.face_surface;
    std::sort(entityTags.begin(), entityTags.end());
    entityTags.erase(std::unique(entityTags.begin(), entityTags.end()), entityTags.end());
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      entityOfFace[f] = static_cast<int>(std::lower_bound(entityTags.begin(), entityTags.end(), groups.face_surface[f]) -
                                         entityTags.begin());
  }
  const bool perCad = !groups.face_surface.empty();
  const std::size_t nEntities = entityTags.size();
  std::vector<std::vector<int>> entityFaces(nEntities), entityVertices(nEntities), entityNodes(nEntities),
      entityLoops(nEntities);
  std::vector<char> classified(static_cast<std::size_t>(V.rows()), 0);
  for (Eigen::Index f = 0; f < F.rows(); ++f) entityFaces[entityOfFace[f]].push_back(static_cast<int>(f));
  for (std::size_t e = 0; e < nEntities; ++e)
    for (int f : entityFaces[e])
      for (Eigen::Index k = 0; k < F.cols(); ++k) {
        const int v = F(f, k);
        entityVertices[e].push_back(v);
        if (!onCurveEntity[v] && !classified[v]) entityNodes[e].push_back(v), classified[v] = 1;   // on its first surface
      }
  for (int v = 0; v < V.rows(); ++v)   // vertices of no face go with the first surface
    if (!onCurveEntity[v] && !classified[v]) entityNodes[0].push_back(v);
  if (!perCad) {   // the whole surface's box and nodes: every vertex, in index order
    entityVertices[0].resize(static_cast<std::size_t>(V.rows()));
    for (int v = 0; v < V.rows(); ++v) entityVertices[0][v] = v;
    std::sort(entityNodes[0].begin(), entityNodes[0].end());
  }
  for (std::size_t l = 0; l < groups.loops.size(); ++l)
    for (std::size_t e = 0; e < nEntities; ++e) {
      const bool touches = !perCad || std::any_of(groups.loops[l].halfedges.begin(), groups.loops[l].halfedges.end(),
                                                  [&](int h) { return entityOfFace[h / F.cols()] == static_cast<int>(e); });
      if (touches) entityLoops[e].push_back(static_cast<int>(l + 1));
    }
  {   // a CAD curve bounds the surfaces of the faces holding both ends of one of its edges
    std::vector<std::vector<int>> vertexEntities(static_cast<std::size_t>(V.rows()));
    for (std::size_t e = 0; e < nEntities; ++e)
      for (int v : entityVertices[e])
        if (vertexEntities[v].empty() || vertexEntities[v].back() != static_cast<int>(e)) vertexEntities[v].push_back(static_cast<int>(e));
    for (std::size_t c = 0; c < groups.cad_curves.size(); ++c)
      for (std::size_t e = 0; e < nEntities; ++e) {
        const auto has = [&](int v) {
          return std::find(vertexEntities[v].begin(), vertexEntities[v].end(), static_cast<int>(e)) != vertexEntities[v].end();
        };
        const auto& edges = groups.cad_curves[c].edges;
        if (std::any_of(edges.begin(), edges.end(), [&](const std::array<int, 2>& x) { return has(x[0]) && has(x[1]); }))
          entityLoops[e].push_back(static_cast<int>(nLoops + 1 + static_cast<long long>(c)));
      }
  }

  std::string out = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n";
  const long long curvePhysical = surfacePhysical + 1 + (perCad ? static_cast<long long>(nEntities) : 0);
  append_line(out, {nLoops + 1 + (perCad ? static_cast<long long>(nEntities) : 0) + nCurves});
  for (long long l = 0; l < nLoops; ++l) out += "1 " + std::to_string(l + 1) + " \"" + groups.loops[l].name + "\"\n";
  out += "2 " + std::to_string(surfacePhysical) + " \"" + groups.surface_name + "\"\n";
  if (perCad)
    for (std::size_t e = 0; e < nEntities; ++e)
      out += "2 " + std::to_string(surfacePhysical + 1 + static_cast<long long>(e)) + " \"cad_surface_" +
             std::to_string(entityTags[e]) + "\"\n";
  for (long long c = 0; c < nCurves; ++c)
    out += "1 " + std::to_string(curvePhysical + c) + " \"cad_curve_" +
           std::to_string(groups.cad_curves[static_cast<std::size_t>(c)].tag) + "\"\n";
  out += "$EndPhysicalNames\n$Entities\n";
  append_line(out, {0, nLoops + nCurves, static_cast<long long>(nEntities), 0});
  for (long long l = 0; l < nLoops; ++l) {
    append_integer(out, l + 1);
    append_box(out, V, loopNodes[l]);
    out += " 1 " + std::to_string(l + 1) + " 0\n";
  }
  for (long long c = 0; c < nCurves; ++c) {
    append_integer(out, nLoops + 1 + c);
    append_box(out, V, curveVertices[static_cast<std::size_t>(c)]);
    out += " 1 " + std::to_string(curvePhysical + c) + " 0\n";
  }
  for (std::size_t e = 0; e < nEntities; ++e) {
    append_integer(out, entityTags[e]);
    append_box(out, V, entityVertices[e]);
    out += perCad ? " 2 " + std::to_string(surfacePhysical) + " " + std::to_string(surfacePhysical + 1 + static_cast<long long>(e))
                  : " 1 " + std::to_string(surfacePhysical);
    out += " " + std::to_string(entityLoops[e].size());
    for (int l : entityLoops[e]) out += " " + std::to_string(l);
    out += '\n';
  }
  out += "$EndEntities\n$Nodes\n";

  long long nodeBlocks = nLoops;
  for (const std::vector<int>& nodes : entityNodes) nodeBlocks += nodes.empty() ? 0 : 1;
  for (const std::vector<int>& nodes : curveNodes) nodeBlocks += nodes.empty() ? 0 : 1;
  append_line(out, {nodeBlocks, static_cast<long long>(V.rows()), V.rows() > 0 ? 1 : 0, V.rows()});
  for (long long l = 0; l < nLoops; ++l) append_node_block(out, V, 1, static_cast<int>(l + 1), loopNodes[l]);
  for (long long c = 0; c < nCurves; ++c)
    if (!curveNodes[static_cast<std::size_t>(c)].empty())
      append_node_block(out, V, 1, static_cast<int>(nLoops + 1 + c), curveNodes[static_cast<std::size_t>(c)]);
  for (std::size_t e = 0; e < nEntities; ++e)
    if (!entityNodes[e].empty()) append_node_block(out, V, 2, entityTags[e], entityNodes[e]);
  out += "$EndNodes\n$Elements\n";

  // Face f is element f + 1 whichever entity holds it; the loops' lines follow, then the CAD curves'.
  const long long nElements = F.rows() + nLines;
  long long faceBlocks = 0;
  for (const std::vector<int>& faces : entityFaces) faceBlocks += faces.empty() && perCad ? 0 : 1;
  append_line(out, {nLoops + nCurves + faceBlocks, nElements, nElements > 0 ? 1 : 0, nElements});
  for (std::size_t e = 0; e < nEntities; ++e) {
    if (entityFaces[e].empty() && perCad) continue;
    append_line(out, {2, entityTags[e], F.cols() == 4 ? 3 : 2, static_cast<long long>(entityFaces[e].size())});
    for (int f : entityFaces[e]) {
      append_integer(out, f + 1LL);
      for (Eigen::Index k = 0; k < F.cols(); ++k) {
        out += ' ';
        append_integer(out, F(f, k) + 1LL);
      }
      out += '\n';
    }
  }
  long long tag = F.rows() + 1;
  for (long long l = 0; l < nLoops; ++l) {
    append_line(out, {1, l + 1, 1, static_cast<long long>(groups.loops[l].halfedges.size())});
    for (int h : groups.loops[l].halfedges)
      append_line(out, {tag++, polygon_halfedge_tail(F, h) + 1LL, polygon_halfedge_head(F, h) + 1LL});
  }
  for (long long c = 0; c < nCurves; ++c) {
    const auto& edges = groups.cad_curves[static_cast<std::size_t>(c)].edges;
    append_line(out, {1, nLoops + 1 + c, 1, static_cast<long long>(edges.size())});
    for (const auto& e : edges) append_line(out, {tag++, e[0] + 1LL, e[1] + 1LL});
  }
  out += "$EndElements\n";
  return out;
}

}  // namespace rq
