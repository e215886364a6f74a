// Shared pieces of the Python module ricciquad._core (docs/design.md §15).
#pragma once
#include <nanobind/nanobind.h>

#include <Eigen/Core>
#include <string>

#include "ricciquad/core/diagnostics.h"
#include "ricciquad/io/polygon_soup.h"

namespace rq::python {

namespace nb = nanobind;
using namespace nanobind::literals;

/// Registers ricciquad.Error and its subclasses InputError and NumericalError, which carry the
/// messages the CLI prints; any other C++ exception reaches Python as RuntimeError (a bug).
void bind_errors(nb::module_& m);

/// Binds Input (a validated mesh or a triangulated domain, with its cones) and its loaders.
void bind_inputs(nb::module_& m);

/// Binds read_mesh, write_mesh, info, cones, flatten, quad and (when built with cairo) sketch_png.
void bind_pipeline(nb::module_& m);

/// The polygon soup of positions V (#V×3) and faces given as `indices` split at `offsets`
/// (#faces+1, offsets[0] = 0, non-decreasing, ending at the size of indices); throws InputError
/// when the offsets do not describe such a split.
PolygonSoup soup_of(const Eigen::MatrixXd& V, const Eigen::VectorXi& offsets, const Eigen::VectorXi& indices);

/// A progress sink calling `callback(line)` with the GIL held, or none when callback is None.
/// Safe to copy and call from code that released the GIL; a Ctrl-C or an exception raised by
/// the callback stops the computation and reaches the caller.
ProgressSink python_progress(const nb::object& callback);

}  // namespace rq::python
