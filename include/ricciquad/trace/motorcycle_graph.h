// Motorcycle graph of the prongs (Eppstein–Goodrich–Kim–Tamstorf 2008, "Motorcycle graphs:
// canonical quad mesh partitioning"): all prongs move at unit uv speed; each stops at its
// natural end or where it first meets a trail laid earlier; head-on pairs join.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "ricciquad/trace/prong_path.h"

namespace rq {

/// Why and where one prong stopped.
struct ProngStop {
  enum class Kind { Natural, Crash, HeadOn } kind = Kind::Natural;
  double time = 0;           // uv length of the prong's trail
  int struck = -1;           // Crash: the prong whose trail it met; HeadOn: the partner
  double struck_time = 0;    // Crash: the struck prong's time at the meeting point
  int vertex = -1;           // Crash at a mesh vertex
  int face = -1;             // Crash or HeadOn inside/on the border of this face (its chart)
  Eigen::Vector2d point = Eigen::Vector2d::Zero();   // meeting point in the face's chart
  int axis = 0, struck_axis = 0;                     // directions there, in the face's chart
  double back = 0, struck_back = 0, struck_forward = 0;   // fan angles at a vertex crash
};

/// The prongs' traced paths and where each of them stops.
struct MotorcycleGraph {
  std::vector<ProngPath> paths;
  std::vector<ProngStop> stops;
};

/// Traces every prong of `starts` with a doubling uv-length horizon (starting at
/// `initial_horizon`, or the uv bounding-box diagonal when it is 0) and resolves the collisions in time order: a prong stops where it
/// crosses a trail that was there first (exact point-in-triangle tests with orient2d; ties go
/// to the lower prong index), two prongs running head-on along one line join where they meet.
/// `budget` caps the face crossings of one round; NumericalError when it is exhausted.
MotorcycleGraph motorcycle_graph(const TraceInput& input, const std::vector<ProngStart>& starts, long budget,
                                 double initial_horizon = 0);

}  // namespace rq
