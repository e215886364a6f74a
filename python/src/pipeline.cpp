// The pipeline's commands for Python: the CLI's info, cones, flatten and quad on an Input, and the
// mesh readers and writers (docs/design.md §15). Each releases the GIL while it computes and
// returns numpy arrays and the CLI's JSON report as text.
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <optional>
#include <stdexcept>

#include "bindings.h"
#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/core/error.h"
#include "ricciquad/io/read_mesh.h"
#include "ricciquad/io/write_mesh.h"
#include "ricciquad/pipeline/mesh_info.h"
#include "ricciquad/pipeline/place_cones.h"
#include "ricciquad/pipeline/quad.h"
#include "ricciquad/pipeline/report.h"
#ifdef RQ_PYTHON_PICTURES
#include "ricciquad/render/surface_sketch.h"
#endif

namespace rq::python {
namespace {

/// The cones to flatten with: `kind` "default" (a domain's own, else automatic), "auto", "none",
/// "path" (a cone file) or "json" (cone-spec JSON text, vertex indices of the arrays as given).
ConeSpec cone_spec_of(const LoadedInput& input, const std::string& kind, const std::string& value) {
  if (kind == "default") return cone_spec_for(input, "");
  if (kind == "auto" || kind == "none") return cone_spec_for(input, kind);
  if (kind == "path") return cone_spec_for(input, value);
  if (kind == "json") {
    if (input.from_domain)
      throw InputError("cones: the domain spec already carries its cones; pass cones=None or put them in the domain spec");
    ConeSpec spec = reindexed_cone_spec(input, parse_cone_spec(value, "(dict)"), "cones");
    spec.source = "python";
    return spec;
  }
  // python/ricciquad/__init__.py passes one of the kinds above: anything else is a bug.
  throw std::logic_error("cones: unknown cone argument kind " + kind);
}

/// `features` as the Python module passes it: a dihedral threshold in degrees, or 0 for none.
FeatureRequest feature_request(double feature_angle) {
  FeatureRequest request;
  if (feature_angle > 0) {
    request.mode = FeatureRequest::Mode::Angle;
    request.angle_degrees = feature_angle;
  }
  return request;
}

AutoConeOptions auto_cone_options(bool align_curvature, double max_spread, const ProgressSink& progress) {
  AutoConeOptions options;
  options.align_curvature = align_curvature;
  if (max_spread > 0) options.max_log_scale_spread = max_spread;
  options.progress = progress;
  return options;
}

nb::tuple read_mesh_arrays(const std::string& path) {
  PolygonSoup soup;
  {
    nb::gil_scoped_release release;
    soup = read_mesh(path);
  }
  Eigen::VectorXi offsets(static_cast<Eigen::Index>(soup.faces.size() + 1));
  offsets[0] = 0;
  for (std::size_t f = 0; f < soup.faces.size(); ++f)
    offsets[static_cast<Eigen::Index>(f + 1)] = offsets[static_cast<Eigen::Index>(f)] + static_cast<int>(soup.faces[f].size());
  Eigen::VectorXi indices(offsets[offsets.size() - 1]);
  for (std::size_t f = 0; f < soup.faces.size(); ++f)
    std::copy(soup.faces[f].begin(), soup.faces[f].end(), indices.data() + offsets[static_cast<Eigen::Index>(f)]);
  return nb::make_tuple(soup.V, offsets, indices, soup.warnings.messages);
}

nb::dict flatten_arrays(const LoadedInput& input, const std::string& cones_kind, const std::string& cones_value,
                        const std::string& layout, double size, int faces, bool align_curvature, double max_spread,
                        double feature_angle, const nb::object& progress) {
  FlattenOptions options;
  options.layout = layout;
  options.features = feature_request(feature_angle);
  options.progress = python_progress(progress);
  options.auto_cones = auto_cone_options(align_curvature, max_spread, options.progress);
  std::optional<FlattenResult> result;
  std::string report, summary;
  {
    nb::gil_scoped_release release;
    options.auto_cones.target_edge = size > 0 || faces > 0 ? target_quad_edge(input.V, input.F, size, faces) : 0;
    result = flatten(input, cone_spec_of(input, cones_kind, cones_value), options);
    report = flatten_report_json(*result);
    summary = flatten_summary_text(*result);
  }
  nb::dict out;
  out["V"] = nb::cast(result->V, nb::rv_policy::copy);
  out["F"] = nb::cast(result->F, nb::rv_policy::copy);
  out["uv"] = nb::cast(result->uv, nb::rv_policy::copy);
  out["report"] = nb::cast(report, nb::rv_policy::copy);
  out["summary"] = nb::cast(summary, nb::rv_policy::copy);
  out["warnings"] = nb::cast(result->warnings.messages, nb::rv_policy::copy);
  return out;
}

nb::dict quad_arrays(const LoadedInput& input, const std::string& cones_kind, const std::string& cones_value,
                     double size, int faces, bool align_curvature, double max_spread, double feature_angle,
                     const nb::object& progress) {
  QuadOptions options;
  options.size = size;
  options.faces = faces;
  options.flatten.features = feature_request(feature_angle);
  options.flatten.progress = python_progress(progress);
  options.flatten.auto_cones = auto_cone_options(align_curvature, max_spread, options.flatten.progress);
  std::optional<QuadResult> result;
  std::string report, summary;
  std::vector<Eigen::MatrixXd> skeleton;
  {
    nb::gil_scoped_release release;
    result = quad_pipeline(input, cone_spec_of(input, cones_kind, cones_value), options);
    report = quad_report_json(*result);
    summary = quad_summary_text(*result);
    skeleton = skeleton_polylines(result->skeleton, result->flat.V);
  }
  nb::dict out;
  out["V"] = nb::cast(result->quads.V, nb::rv_policy::copy);
  out["Q"] = nb::cast(result->quads.Q, nb::rv_policy::copy);
  out["singular"] = nb::cast(result->quads.singular_vertices, nb::rv_policy::copy);
  out["skeleton"] = nb::cast(skeleton, nb::rv_policy::copy);
  out["report"] = nb::cast(report, nb::rv_policy::copy);
  out["summary"] = nb::cast(summary, nb::rv_policy::copy);
  out["warnings"] = nb::cast(result->warnings.messages, nb::rv_policy::copy);
  return out;
}

}  // namespace

void bind_pipeline(nb::module_& m) {
  m.def("read_mesh", &read_mesh_arrays, "path"_a,
        "Reads .obj .off .ply .stl as written: (V, offsets, indices, warnings); no validation.");
  m.def(
      "write_mesh",
      [](const std::string& path, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
        nb::gil_scoped_release release;
        write_mesh(path, V, F);
      },
      "path"_a, "V"_a, "F"_a, "Writes triangles or quads by extension, atomically.");
  m.def(
      "info",
      [](const Eigen::MatrixXd& V, const Eigen::VectorXi& offsets, const Eigen::VectorXi& indices) {
        const PolygonSoup soup = soup_of(V, offsets, indices);
        nb::gil_scoped_release release;
        return mesh_info_json(mesh_info(soup));
      },
      "V"_a, "offsets"_a, "indices"_a, "The info command's JSON report of polygons as given.");
  m.def(
      "cones",
      [](const LoadedInput& input, double size, int faces, bool align_curvature, double max_spread,
         double feature_angle, const nb::object& progress) {
        PlaceConesOptions options;
        options.size = size;
        options.faces = faces;
        options.features = feature_request(feature_angle);
        options.auto_cones = auto_cone_options(align_curvature, max_spread, python_progress(progress));
        nb::gil_scoped_release release;
        return cone_spec_json(place_cones(input, options).file_spec);
      },
      "input"_a, "size"_a, "faces"_a, "align_curvature"_a, "max_spread"_a, "feature_angle"_a, "progress"_a.none(),
      "Automatic cones as cone-spec JSON text (vertex indices of the input as given).");
  m.def("flatten", &flatten_arrays, "input"_a, "cones_kind"_a, "cones_value"_a, "layout"_a, "size"_a, "faces"_a,
        "align_curvature"_a, "max_spread"_a, "feature_angle"_a, "progress"_a.none(),
        "The flatten pipeline: dict with V, F, per-corner uv, report (JSON text), summary, warnings.");
  m.def("quad", &quad_arrays, "input"_a, "cones_kind"_a, "cones_value"_a, "size"_a, "faces"_a,
        "align_curvature"_a, "max_spread"_a, "feature_angle"_a, "progress"_a.none(),
        "The quad pipeline: dict with V, Q, singular, skeleton, report (JSON text), summary, warnings.");
#ifdef RQ_PYTHON_PICTURES
  m.def(
      "sketch_png",
      [](const std::string& path, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const std::vector<int>& marked,
         int width) {
        nb::gil_scoped_release release;
        write_surface_sketch_png(V, F, marked, path, width);
      },
      "path"_a, "V"_a, "F"_a, "marked"_a, "width"_a, "A shaded PNG sketch of triangles or quads, marked vertices in red.");
#endif
}

}  // namespace rq::python
