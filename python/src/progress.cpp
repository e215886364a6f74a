// Progress callbacks from Python (docs/design.md §15).
#include <nanobind/stl/string.h>

#include <memory>

#include "bindings.h"

namespace rq::python {

ProgressSink python_progress(const nb::object& callback) {
  if (callback.is_none()) return {};
  // The sink is copied by stages running without the GIL: share one reference whose last owner
  // takes the GIL to release it, so no copy touches Python's reference counts.
  std::shared_ptr<nb::object> shared(new nb::object(callback), [](nb::object* object) {
    nb::gil_scoped_acquire gil;
    delete object;
  });
  return [shared](const std::string& line) {
    nb::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw nb::python_error();
    (*shared)(line);
  };
}

}  // namespace rq::python
