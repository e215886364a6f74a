// The seamless map's chart transitions, fixed once from the holonomy of its cut segments.
#include "ricciquad/layout/seamless_map.h"

#include <sstream>
#include <string>
#include <utility>

#include "ricciquad/core/error.h"

namespace rq {

SeamlessMap seamless_map(Mesh mesh, CutGraph cut, Layout layout, const Holonomy& holonomy) {
  require_cut_matches(mesh, cut);
  if (static_cast<int>(layout.uv.size()) != mesh.nCorners())
    throw InputError("seamless map: the layout has " + std::to_string(layout.uv.size()) + " corners but the mesh has " +
                     std::to_string(mesh.nCorners()));
  SeamlessMap map{std::move(mesh), std::move(cut), std::move(layout), {}, {}};
  const Mesh& m = map.mesh;
  map.quarter_turns = HalfedgeData<int>(static_cast<std::size_t>(m.nHalfedges()), 0);
  std::vector<char> assigned(static_cast<std::size_t>(m.nEdges()), 0);
  for (const CutSegment& segment : holonomy.segments) {
    if (!(segment.rotation_error <= kSeamlessRotationTolerance)) {
      std::ostringstream s;
      s << "seamless map: the charts across the cut segment starting at vertex "
        << (segment.halfedges.empty() ? -1 : m.tail(segment.halfedges.front()).idx) << " differ by a rotation "
        << segment.rotation_error << " rad away from a multiple of π/2; the map is not seamless";
      throw NumericalError(s.str());
    }
    for (Halfedge h : segment.halfedges) {
      if (h.idx < 0 || h.idx >= m.nHalfedges() || !map.cut.is_cut[m.edge(h)])
        throw InputError("seamless map: the holonomy names a halfedge that is not on the cut; measure it on this cut");
      map.quarter_turns[h] = segment.quarter_turns;
      map.quarter_turns[m.twin(h)] = (4 - segment.quarter_turns) % 4;
      assigned[static_cast<std::size_t>(m.edge(h).idx)] = 1;
    }
  }
  for (int e = 0; e < m.nEdges(); ++e)
    if (map.cut.is_cut[e] && !assigned[static_cast<std::size_t>(e)])
      throw InputError("seamless map: cut edge " + std::to_string(e) + " is in no cut segment of the holonomy");
  return map;
}

SeamlessMap seamless_map(Mesh mesh, CutGraph cut, Layout layout, const VertexData<char>& singular) {
  const Holonomy measured = holonomy(mesh, cut, layout, singular);
  return seamless_map(std::move(mesh), std::move(cut), std::move(layout), measured);
}

}  // namespace rq
