// Dual loops whose rotations the seamless stage constrains (docs/design.md §7): 2g handle loops
// and, for b boundary loops, b−1 dual paths from boundary loop 0 to loop j.
#pragma once
#include <vector>

#include "ricciquad/conformal/delaunay_flips.h"
#include "ricciquad/mesh/mesh.h"

namespace rq {

/// One corner angle with the sign it carries in a loop's rotation.
struct SignedCorner {
  Corner corner;
  int sign = 1;   // +1: corner on the left of the strip, −1: on the right
};

/// A dual loop (closed face strip) or dual path (boundary to boundary) and its rotation as a
/// signed sum of corner angles: the turn of the crossed edges' direction along the strip.
struct HolonomyLoop {
  enum class Kind { Handle, BoundaryPath, FeaturePath };
  Kind kind = Kind::Handle;
  int boundary_loop = -1;            // BoundaryPath: the loop j it joins to loop 0
  /// One face of the strip: the interior halfedges (of that face) through which the strip
  /// enters and leaves it; consecutive steps share an edge (next.enter == twin(leave)).
  struct Step {
    Halfedge enter, leave;
  };
  std::vector<Step> strip;
  std::vector<SignedCorner> terms;
};

/// A basis of the loops whose rotations must be multiples of π/2 once the cone angles are:
/// tree–cotree (Eppstein 2003; Erickson–Whittlesey 2005) with the boundary in the primal tree
/// gives the 2g handle loops, the dual tree gives the b−1 boundary paths (Capouellez–Zorin 2024).
/// With feature curves (`feature`, per edge; empty for none) the paths align groups instead of
/// loops: boundary loops and connected feature curves that share a vertex form one group (their
/// relative direction is fixed by the sector angles there), and every group but the reference
/// one — that of boundary loop 0, else of the first feature curve — gets one path, to its first
/// boundary loop (BoundaryPath) or, without one, across its first feature edge (FeaturePath).
/// Throws InputError when the mesh is not connected.
std::vector<HolonomyLoop> holonomy_loops(const Mesh& mesh, const EdgeData<char>& feature = {});

/// Carries `loops` through the flips history.flips[first..] as they were made on `mesh` (the
/// triangulation before them; it is flipped along): each strip keeps its curve — a run of steps
/// inside a flipped quadrilateral enters and leaves it through the same sides, crossing the new
/// diagonal when those sides lie in different new triangles — so its homotopy class, and with
/// it the rotation target, is unchanged; its terms are recomputed.
void transport_loops(Mesh& mesh, const FlipHistory& history, std::size_t first, std::vector<HolonomyLoop>& loops);

/// Rotation of `loop` under corner angles `angles`: Σ sign·angle, the turn of the crossed edge
/// (oriented left to right of the strip) along it; for a boundary path it is π plus the turn
/// between its two end boundary edges, so alignment means a multiple of π/2 either way (a feature
/// path likewise between its end edges, boundary or feature).
double loop_rotation(const HolonomyLoop& loop, const CornerData<double>& angles);

}  // namespace rq
