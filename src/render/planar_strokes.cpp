// Quad edges, separatrices and boundary loops stroked on a planar picture.
#include "ricciquad/render/planar_strokes.h"

#include <cairo.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "ricciquad/mesh/mesh.h"
#include "ricciquad/render/planar_paths.h"
#include "ricciquad/render/planar_style.h"

namespace rq {
namespace {

/// Picture coordinates of row `row` of the #n×3 points.
Eigen::Vector2d picture_point(const PlanarFrame& frame, const Eigen::MatrixXd& points, Eigen::Index row) {
  return frame.to_picture(points.row(row).transpose());
}

}  // namespace

void draw_quad_edges(cairo_t* cr, const PlanarFrame& frame, const Scene& scene) {
  std::vector<std::pair<int, int>> edges;
  for (int q = 0; q < scene.quad_Q.rows(); ++q)
    for (int k = 0; k < 4; ++k) {
      const int a = scene.quad_Q(q, k), b = scene.quad_Q(q, (k + 1) % 4);
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  cairo_new_path(cr);
  for (const auto& [a, b] : edges) add_polyline(cr, {picture_point(frame, scene.quad_V, a), picture_point(frame, scene.quad_V, b)});
  stroke_path(cr, kQuadEdgeColour, frame.size(kQuadEdgeWidth));
}

void draw_skeleton(cairo_t* cr, const PlanarFrame& frame, const Scene& scene) {
  cairo_new_path(cr);
  for (const Eigen::MatrixXd& line : scene.skeleton) {
    std::vector<Eigen::Vector2d> polyline;
    for (Eigen::Index row = 0; row < line.rows(); ++row) polyline.push_back(picture_point(frame, line, row));
    add_polyline(cr, polyline);
  }
  stroke_path(cr, kSkeletonColour, frame.size(kSkeletonWidth));
}

void draw_boundary(cairo_t* cr, const PlanarFrame& frame, const Scene& scene) {
  const Mesh mesh(static_cast<int>(scene.V.rows()), scene.F);
  cairo_new_path(cr);
  for (int loop = 0; loop < static_cast<int>(mesh.boundaryLoops().size()); ++loop) {
    std::vector<Eigen::Vector2d> polygon;
    for (Halfedge h : mesh.boundaryLoop(loop)) polygon.push_back(picture_point(frame, scene.V, mesh.tail(h).idx));
    add_polygon(cr, polygon);
  }
  stroke_path(cr, kBoundaryColour, frame.size(kBoundaryWidth));
}

}  // namespace rq
