// Automatic cones: cross-field singularities, cleaned up and refined (docs/design.md §4a).
#include "ricciquad/cones/auto_cones.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "ricciquad/cones/region_gauss_bonnet.h"
#include "ricciquad/cones/sector_valences.h"
#include "ricciquad/conformal/linear_scale_factor.h"
#include "ricciquad/core/error.h"
#include "ricciquad/field/cross_field.h"
#include "ricciquad/field/smoothest_field.h"
#include "ricciquad/mesh/edge_distance.h"
#include "ricciquad/mesh/intrinsic_geometry.h"

namespace rq {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// One unit of interior curvature, +1 (valence 3) or −1 (valence 5), at a vertex, owed to a
/// region between feature curves (feature_regions; the surface's component without features).
struct Charge {
  int vertex = -1;
  int sign = 1;
  int region = 0;
};

/// Boundary valences from the turning: θ rounded to k·π/2 with k ≥ 1.
int rounded_boundary_valence(double theta) { return std::max(1, static_cast<int>(std::lround(theta / (M_PI / 2)))); }

class Placement {
 public:
  Placement(const Mesh& mesh, const Eigen::MatrixXd& V, const AutoConeOptions& options, const EdgeData<char>& feature)
      : mesh_(mesh), V_(V), h_(options.target_edge), lengths_(edge_lengths(mesh, V)), feature_(feature),
        face_region_(feature_regions(mesh, feature)),
        on_feature_(static_cast<std::size_t>(mesh.nVertices()), 0) {
    for (int e = 0; e < mesh.nEdges(); ++e) {
      if (!feature[e]) continue;
      const Halfedge h = mesh.halfedge(Edge{e});
      on_feature_[mesh.tail(h)] = on_feature_[mesh.head(h)] = 1;
    }
    std::vector<int> border;
    for (int v = 0; v < mesh.nVertices(); ++v)
      if (mesh.isBoundary(Vertex{v}) || on_feature_[v]) border.push_back(v);
    to_border_ = edge_distance(mesh, lengths_, border);
  }

  /// Charges and border valences of the field; returns the count of irregular vertices.
  int read_field(const CrossField& field) {
    const VertexData<int> k = field_valences(mesh_, field);
    const VertexData<std::vector<int>> sector_k = field_sector_valences(mesh_, field, feature_);
    const VertexData<double> theta = angle_sums(mesh_, field.corner_angles);
    base_valence_ = VertexData<int>(static_cast<std::size_t>(mesh_.nVertices()), 4);
    int irregular = 0;
    auto add_units = [&](int v, int units, int region) {
      for (int i = 0; i < std::abs(units); ++i) charges_.push_back({v, units > 0 ? 1 : -1, region});
    };
    for (int v = 0; v < mesh_.nVertices(); ++v) {
      if (on_feature_[v]) {
        // Each sector's disagreement (2 − k of the field minus 2 − rounded) is owed to its region.
        const std::vector<Sector> sectors = feature_sectors(mesh_, feature_, Vertex{v});
        const std::vector<int> rounded = rounded_sector_valences(mesh_, V_, sectors);
        int field_total = 0;
        base_valence_[v] = 0;
        for (std::size_t i = 0; i < sectors.size(); ++i) {
          base_valence_[v] += rounded[i];
          field_total += sector_k[v][i];
          add_units(v, rounded[i] - sector_k[v][i], face_region_[mesh_.face(sectors[i].corners.front()).idx]);
        }
        irregular += field_total != regular_valence(v);
      } else if (mesh_.isBoundary(Vertex{v})) {
        irregular += k[v] != 2;
        base_valence_[v] = rounded_boundary_valence(theta[v]);
        add_units(v, base_valence_[v] - k[v], region_of(v));   // (2 − k) of the field minus (2 − rounded)
      } else {
        irregular += k[v] != 4;
        add_units(v, 4 - k[v], region_of(v));
      }
    }
    return irregular;
  }

  /// Removes (+,−) pairs closer than two target edges, nearest pairs first.
  int cancel_pairs() {
    struct Pair {
      double distance;
      int plus, minus;
    };
    std::vector<Pair> pairs;
    for (int i = 0; i < static_cast<int>(charges_.size()); ++i) {
      if (charges_[i].sign < 0) continue;
      const VertexData<double> d = edge_distance(mesh_, lengths_, {charges_[i].vertex}, 2 * h_);
      for (int j = 0; j < static_cast<int>(charges_.size()); ++j)
        if (charges_[j].sign < 0 && charges_[j].region == charges_[i].region && d[charges_[j].vertex] < 2 * h_)
          pairs.push_back({d[charges_[j].vertex], i, j});
    }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.distance < b.distance; });
    std::vector<char> gone(charges_.size(), 0);
    int cancelled = 0;
    for (const Pair& p : pairs) {
      if (gone[p.plus] || gone[p.minus]) continue;
      gone[p.plus] = gone[p.minus] = 1;
      ++cancelled;
    }
    std::vector<Charge> kept;
    for (std::size_t i = 0; i < charges_.size(); ++i)
      if (!gone[i]) kept.push_back(charges_[i]);
    charges_ = std::move(kept);
    return cancelled;
  }

  /// Moves every charge within one target edge of the boundary, a feature or an earlier charge to
  /// the nearest vertex of its region that is at least that far from all (or, on a region too
  /// small for that, to its roomiest vertex, stacking charges there up to valence 2). Returns how
  /// many moved.
  int separate() {
    to_cones_ = VertexData<double>(static_cast<std::size_t>(mesh_.nVertices()), kInfinity);
    std::vector<int> units(static_cast<std::size_t>(mesh_.nVertices()), 0);
    int moved = 0;
    for (Charge& c : charges_) {
      if (!allowed(c.vertex)) {
        c.vertex = nearest_allowed(c.vertex, c.sign, c.region, units);
        ++moved;
      }
      units[static_cast<std::size_t>(c.vertex)] += c.sign;
      lower_edge_distance(mesh_, lengths_, c.vertex, h_, to_cones_);
    }
    return moved;
  }

  /// The allowed vertices (see separate) with the smallest and largest `u`, or −1; only those of
  /// `region` unless it is −1.
  std::pair<int, int> extreme_allowed(const VertexData<double>& u, int region = -1) const {
    int low = -1, high = -1;
    for (int v = 0; v < mesh_.nVertices(); ++v) {
      if (!allowed(v) || (region >= 0 && region_of(v) != region)) continue;
      if (low < 0 || u[v] < u[low]) low = v;
      if (high < 0 || u[v] > u[high]) high = v;
    }
    return {low, high};
  }

  /// max u − min u away from the cones (farther than one target edge): next to a cone u has a
  /// logarithmic singularity that no placement removes.
  double spread(const VertexData<double>& u) const {
    double low = kInfinity, high = -kInfinity;
    for (int v = 0; v < mesh_.nVertices(); ++v)
      if (to_cones_[v] >= h_) low = std::min(low, u[v]), high = std::max(high, u[v]);
    return high >= low ? high - low : 0.0;
  }

  /// The (+, −) pairs of charges, each + with its nearest − of its region (3D distance), as
  /// charge indices.
  std::vector<std::pair<int, int>> nearest_pairs(const Eigen::MatrixXd& V) const {
    auto distance = [&](int i, int j) {
      return (V.row(charges_[static_cast<std::size_t>(i)].vertex) - V.row(charges_[static_cast<std::size_t>(j)].vertex)).norm();
    };
    std::vector<std::pair<int, int>> pairs;
    const int n = static_cast<int>(charges_.size());
    for (int i = 0; i < n; ++i) {
      if (charges_[static_cast<std::size_t>(i)].sign < 0) continue;
      int best = -1;
      for (int j = 0; j < n; ++j)
        if (charges_[static_cast<std::size_t>(j)].sign < 0 &&
            charges_[static_cast<std::size_t>(j)].region == charges_[static_cast<std::size_t>(i)].region &&
            (best < 0 || distance(i, j) < distance(i, best)))
          best = j;
      if (best >= 0) pairs.emplace_back(i, best);
    }
    return pairs;
  }
  const std::vector<Charge>& charges() const { return charges_; }
  void set_charges(std::vector<Charge> charges) {
    charges_ = std::move(charges);
    to_cones_ = VertexData<double>(static_cast<std::size_t>(mesh_.nVertices()), kInfinity);
    for (const Charge& c : charges_) lower_edge_distance(mesh_, lengths_, c.vertex, h_, to_cones_);
  }

  void add_charge(Charge c) {
    charges_.push_back(c);
    lower_edge_distance(mesh_, lengths_, c.vertex, h_, to_cones_);
  }
  void remove_last_charges(int n) {
    charges_.resize(charges_.size() - static_cast<std::size_t>(n));
    to_cones_ = VertexData<double>(static_cast<std::size_t>(mesh_.nVertices()), kInfinity);
    for (const Charge& c : charges_) lower_edge_distance(mesh_, lengths_, c.vertex, h_, to_cones_);
  }

  /// (vertex, target angle) of every cone and corner, for the Ricci flow.
  std::vector<std::pair<int, double>> targets() const {
    std::vector<std::pair<int, double>> t;
    for (const auto& [v, k] : valences()) t.emplace_back(v, k * M_PI / 2);
    return t;
  }

  ConeSpec spec() const {
    ConeSpec s;
    s.corners = ConeSpec::Corners::List;
    for (const auto& [v, k] : valences()) {
      ConeEntry e;
      e.vertex = v;
      e.valence = k;
      (mesh_.isBoundary(Vertex{v}) ? s.corner_list : s.cones).push_back(e);
    }
    return s;
  }

  /// The region of a vertex off the features (that of a face around it).
  int region_of(int v) const { return face_region_[mesh_.face(mesh_.halfedge(Vertex{v})).idx]; }

 private:
  int regular_valence(int v) const { return mesh_.isBoundary(Vertex{v}) ? 2 : 4; }
  /// Whether v can hold an interior cone: off the boundary and the features, and at least one
  /// target edge from them and from the cones placed so far.
  bool allowed(int v) const {
    return !mesh_.isBoundary(Vertex{v}) && !on_feature_[v] && to_border_[v] >= h_ && to_cones_[v] >= h_;
  }

  /// The nearest allowed vertex of `region`; on a region too small for the spacing, its roomiest
  /// interior vertex where one more unit of `sign` keeps the valence ≥ 2 (`units` holds the
  /// charges placed so far).
  int nearest_allowed(int from, int sign, int region, const std::vector<int>& units) const {
    const VertexData<double> d = edge_distance(mesh_, lengths_, {from});
    int best = -1, roomiest = -1;
    double roomiest_clearance = -1;
    for (int v = 0; v < mesh_.nVertices(); ++v) {
      if (mesh_.isBoundary(Vertex{v}) || on_feature_[v] || region_of(v) != region) continue;
      if (allowed(v) && (best < 0 || d[v] < d[best])) best = v;
      const double clearance = std::min(to_border_[v], to_cones_[v]);
      if (units[static_cast<std::size_t>(v)] + sign <= 2 && clearance > roomiest_clearance)
        roomiest_clearance = clearance, roomiest = v;
    }
    if (best >= 0) return best;
    if (roomiest >= 0) return roomiest;
    if (any_feature(feature_))
      throw InputError("cones: the region between feature curves that holds vertex " + std::to_string(from) +
                       " has too few interior vertices for the cones its curvature needs; refine the mesh (ricciquad "
                       "refine) or drop feature curves (--features none)");
    throw InputError("cones: the mesh has too few interior vertices for the " + std::to_string(charges_.size()) +
                     " cones its curvature needs; refine it (ricciquad refine)");
  }

  /// Per singular vertex its valence: 4 − Σ charges inside, the rounded turning on the boundary,
  /// the sum of the rounded sectors on a feature.
  std::vector<std::pair<int, int>> valences() const {
    std::vector<int> units(static_cast<std::size_t>(mesh_.nVertices()), 0);
    for (const Charge& c : charges_) units[c.vertex] += c.sign;
    std::vector<std::pair<int, int>> out;
    for (int v = 0; v < mesh_.nVertices(); ++v) {
      const int k = base_valence_[v] - units[v];
      if (k != regular_valence(v)) out.emplace_back(v, k);
    }
    return out;
  }

  const Mesh& mesh_;
  const Eigen::MatrixXd& V_;
  double h_;
  EdgeData<double> lengths_;
  const EdgeData<char>& feature_;
  std::vector<int> face_region_;
  VertexData<char> on_feature_;
  VertexData<double> to_border_, to_cones_;
  VertexData<int> base_valence_;   // 4 inside, the rounded turning on the boundary, Σ rounded sectors on a feature
  std::vector<Charge> charges_;
};

}  // namespace

AutoCones auto_cones(const Mesh& mesh, const Eigen::MatrixXd& V, const AutoConeOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (!(options.target_edge > 0) || !std::isfinite(options.target_edge))
    throw InputError("cones: the target quad edge length must be positive, got " + std::to_string(options.target_edge));
  const ProgressSink& progress = options.progress;
  if (progress) progress("cones: smoothest cross field on " + std::to_string(mesh.nFaces()) + " faces");
  const EdgeData<char> feature = feature_edge_flags(mesh, options.features);
  SmoothestFieldOptions field_options;
  field_options.align_curvature = options.align_curvature;
  field_options.curvature_length = 3 * options.target_edge;
  field_options.feature = feature;
  const CrossField field = smoothest_cross_field(mesh, V, field_options);

  AutoCones result;
  Placement placement(mesh, V, options, feature);
  result.field_singularities = placement.read_field(field);
  result.cancelled_pairs = placement.cancel_pairs();
  result.moved = placement.separate();

  VertexData<double> u;
  if (progress) progress("cones: linearized conformal factor to measure the area distortion");
  try {
    const LinearScaleFactor scale(mesh, edge_lengths(mesh, V));
    u = scale.solve(placement.targets());
    result.log_scale_spread = result.field_log_scale_spread = placement.spread(u);
    // Fewest cones within the distortion budget (the bound, or the field's own spread when that
    // is larger): while removing some (+, −) pair keeps the spread within it, remove the pair
    // that leaves the smallest spread.
    const double budget = std::max(options.max_log_scale_spread, result.log_scale_spread);
    // u is linear in the targets: removing a charge of sign s at v subtracts s·(π/2)·L⁻¹e_v, so
    // each candidate costs a vector sum, and each charged vertex one back substitution.
    std::map<int, VertexData<double>> response;
    auto response_at = [&](int v) -> const VertexData<double>& {
      auto it = response.find(v);
      if (it == response.end()) it = response.emplace(v, scale.unit_response(v)).first;
      return it->second;
    };
    for (;;) {
      const std::vector<Charge> before = placement.charges();
      double best_spread = budget;
      std::optional<std::vector<Charge>> best;
      VertexData<double> best_u;
      for (const auto& [plus, minus] : placement.nearest_pairs(V)) {
        std::vector<Charge> fewer;
        for (int i = 0; i < static_cast<int>(before.size()); ++i)
          if (i != plus && i != minus) fewer.push_back(before[static_cast<std::size_t>(i)]);
        placement.set_charges(fewer);
        VertexData<double> trial = u;
        for (const int i : {plus, minus}) {
          const Charge& c = before[static_cast<std::size_t>(i)];
          const VertexData<double>& g = response_at(c.vertex);
          for (int v = 0; v < mesh.nVertices(); ++v) trial[v] -= c.sign * (M_PI / 2) * g[v];
        }
        const double spread = placement.spread(trial);
        if (spread <= best_spread) best_spread = spread, best = std::move(fewer), best_u = std::move(trial);
      }
      placement.set_charges(best ? *best : before);
      if (!best) break;
      u = std::move(best_u);
      result.log_scale_spread = best_spread;
      ++result.removed_pairs;
    }
    while (result.log_scale_spread > options.max_log_scale_spread && result.added_pairs < options.max_refinement_rounds) {
      // Positive curvature where the metric shrinks most, negative where it grows most; the
      // second cone is chosen after the first so the two keep their distance.
      // Both in one region, which then keeps its balance.
      const int low = placement.extreme_allowed(u).first;
      if (low < 0) break;
      const int region = placement.region_of(low);
      placement.add_charge({low, +1, region});
      const int high = placement.extreme_allowed(u, region).second;
      if (high < 0 || !(u[high] > u[low])) {
        placement.remove_last_charges(1);
        break;
      }
      placement.add_charge({high, -1, region});
      VertexData<double> trial_u = scale.solve(placement.targets());
      const double spread = placement.spread(trial_u);
      if (!(spread < result.log_scale_spread)) {   // kept only while it helps
        placement.remove_last_charges(2);
        break;
      }
      result.log_scale_spread = spread;
      u = std::move(trial_u);
      ++result.added_pairs;
      if (progress) progress("cones: added a (3, 5) pair; log scale spread " + std::to_string(spread));
    }
  } catch (const NumericalError& e) {
    // The factor is only a measurement here: a mesh whose Laplacian is singular keeps its cone
    // set, and the pipeline's own flow reports the degeneracy with its full diagnosis.
    if (progress) progress(std::string("cones: distortion refinement skipped: ") + e.what());
  }
  result.spread_bound_met = result.log_scale_spread <= options.max_log_scale_spread;
  result.spec = placement.spec();
  // Σ_inside (4 − k) + Σ_boundary (2 − k) = 4χ holds by construction (field_valences; every
  // clean-up step keeps the total), and so does each region's between feature curves
  // (field_sector_valences; charges stay in their region): a failure is a bug.
  const ConeSet cones = resolve_cones(result.spec, mesh, V, feature);
  const GaussBonnet gb = gauss_bonnet(mesh, cones);
  if (!gb.ok())
    throw std::logic_error("internal error: automatic cones: the cone set prescribes " + std::to_string(gb.prescribed) +
                           " quarter turns of curvature, Gauss–Bonnet needs " + std::to_string(gb.required));
  try {
    require_region_gauss_bonnet(mesh, cones, feature);
  } catch (const InputError& e) {
    throw std::logic_error(std::string("internal error: automatic cones: ") + e.what());
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace rq
