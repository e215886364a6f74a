// The CAD surface of each quad of a CAD input, for the physical groups of .msh output (docs/design.md §2).
#include <stdexcept>

#include "ricciquad/metrics/triangle_tree.h"
#include "ricciquad/pipeline/quad.h"

namespace rq {

std::vector<int> quad_cad_surfaces(const QuadMesh& quads, const LoadedInput& input) {
  if (!input.from_cad()) return {};
  if (input.cad_surface.size() != static_cast<std::size_t>(input.F.rows()))
    throw std::logic_error("internal error: a CAD input without the CAD surface of every triangle");
  const TriangleTree tree(input.V, input.F);
  std::vector<int> surface(static_cast<std::size_t>(quads.Q.rows()));
  int hint = -1;
  for (Eigen::Index q = 0; q < quads.Q.rows(); ++q) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (Eigen::Index j = 0; j < quads.Q.cols(); ++j) centre += quads.V.row(quads.Q(q, j)).transpose();
    hint = tree.closest_point(centre / static_cast<double>(quads.Q.cols()), hint).triangle;
    surface[static_cast<std::size_t>(q)] = input.cad_surface[static_cast<std::size_t>(hint)];
  }
  return surface;
}

}  // namespace rq
