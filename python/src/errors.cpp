// ricciquad's error types as Python exceptions (docs/design.md §12, §15).
#include "bindings.h"
#include "ricciquad/core/error.h"

namespace rq::python {

void bind_errors(nb::module_& m) {
  // nanobind tries the most recently registered translator first: the subclasses after the base.
  // The module's attributes keep the types alive.
  nb::exception<rq::Error> error(m, "Error", PyExc_RuntimeError);
  nb::exception<rq::InputError>(m, "InputError", error);
  nb::exception<rq::NumericalError>(m, "NumericalError", error);
}

}  // namespace rq::python
