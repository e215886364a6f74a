// The CAD surface of each quad and the quad edges on each CAD curve of a CAD input, for the
// physical groups of .msh output (docs/design.md §2).
#include <Eigen/Geometry>
#include <algorithm>
#include <set>
#include <stdexcept>

#include "ricciquad/metrics/point_triangle_distance.h"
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

namespace {

/// Distance from p to the polyline of one CAD curve (its edges between vertices of V).
double curve_distance(const Eigen::Vector3d& p, const CadCurve& curve, const Eigen::MatrixXd& V) {
  double best = INFINITY;
  for (const auto& e : curve.edges)
    best = std::min(best, (closest_point_on_segment(p, V.row(e[0]).transpose(), V.row(e[1]).transpose()) - p).norm());
  return best;
}

}  // namespace

std::vector<CadCurveEdges> quad_cad_curves(const QuadMesh& quads, const LoadedInput& input) {
  std::vector<CadCurveEdges> out;
  if (!input.from_cad()) return out;
  const double tolerance = 1e-9 * (input.V.colwise().maxCoeff() - input.V.colwise().minCoeff()).norm();
  std::set<std::pair<int, int>> quad_edges;
  for (Eigen::Index q = 0; q < quads.Q.rows(); ++q)
    for (Eigen::Index k = 0; k < quads.Q.cols(); ++k) {
      const int a = quads.Q(q, k), b = quads.Q(q, (k + 1) % quads.Q.cols());
      quad_edges.emplace(std::min(a, b), std::max(a, b));
    }
  for (const CadCurve& curve : input.cad_curves) {
    if (std::set<int>(curve.surfaces.begin(), curve.surfaces.end()).size() < 2) continue;   // a seam: no feature
    std::vector<char> on(static_cast<std::size_t>(quads.V.rows()), 0);
    for (Eigen::Index v = 0; v < quads.V.rows(); ++v)
      on[static_cast<std::size_t>(v)] = curve_distance(quads.V.row(v), curve, input.V) <= tolerance;
    CadCurveEdges edges{curve.tag, {}};
    for (const auto& [a, b] : quad_edges) {
      if (!on[static_cast<std::size_t>(a)] || !on[static_cast<std::size_t>(b)]) continue;
      const Eigen::Vector3d pa = quads.V.row(a), pb = quads.V.row(b);
      if (curve_distance(0.5 * (pa + pb), curve, input.V) <= 0.5 * (pb - pa).norm()) edges.edges.push_back({a, b});
    }
    if (!edges.edges.empty()) out.push_back(std::move(edges));
  }
  return out;
}

}  // namespace rq
