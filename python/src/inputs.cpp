// Input: what the pipeline runs on, from arrays, a mesh file or a domain spec (docs/design.md §2, §15).
#include <nanobind/eigen/dense.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "bindings.h"
#include "ricciquad/core/error.h"
#include "ricciquad/pipeline/load_input.h"

namespace rq::python {

PolygonSoup soup_of(const Eigen::MatrixXd& V, const Eigen::VectorXi& offsets, const Eigen::VectorXi& indices) {
  if (V.cols() != 3) throw InputError("vertices must be an n×3 array, got " + std::to_string(V.cols()) + " columns");
  if (offsets.size() < 1 || offsets[0] != 0 || offsets[offsets.size() - 1] != indices.size())
    throw InputError("face offsets must start at 0 and end at the number of face indices");
  PolygonSoup soup;
  soup.V = V;
  soup.faces.resize(static_cast<std::size_t>(offsets.size() - 1));
  for (Eigen::Index f = 0; f + 1 < offsets.size(); ++f) {
    if (offsets[f + 1] < offsets[f]) throw InputError("face offsets must not decrease");
    soup.faces[static_cast<std::size_t>(f)].assign(indices.data() + offsets[f], indices.data() + offsets[f + 1]);
  }
  return soup;
}

void bind_inputs(nb::module_& m) {
  nb::class_<LoadedInput>(m, "Input", "A validated triangle mesh or a triangulated planar domain, with its cones.")
      .def_ro("V", &LoadedInput::V, "#V×3 vertex positions of the validated mesh")
      .def_ro("F", &LoadedInput::F, "#F×3 triangles, consistently oriented")
      .def_ro("input_vertex", &LoadedInput::input_vertex, "for each vertex, its index in the arrays or file as given")
      .def_ro("from_domain", &LoadedInput::from_domain)
      .def_prop_ro("warnings", [](const LoadedInput& input) { return input.warnings.messages; });

  m.def(
      "load_arrays",
      [](const Eigen::MatrixXd& V, const Eigen::VectorXi& offsets, const Eigen::VectorXi& indices) {
        const PolygonSoup soup = soup_of(V, offsets, indices);
        nb::gil_scoped_release release;
        return load_soup(soup);
      },
      "V"_a, "offsets"_a, "indices"_a, "Validates polygons (welds, orients, triangulates) into an Input.");
  m.def(
      "load_file",
      [](const std::string& path, const nb::object& progress) {
        const ProgressSink sink = python_progress(progress);
        nb::gil_scoped_release release;
        return load_input(path, sink);
      },
      "path"_a, "progress"_a.none() = nb::none(), "Reads a mesh file (.obj .off .ply .stl) or a domain spec (.json).");
  m.def(
      "load_domain_json",
      [](const std::string& json_text, const nb::object& progress) {
        const ProgressSink sink = python_progress(progress);
        const DomainSpec spec = parse_domain_spec(json_text, "(dict)");
        nb::gil_scoped_release release;
        return load_domain(spec, sink);
      },
      "json_text"_a, "progress"_a.none() = nb::none(), "Triangulates a planar domain spec given as JSON text.");
}

}  // namespace rq::python
