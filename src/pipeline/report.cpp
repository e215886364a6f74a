// The flatten report as JSON (docs/formats.md; keys are only ever added).
#include "ricciquad/pipeline/report.h"

#include <map>
#include <sstream>

#include "json_support.h"

namespace rq {
namespace {

nlohmann::json cones_json(const FlattenResult& r) {
  nlohmann::json cones = nlohmann::json::array();
  for (const Cone& c : r.cones.cones) {
    const Eigen::Vector3d p = r.V.row(c.vertex).transpose();
    cones.push_back({{"vertex", c.vertex}, {"valence", c.valence}, {"position", {p.x(), p.y(), p.z()}},
                     {"boundary", c.boundary}});
  }
  return cones;
}


/// Segments and chains of the written layout, with the before (and, when seamless, after) maxima.
nlohmann::json holonomy_json(const FlattenResult& r) {
  const Holonomy& h = r.seamless ? r.holonomy_after : r.holonomy;
  nlohmann::json segments = nlohmann::json::array(), chains = nlohmann::json::array();
  for (const CutSegment& s : h.segments)
    segments.push_back({{"rotation", s.rotation},
                        {"rotation_error", s.rotation_error},
                        {"translation", {s.translation.x(), s.translation.y()}},
                        {"edges", s.halfedges.size()}});
  for (const BoundaryChain& c : h.chains)
    chains.push_back({{"direction", c.direction}, {"alignment_error", c.alignment_error}, {"edges", c.halfedges.size()}});
  nlohmann::json out = {{"rotation_error_before", r.holonomy.max_rotation_error},
                        {"alignment_error_before", r.holonomy.max_alignment_error},
                        {"segments", segments},
                        {"chains", chains}};
  if (r.seamless) {
    out["rotation_error_after"] = r.holonomy_after.max_rotation_error;
    out["alignment_error_after"] = r.holonomy_after.max_alignment_error;
  }
  return out;
}

nlohmann::json seconds_json(const std::vector<std::pair<std::string, double>>& stages, double total) {
  nlohmann::json seconds = nlohmann::json::object();
  for (const auto& [stage, s] : stages) seconds[stage] = s;
  seconds["total"] = total;
  return seconds;
}

nlohmann::json histogram_json(const std::map<int, int>& histogram) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [valence, count] : histogram) out[std::to_string(valence)] = count;
  return out;
}

/// The --remesh line of the summaries ("" when the input was not remeshed).
std::string remesh_text(const FlattenResult& r) {
  if (!r.remesh) return "";
  const RemeshSummary& m = *r.remesh;
  std::ostringstream out;
  out << "remeshed the input: " << m.vertices_before << " vertices, " << m.faces_before << " faces -> "
      << m.vertices_after << " vertices, " << m.faces_after << " faces (edge length " << m.target_length << ", "
      << m.sharp_edges << " sharp edges kept)\n";
  return out.str();
}

/// The summary line of the feature curves, empty without any.
std::string features_text(const FlattenResult& r) {
  if (r.features.empty()) return "";
  std::ostringstream out;
  out << "features: " << r.features.edges.size() << " feature edges, " << r.cones.sectors.size()
      << " sectors at their vertices\n";
  return out.str();
}

nlohmann::json flatten_report(const FlattenResult& r) {
  const ConeMetric& m = r.metric;
  nlohmann::json report = {
      {"input", topology_json(r.input)},
      {"output", {{"vertices", r.V.rows()}, {"faces", r.F.rows()}, {"refinement_vertices", r.refinement_vertices},
                  {"refinement_rounds", r.refinement_rounds}}},
      {"layout", r.layout},
      {"cones", cones_json(r)},
      {"cones_source", r.cones_source},
      {"features", {{"edges", r.features.edges.size()}, {"sectors", r.cones.sectors.size()}}},
      {"gauss_bonnet", {{"prescribed", r.gauss_bonnet.prescribed}, {"required", r.gauss_bonnet.required},
                        {"ok", r.gauss_bonnet.ok()}, {"unit", "pi/2"}}},
      {"conformal", {{"iterations", m.iterations}, {"flips", m.flips}, {"max_angle_error", m.max_angle_error},
                     {"gauss_bonnet_defect", m.gauss_bonnet_defect},
                     {"tolerance", r.flow_tolerance},
                     {"seconds", m.seconds}, {"residual_history", m.residual_history}}},
      {"holonomy", holonomy_json(r)},
      {"seconds", seconds_json(r.seconds, r.total_seconds)},
      {"warnings", r.warnings.messages}};
  if (r.auto_cones) report["auto_cones"] = auto_cones_json(*r.auto_cones);
  if (r.remesh)
    report["remesh"] = {{"target_length", r.remesh->target_length}, {"vertices_before", r.remesh->vertices_before},
                        {"faces_before", r.remesh->faces_before},     {"vertices_after", r.remesh->vertices_after},
                        {"faces_after", r.remesh->faces_after},       {"sharp_edges", r.remesh->sharp_edges},
                        {"fixed_vertices", r.remesh->fixed_vertices}, {"seconds", r.remesh->seconds}};
  if (r.seamless) {
    const SeamlessMetric& s = r.seamless_metric;
    report["seamless"] = {{"inverted_triangles", r.distortion.inverted},
                          {"iterations", s.iterations},
                          {"flips", static_cast<int>(s.flips.flips.size())},
                          {"handle_loops", s.handle_loops},
                          {"boundary_paths", s.boundary_paths},
                          {"feature_paths", s.feature_paths},
                          {"dependent_loops", s.dependent_loops},
                          {"holonomy_source", r.holonomy_source},
                          {"max_constraint_error", s.max_constraint_error},
                          {"residual_history", s.residual_history},
                          {"seconds", s.seconds}};
    report["distortion"] = {{"mean", r.distortion.mean}, {"max", r.distortion.max},
                            {"degenerate", r.distortion.degenerate}, {"measure", "sigma1/sigma2"}};
  }
  return report;
}

double stage_seconds(const QuadResult& r, const std::string& stage) {
  for (const auto& [name, s] : r.seconds)
    if (name == stage) return s;
  return 0;
}

nlohmann::json quad_mesh_json(const QuadResult& r) {
  const QuadQuality& q = r.quality;
  std::map<int, int> interior, boundary;   // irregular valences (quads at the vertex) only
  for (const auto& [edges, count] : q.interior_valence)
    if (edges != 4) interior[edges] = count;
  for (const auto& [edges, count] : q.boundary_valence)
    if (edges != 3) boundary[edges - 1] = count;   // a boundary vertex with k quads has k + 1 edges
  return {{"vertices", r.topology.vertices},
          {"faces", r.topology.faces},
          {"singularities", histogram_json(interior)},
          {"boundary_singularities", histogram_json(boundary)},
          {"min_scaled_jacobian", q.min_scaled_jacobian},
          {"mean_scaled_jacobian", q.mean_scaled_jacobian},
          {"inverted", q.inverted},
          {"angle_deviation", {{"mean", q.mean_angle_deviation}, {"max", q.max_angle_deviation}, {"unit", "degrees"}}},
          {"edge_ratio", {{"mean", q.mean_edge_ratio}, {"max", q.max_edge_ratio}}},
          {"valence_interior", histogram_json(q.interior_valence)},
          {"valence_boundary", histogram_json(q.boundary_valence)},
          {"euler", r.topology.euler},
          {"boundary_loops", r.topology.boundary_loops},
          {"conforming", r.topology.conforming}};
}

}  // namespace

std::string flatten_report_json(const FlattenResult& r) {
  nlohmann::json report = flatten_report(r);
  require_finite_json(report, "report");
  return report.dump(2);
}

std::string quad_report_json(const QuadResult& r) {
  nlohmann::json report = flatten_report(r.flat);
  for (const std::string& w : r.warnings.messages) report["warnings"].push_back(w);
  const Skeleton& s = r.skeleton;
  report["skeleton"] = {{"patches", s.patches.size()}, {"arcs", s.arcs.size()}, {"nodes", s.nodes.size()},
                        {"t_junctions", s.t_junctions}, {"critical_arcs", s.critical_arcs}, {"prongs", s.prongs},
                        {"merged_nodes", s.merged_nodes}, {"duplicate_arcs", s.duplicate_arcs},
                        {"seeds", s.seeds}};
  const Quantization& q = r.quantization;
  report["quantization"] = {{"target_size", q.target_size},
                            {"target_size_input_units", q.target_size / r.uv_per_input_unit},
                            {"objective", q.objective},
                            {"max_relative_error", q.max_relative_error},
                            {"proven_optimal", q.proven_optimal},
                            {"collapsed_patches", q.collapsed_patches},
                            {"density_raise", r.density_raise},
                            {"inverted_at_requested_size", r.inverted_at_requested_size},
                            {"seconds", stage_seconds(r, "quantize")}};
  report["quad_mesh"] = quad_mesh_json(r);
  report["integer_map"] = {{"grids", r.quads.grids.size()}, {"transitions", r.transitions.size()}};
  report["untangle"] = {{"inverted_before", r.untangling.inverted_before},
                        {"inverted_after", r.untangling.inverted_after},
                        {"target_jacobian", UntangleOptions().target_jacobian},
                        {"below_target_before", r.untangling.below_target_before},
                        {"below_target_after", r.untangling.below_target_after},
                        {"moved_vertices", r.untangling.moved_vertices}};
  report["hausdorff"] = nullptr;   // not measured (QuadOptions::hausdorff)
  if (const std::optional<Hausdorff>& h = r.hausdorff)
    report["hausdorff"] = {{"one_sided_to_input", h->a_to_b},
                           {"one_sided_from_input", h->b_to_a},
                           {"symmetric", h->symmetric},
                           {"percent_of_diagonal", h->symmetric_percent},
                           {"diagonal", h->diagonal_b}};
  report["seconds"] = seconds_json(r.seconds, r.total_seconds);
  require_finite_json(report, "report");
  return report.dump(2);
}

std::string quad_summary_text(const QuadResult& r) {
  std::ostringstream out;
  out << remesh_text(r.flat) << features_text(r.flat) << "skeleton: " << r.skeleton.patches.size() << " patches, " << r.skeleton.arcs.size() << " arcs, "
      << r.skeleton.t_junctions << " T-junctions, " << r.skeleton.critical_arcs << " critical arcs\n"
      << "quantization: target size " << r.quantization.target_size / r.uv_per_input_unit
      << " (input units), max relative error " << r.quantization.max_relative_error
      << (r.quantization.proven_optimal ? ", proven optimal" : ", not proven optimal") << "\n"
      << "quad mesh: " << r.quads.Q.rows() << " quads, " << r.topology.vertices << " vertices, "
      << r.quads.singular_vertices.size() << " singular; scaled Jacobian min " << r.quality.min_scaled_jacobian
      << " mean " << r.quality.mean_scaled_jacobian << "; Hausdorff ";
  if (r.hausdorff) out << r.hausdorff->symmetric_percent << "% of the diagonal\n";
  else out << "not measured\n";
  out << "total " << r.total_seconds << " s\n";
  return out.str();
}

std::string flatten_summary_text(const FlattenResult& r) {
  std::ostringstream out;
  out << remesh_text(r) << "flattened " << r.V.rows() << " vertices, " << r.F.rows() << " faces (" << r.refinement_vertices
      << " added by refinement), " << r.cones.cones.size() << " cones\n";
  out << features_text(r) << "conformal: " << r.metric.iterations << " Newton iterations, max angle error " << r.metric.max_angle_error
      << ", " << r.metric.seconds << " s\n"
      << "holonomy: " << r.holonomy.segments.size() << " cut segments, max rotation error "
      << r.holonomy.max_rotation_error << "; " << r.holonomy.chains.size() << " boundary chains, max alignment error "
      << r.holonomy.max_alignment_error << "\n";
  if (r.seamless)
    out << "seamless: " << r.seamless_metric.iterations << " Newton iterations; after: max rotation error "
        << r.holonomy_after.max_rotation_error << ", max alignment error " << r.holonomy_after.max_alignment_error
        << "; " << r.distortion.inverted << " inverted triangles, conformal distortion mean " << r.distortion.mean
        << " max " << r.distortion.max << "\n";
  out << "total " << r.total_seconds << " s\n";
  return out.str();
}

}  // namespace rq
