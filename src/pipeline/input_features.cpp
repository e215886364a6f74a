// Feature curves of a loaded input: listed, sharp and CAD curves.
#include "ricciquad/pipeline/input_features.h"

#include <cmath>
#include <map>
#include <set>
#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/mesh/disjoint_sets.h"

namespace rq {
namespace {

/// The edges of `features` whose connected curve (edges joined at shared vertices) is at least
/// `min_length` long in V.
FeatureCurves long_curves(const FeatureCurves& features, const Eigen::MatrixXd& V, double min_length) {
  DisjointSets sets(static_cast<int>(V.rows()));
  for (const auto& [a, b] : features.edges) sets.unite(a, b);
  std::map<int, double> length;
  for (const auto& [a, b] : features.edges) length[sets.find(a)] += (V.row(a) - V.row(b)).norm();
  FeatureCurves kept;
  for (const auto& [a, b] : features.edges)
    if (length[sets.find(a)] >= min_length) kept.edges.emplace_back(a, b);
  return kept;
}

}  // namespace

FeatureCurves input_features(const LoadedInput& input, const ConeSpec& spec, const FeatureRequest& request) {
  const Mesh mesh(static_cast<int>(input.V.rows()), input.F);
  FeatureCurves features = make_feature_curves(spec.features);
  feature_edge_flags(mesh, features);   // refuses listed pairs that are not edges
  const bool detect = request.mode == FeatureRequest::Mode::Angle ||
                      (request.mode == FeatureRequest::Mode::Auto && spec.automatic);
  if (detect) {
    if (!(request.angle_degrees > 0 && request.angle_degrees < 180))
      throw InputError("--features: the dihedral angle threshold must be between 0 and 180 degrees, got " +
                       std::to_string(request.angle_degrees));
    features = merge_feature_curves(
        features, long_curves(sharp_edges(mesh, input.V, request.angle_degrees * M_PI / 180), input.V,
                              request.min_curve_length));
  }
  std::vector<std::pair<int, int>> cad;
  for (const CadCurve& curve : input.cad_curves) {
    if (std::set<int>(curve.surfaces.begin(), curve.surfaces.end()).size() < 2) continue;
    for (const auto& e : curve.edges)
      if (e[0] != e[1]) cad.emplace_back(e[0], e[1]);
  }
  return merge_feature_curves(features, make_feature_curves(std::move(cad)));
}

}  // namespace rq
