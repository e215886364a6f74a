// The editor's pipeline calls: resolve and check the page's cones, run quad_pipeline, export.
#include "editor_session.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "editor_files.h"
#include "ricciquad/pipeline/place_cones.h"
#include "ricciquad/pipeline/report.h"
#include "ricciquad/render/scene_of.h"
#include "ricciquad/viewer/html_view.h"

namespace rq::server {

namespace {

/// The cones of a resolved set as [{"vertex", "valence", "boundary"}] (vertices of the served mesh).
nlohmann::json cones_json(const ConeSet& cones) {
  nlohmann::json out = nlohmann::json::array();
  for (const Cone& c : cones.cones) out.push_back({{"vertex", c.vertex}, {"valence", c.valence}, {"boundary", c.boundary}});
  return out;
}

/// The scene JSON with every layer shown (the page has its own switches).
std::string scene_json(const Scene& scene) { return html_scene_json(scene, SceneLayers{}); }

nlohmann::json gauss_bonnet_json(const GaussBonnet& gb) {
  return {{"prescribed", gb.prescribed}, {"required", gb.required}, {"ok", gb.ok()}};
}

/// The holonomy the seamless deformation started from and reached (radians; report key `holonomy`).
nlohmann::json holonomy_json(const FlattenResult& flat) {
  return {{"rotation_error_before", flat.holonomy.max_rotation_error},
          {"alignment_error_before", flat.holonomy.max_alignment_error},
          {"rotation_error_after", flat.holonomy_after.max_rotation_error},
          {"alignment_error_after", flat.holonomy_after.max_alignment_error}};
}

/// The stages' wall times as {stage: seconds} (the report's `seconds` without its total).
nlohmann::json stage_seconds_json(const std::vector<std::pair<std::string, double>>& seconds) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [stage, s] : seconds) out[stage] = s;
  return out;
}

/// `object` as JSON text with "scene": scene_json(scene) spliced in as its last member (the scene
/// is large and already JSON text: it is not parsed again).
std::string with_scene(const nlohmann::json& object, const Scene& scene) {
  std::string text = object.dump();
  text.pop_back();
  return text + ",\"scene\":" + scene_json(scene) + "}";
}

}  // namespace

EditorSession::EditorSession(LoadedInput input, const ConeSpec& initial, std::string input_path, SessionSettings settings)
    : input_(std::move(input)),
      input_path_(std::move(input_path)),
      settings_(std::move(settings)),
      mesh_(static_cast<int>(input_.V.rows()), input_.F) {
  initial_ = resolve_cones(initial.automatic ? automatic_cones() : initial, mesh_, input_.V);
}

std::string EditorSession::input_json() const {
  nlohmann::json boundary = nlohmann::json::array();
  for (int v = 0; v < mesh_.nVertices(); ++v) boundary.push_back(mesh_.isBoundary(Vertex{v}) ? 1 : 0);
  const int euler = topology(mesh_, input_.V).euler;
  nlohmann::json info = {{"name", std::filesystem::path(input_path_).filename().string()},
                         {"from_domain", input_.from_domain},
                         {"euler", euler},
                         {"required", 4 * euler},
                         {"boundary", boundary},
                         {"cones", cones_json(initial_)},
                         {"settings", {{"size", settings_.size}, {"faces", settings_.faces}}}};
  Scene surface;
  surface.V = input_.V;
  surface.F = input_.F;
  return with_scene(info, surface);
}

QuadOptions EditorSession::quad_options(const ProgressSink& progress) const {
  QuadOptions options;
  options.size = settings_.size;
  options.faces = settings_.faces;
  options.flatten.auto_cones = settings_.auto_cones;
  options.flatten.progress = progress;
  options.flatten.initial_u = warm_start_;
  options.hausdorff = false;   // measured for an exported report only (report_text)
  return options;
}

QuadResult& EditorSession::result_for(const ConeSpec& spec, const ProgressSink& progress) {
  const std::string key = cone_spec_json(spec);
  if (last_ && key == last_key_) return *last_;
  last_.reset();   // a failure below must not leave the previous result under the new key
  last_ = quad_pipeline(input_, spec, quad_options(progress));
  last_key_ = key;
  const FlattenResult& flat = last_->flat;
  const bool on_input = flat.refinement_vertices == 0 && flat.retriangulation.ricci.flips.empty();
  warm_start_ = on_input ? flat.metric.u : VertexData<double>{};
  return *last_;
}

std::string EditorSession::compute_json(const ConeSpec& spec, const ProgressSink& progress) {
  const QuadResult& r = result_for(spec, progress);
  nlohmann::json reply = {{"ok", true},
                          {"quads", r.quads.Q.rows()},
                          {"singular", r.quads.singular_vertices.size()},
                          {"cones", cones_json(r.flat.cones)},
                          {"gauss_bonnet", gauss_bonnet_json(r.flat.gauss_bonnet)},
                          {"holonomy", holonomy_json(r.flat)},
                          {"summary", quad_summary_text(r)},
                          {"seconds", r.total_seconds},
                          {"stages", stage_seconds_json(r.seconds)}};
  return with_scene(reply, scene_of(r));
}

ConeSpec EditorSession::automatic_cones() const {
  PlaceConesOptions options;
  options.size = settings_.size;
  options.faces = settings_.faces;
  options.auto_cones = settings_.auto_cones;
  return place_cones(input_, options).cones.spec;
}

std::string EditorSession::automatic_cones_json() const {
  return nlohmann::json{{"ok", true}, {"cones", cones_json(resolve_cones(automatic_cones(), mesh_, input_.V))}}.dump();
}

std::string EditorSession::spec_file_text(const ConeSpec& spec) const {
  const ConeSet resolved = resolve_cones(spec, mesh_, input_.V);
  if (!input_.from_domain) return cone_spec_json(file_cone_spec(input_, resolved)) + "\n";
  return domain_spec_with_cones(input_path_, input_, resolved) + "\n";
}

std::string EditorSession::mesh_file_text(const ConeSpec& spec, const std::string& extension,
                                          const ProgressSink& progress) {
  return quad_mesh_text(result_for(spec, progress), extension);
}

std::string EditorSession::report_text(const ConeSpec& spec, const ProgressSink& progress) {
  QuadResult& result = result_for(spec, progress);
  measure_hausdorff(result, input_);
  return quad_report_json(result) + "\n";
}

std::string EditorSession::stem() const { return std::filesystem::path(input_path_).stem().string(); }

}  // namespace rq::server
