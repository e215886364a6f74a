// Farthest-point cone sets (cone_sets.h).
#include "cone_sets.h"

#include <cstdlib>

#include "ricciquad/mesh/mesh.h"
#include "ricciquad/mesh/topology.h"
#include "test_support.h"

namespace rq::test {

ConeSpec farthest_point_cones(const LoadedInput& input) {
  const Mesh mesh(static_cast<int>(input.V.rows()), input.F);
  const Topology t = topology(mesh, input.V);
  std::vector<int> interior, boundary;
  for (int v = 0; v < mesh.nVertices(); ++v) (mesh.isBoundary(Vertex{v}) ? boundary : interior).push_back(v);
  ConeSpec spec;
  spec.source = "farthest-point";
  spec.corners = ConeSpec::Corners::None;
  if (t.boundary_loop_sizes.size() == 1 && t.euler == 1) {
    spec.corners = ConeSpec::Corners::List;
    for (int v : farthest_point_sample(input.V, boundary, 4)) spec.corner_list.push_back({v, {}, 1});
  } else if (t.euler != 0) {
    for (int v : farthest_point_sample(input.V, interior, std::abs(4 * t.euler)))
      spec.cones.push_back({v, {}, t.euler > 0 ? 3 : 5});
  }
  return spec;
}

int curvature_units(const ConeSpec& spec) {
  int total = 0;
  for (const ConeEntry& c : spec.cones) total += 4 - c.valence;
  for (const ConeEntry& c : spec.corner_list) total += 2 - c.valence;
  return total;
}

}  // namespace rq::test
