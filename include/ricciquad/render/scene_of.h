// Scenes of the pipeline's results for the pictures (docs/design.md §11).
#pragma once
#include "ricciquad/pipeline/flatten.h"
#include "ricciquad/pipeline/place_cones.h"
#include "ricciquad/pipeline/quad.h"
#include "ricciquad/render/scene.h"

namespace rq {

/// The surface, seamless map (checkerboard and cross field, when flatten ran seamless) and
/// cones of a flatten result; the checker size is 1/32 of the uv bounding-box diagonal.
Scene scene_of(const FlattenResult& flat);

/// scene_of(result.flat) plus the skeleton and the quad mesh; the checker size is the
/// quantization's target quad size, so one square is about one quad.
Scene scene_of(const QuadResult& result);
/// The input surface and the automatic cones placed on it.
Scene scene_of(const LoadedInput& input, const PlacedCones& placed);

/// Per-face unit 3D direction along which the map `uv` (#F·3×2) increases in u only
/// (the u axis of the cross field the map induces, Chen et al. 2017 §4).
Eigen::MatrixXd cross_field_directions(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const Eigen::MatrixXd& uv);

}  // namespace rq
