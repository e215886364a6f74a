// The flatten report as JSON (DESIGN.md §4 stable keys; keys are only ever added).
#include "ricciquad/pipeline/report.h"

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

}  // namespace

std::string flatten_report_json(const FlattenResult& r) {
  nlohmann::json seconds = nlohmann::json::object();
  for (const auto& [stage, s] : r.seconds) seconds[stage] = s;
  seconds["total"] = r.total_seconds;
  const ConeMetric& m = r.metric;
  nlohmann::json report = {
      {"input", topology_json(r.input)},
      {"output", {{"vertices", r.V.rows()}, {"faces", r.F.rows()}, {"refinement_vertices", r.refinement_vertices},
                  {"refinement_rounds", r.refinement_rounds}}},
      {"layout", r.layout},
      {"cones", cones_json(r)},
      {"gauss_bonnet", {{"prescribed", r.gauss_bonnet.prescribed}, {"required", r.gauss_bonnet.required},
                        {"ok", r.gauss_bonnet.ok()}, {"unit", "pi/2"}}},
      {"conformal", {{"iterations", m.iterations}, {"flips", m.flips}, {"max_angle_error", m.max_angle_error},
                     {"gauss_bonnet_defect", m.gauss_bonnet_defect},
                     {"tolerance", r.flow_tolerance},
                     {"seconds", m.seconds}, {"residual_history", m.residual_history}}},
      {"holonomy", holonomy_json(r)},
      {"seconds", seconds},
      {"warnings", r.warnings.messages}};
  if (r.seamless) {
    const SeamlessMetric& s = r.seamless_metric;
    report["seamless"] = {{"inverted_triangles", r.distortion.inverted},
                          {"iterations", s.iterations},
                          {"handle_loops", s.handle_loops},
                          {"boundary_paths", s.boundary_paths},
                          {"max_constraint_error", s.max_constraint_error},
                          {"residual_history", s.residual_history},
                          {"seconds", s.seconds}};
    report["distortion"] = {{"mean", r.distortion.mean}, {"max", r.distortion.max},
                            {"degenerate", r.distortion.degenerate}, {"measure", "sigma1/sigma2"}};
  }
  require_finite_json(report, "report");
  return report.dump(2);
}

std::string flatten_summary_text(const FlattenResult& r) {
  std::ostringstream out;
  out << "flattened " << r.V.rows() << " vertices, " << r.F.rows() << " faces (" << r.refinement_vertices
      << " added by refinement), " << r.cones.cones.size() << " cones\n"
      << "conformal: " << r.metric.iterations << " Newton iterations, max angle error " << r.metric.max_angle_error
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
