// Seamless-map geometry around vertices and across edges, in the per-corner uv charts of the
// tracer (each face's corner uv is its chart; cut edges change charts by quarter turns).
#pragma once
#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "ricciquad/cut/cut_graph.h"
#include "ricciquad/mesh/mesh.h"

namespace rq {

/// The angle a reduced into [0, total) (total = 2π by default, or a fan's angle).
double wrap_angle(double a, double total = 2 * M_PI);
/// Unit axis direction q (mod 4): 0 = +u, 1 = +v, 2 = −u, 3 = −v.
Eigen::Vector2d axis_vector(int q);
/// The coordinate a line of axis q keeps fixed (v for q even, u for q odd) — exact.
double axis_level(const Eigen::Vector2d& p, int q);
/// The coordinate along axis q, growing in its direction (dot product, exact).
double axis_along(const Eigen::Vector2d& p, int q);
/// Exact sign of cross(e, axis q), i.e. of the side of e the axis points to.
int axis_side(const Eigen::Vector2d& e, int q);
/// Exact test: does axis q point into the convex wedge [e1, e2) (closed at e1, open at e2)?
bool axis_in_wedge(const Eigen::Vector2d& e1, const Eigen::Vector2d& e2, int q);

/// The faces around a vertex with their uv angles, counter-clockwise from mesh.halfedge(v)
/// (for a boundary vertex: from the outgoing boundary edge, which is angle 0).
struct VertexFan {
  int vertex = -1;
  bool boundary = false;
  std::vector<Halfedge> corners;   // outgoing interior halfedges == corners
  std::vector<double> offset;      // cumulative uv angle before each corner
  std::vector<double> angle;       // uv angle of each corner
  double total = 0;                // cone angle (interior) or interior boundary angle
};

/// The fan of v in the seamless map uv; throws NumericalError naming the vertex when one of
/// its uv triangles is inverted or degenerate.
VertexFan vertex_fan(const Mesh& mesh, const CornerData<Eigen::Vector2d>& uv, Vertex v);

/// Cumulative fan angle of the direction `dir` given in the chart of the fan's corner i.
double fan_angle(const CornerData<Eigen::Vector2d>& uv, const Mesh& mesh, const VertexFan& fan, int i,
                 const Eigen::Vector2d& dir);

/// An axis direction leaving a vertex: the corner whose wedge holds it and the axis in its chart.
struct FanDirection {
  int index = -1;      // corner index in the fan
  Halfedge corner;
  int axis = 0;
};

/// The corner and exact axis of the direction at cumulative angle theta around the fan (the
/// axis is rounded from the angle, the wedge membership decided exactly); throws
/// NumericalError when no corner holds it (a map that is not seamless at this vertex).
FanDirection locate_fan_direction(const Mesh& mesh, const CornerData<Eigen::Vector2d>& uv, const VertexFan& fan,
                                  double theta);

}  // namespace rq
