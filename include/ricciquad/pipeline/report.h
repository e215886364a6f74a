// The flatten report (DESIGN.md §4 stable keys) as JSON text.
#pragma once
#include <string>

#include "ricciquad/pipeline/flatten.h"

namespace rq {

/// JSON report with keys input, cones, gauss_bonnet, conformal, holonomy, seconds; throws
/// NumericalError naming the key when a value is not finite (so no NaN is ever written).
std::string flatten_report_json(const FlattenResult& result);

/// A few lines for the terminal: sizes, Ricci flow convergence, holonomy errors, time.
std::string flatten_summary_text(const FlattenResult& result);

}  // namespace rq
