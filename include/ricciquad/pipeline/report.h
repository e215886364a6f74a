// The flatten report (docs/formats.md) as JSON text.
#pragma once
#include <string>

#include "ricciquad/pipeline/flatten.h"
#include "ricciquad/pipeline/quad.h"

namespace rq {

/// JSON report with keys input, cones, gauss_bonnet, conformal, holonomy, seconds; throws
/// NumericalError naming the key when a value is not finite (so no NaN is ever written).
std::string flatten_report_json(const FlattenResult& result);

/// A few lines for the terminal: sizes, Ricci flow convergence, holonomy errors, time.
std::string flatten_summary_text(const FlattenResult& result);

/// JSON report of the quad pipeline: the flatten report's keys plus skeleton, quantization,
/// quad_mesh and hausdorff, with seconds of every stage (docs/formats.md); throws NumericalError
/// naming the key when a value is not finite.
std::string quad_report_json(const QuadResult& result);

/// A few lines for the terminal: skeleton, quantization, quad count and quality, time.
std::string quad_summary_text(const QuadResult& result);

}  // namespace rq
