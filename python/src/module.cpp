// The Python module ricciquad._core (docs/design.md §15): bindings of the core library only; the
// public API, its argument checks and result types are python/ricciquad/__init__.py.
#include "bindings.h"

NB_MODULE(_core, m) {
  m.doc() = "ricciquad's C++ pipeline; use the package ricciquad, not this module.";
  rq::python::bind_errors(m);
  rq::python::bind_inputs(m);
  rq::python::bind_pipeline(m);
}
