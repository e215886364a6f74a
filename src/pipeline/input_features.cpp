// Feature curves of a loaded input: listed, CAD curves and detected sharp edges.
#include "ricciquad/pipeline/input_features.h"

#include <Eigen/Geometry>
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

/// `detected` without the edges that bound a region of `stated` ∪ `detected` smaller than
/// `min_area`, repeated until every region is large enough or has only stated curves around it.
FeatureCurves without_small_regions(const Mesh& mesh, const Eigen::MatrixXd& V, const FeatureCurves& stated,
                                    FeatureCurves detected, double min_area) {
  const std::set<std::pair<int, int>> fixed(stated.edges.begin(), stated.edges.end());
  for (bool changed = true; changed && !detected.empty();) {
    changed = false;
    const EdgeData<char> flags = feature_edge_flags(mesh, merge_feature_curves(stated, detected));
    const std::vector<int> region = feature_regions(mesh, flags);
    std::map<int, double> area;
    for (int f = 0; f < mesh.nFaces(); ++f) {
      const Eigen::Vector3d a = V.row(mesh.vertex(Face{f}, 0).idx), b = V.row(mesh.vertex(Face{f}, 1).idx),
                            c = V.row(mesh.vertex(Face{f}, 2).idx);
      area[region[static_cast<std::size_t>(f)]] += 0.5 * (b - a).cross(c - a).norm();
    }
    FeatureCurves kept;
    for (const auto& [a, b] : detected.edges) {
      bool small = false;
      for (const Halfedge h : mesh.outgoingHalfedges(Vertex{a}))
        if (mesh.head(h).idx == b)
          for (const Halfedge side : {h, mesh.twin(h)})
            if (!mesh.isBoundary(side) && area[region[static_cast<std::size_t>(mesh.face(side).idx)]] < min_area)
              small = true;
      if (small && !fixed.count({a, b})) changed = true;
      else kept.edges.emplace_back(a, b);
    }
    detected = std::move(kept);
  }
  return detected;
}

}  // namespace

InputFeatures input_features(const LoadedInput& input, const ConeSpec& spec, const FeatureRequest& request,
                             double target_edge) {
  const Mesh mesh(static_cast<int>(input.V.rows()), input.F);
  std::vector<std::pair<int, int>> stated = spec.features;
  for (const CadCurve& curve : input.cad_curves) {
    if (std::set<int>(curve.surfaces.begin(), curve.surfaces.end()).size() < 2) continue;
    for (const auto& e : curve.edges)
      if (e[0] != e[1]) stated.emplace_back(e[0], e[1]);
  }
  InputFeatures out;
  out.stated = make_feature_curves(std::move(stated));
  feature_edge_flags(mesh, out.stated);   // refuses listed pairs that are not edges
  if (request.mode == FeatureRequest::Mode::None) return out;
  if (!(request.angle_degrees > 0 && request.angle_degrees < 180))
    throw InputError("--features: the dihedral angle threshold must be between 0 and 180 degrees, got " +
                     std::to_string(request.angle_degrees));
  const std::set<std::pair<int, int>> known(out.stated.edges.begin(), out.stated.edges.end());
  FeatureCurves sharp;
  for (const auto& e : sharp_edges(mesh, input.V, request.angle_degrees * M_PI / 180).edges)
    if (!known.count(e)) sharp.edges.push_back(e);
  const double scale = request.min_curve_length > 0 ? request.min_curve_length : 2 * target_edge;
  out.detected = long_curves(
      without_small_regions(mesh, input.V, out.stated, long_curves(sharp, input.V, scale), scale * scale), input.V, scale);
  return out;
}

AutoCones auto_cones_for_features(const Mesh& mesh, const Eigen::MatrixXd& V, AutoConeOptions options,
                                  const InputFeatures& features, FeatureCurves& used, Warnings& warnings) {
  used = features.all();
  options.features = used;
  try {
    return auto_cones(mesh, V, options);
  } catch (const InputError& e) {
    if (features.detected.empty()) throw;
    warnings.add("features: the " + std::to_string(features.detected.edges.size()) +
                 " detected sharp edges are not used: " + e.what());
  }
  used = features.stated;
  options.features = used;
  return auto_cones(mesh, V, options);
}

}  // namespace rq
