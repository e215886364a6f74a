// The pipeline side of `ricciquad serve` (docs/cli.md): one served input, the cone sets the page
// sends, the quad pipeline run on them and the files the page downloads. Knows no HTTP.
#pragma once
#include <optional>
#include <string>

#include "ricciquad/cones/auto_cones.h"
#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/core/diagnostics.h"
#include "ricciquad/mesh/mesh.h"
#include "ricciquad/pipeline/load_input.h"
#include "ricciquad/pipeline/quad.h"

namespace rq::server {

/// The pipeline choices of the command line (--size / --faces, --align, --max-spread).
struct SessionSettings {
  double size = 0;   // quad edge in input units (0 = not given)
  int faces = 0;     // approximate quad count (0 = not given)
  AutoConeOptions auto_cones;   // its target_edge is set from size / faces
};

/// One served input and the last quad mesh computed on it. Cone specs here name vertices of the
/// served (validated) mesh, the numbering of the surface the page draws; only the exported spec
/// is in the file's numbering (or, for a domain spec, positions).
class EditorSession {
 public:
  /// `input` as load_input gave it for `input_path`, `initial` its cone spec (cone_spec_for):
  /// automatic cones are placed now, and the initial cones are resolved, so a bad spec is an
  /// InputError before anything is served.
  EditorSession(LoadedInput input, const ConeSpec& initial, std::string input_path, SessionSettings settings);

  /// {"name", "from_domain", "euler", "required" (4χ, units of π/2), "boundary" (0/1 per vertex),
  /// "scene" (the surface, html_scene_json), "cones" (the initial set), "settings"}.
  std::string input_json() const;

  /// The quad pipeline on `spec` (cached: the same spec is not recomputed) as {"ok": true, "quads",
  /// "singular", "cones", "gauss_bonnet", "holonomy" (before and after the seamless deformation),
  /// "summary", "seconds", "stages" (seconds per stage), "scene"}. Per edit the Ricci flow starts
  /// from the previous edit's metric and the Hausdorff distance is not measured (design §16).
  /// `progress` receives the stages. Throws InputError or NumericalError when a stage refuses.
  std::string compute_json(const ConeSpec& spec, const ProgressSink& progress);

  /// Automatic cones (place_cones at the settings' target size) as {"ok": true, "cones"}.
  std::string automatic_cones_json() const;

  /// The cone spec file for `spec`: a cone spec in the file's vertex numbering for a mesh; for a
  /// domain spec the served domain spec with its "cones" and "corners" replaced, which
  /// `ricciquad quad` runs as it is. Throws InputError when a cone is not a vertex of the mesh.
  std::string spec_file_text(const ConeSpec& spec) const;

  /// The quad mesh of `spec` (computed unless cached) in the format of `extension` (".obj", ".off",
  /// ".ply", ".msh", ".vtk", ".vtu" or ".inp"), through the library's writer.
  std::string mesh_file_text(const ConeSpec& spec, const std::string& extension, const ProgressSink& progress);

  /// The JSON report of `spec`'s quad mesh (quad_report_json; computed unless cached), with the
  /// Hausdorff distance measured now when it was not yet (measure_hausdorff).
  std::string report_text(const ConeSpec& spec, const ProgressSink& progress);

  /// The served file's name without folder and extension, for download names.
  std::string stem() const;

  /// Whether the served input is a planar domain spec.
  bool from_domain() const { return input_.from_domain; }

 private:
  QuadResult& result_for(const ConeSpec& spec, const ProgressSink& progress);
  ConeSpec automatic_cones() const;   // place_cones at the settings' target size (served vertices)
  QuadOptions quad_options(const ProgressSink& progress) const;

  LoadedInput input_;
  std::string input_path_;
  SessionSettings settings_;
  Mesh mesh_;
  ConeSet initial_;
  std::string last_key_;
  std::optional<QuadResult> last_;
  /// The last metric's log scales when it lives on the input triangulation (no refinement or
  /// flips): the next edit's Ricci flow starts there. Empty: from u = 0.
  VertexData<double> warm_start_;
};

}  // namespace rq::server
