// Quad edges, separatrices and boundary outlines: drawn where they are, nowhere else.
#include "ricciquad/render/planar_strokes.h"

#include <gtest/gtest.h>

#include "picture_checks.h"
#include "ricciquad/mesh/mesh.h"
#include "ricciquad/pipeline/load_input.h"
#include "test_support.h"

namespace rq::test {
namespace {

TEST(DrawQuadEdges, EdgesAreDarkAndQuadCentresEmpty) {
  Scene scene = unit_square_scene();
  scene.quad_V.resize(6, 3);
  scene.quad_V << 0, 0, 0, 0.5, 0, 0, 1, 0, 0, 0, 1, 0, 0.5, 1, 0, 1, 1, 0;
  scene.quad_Q.resize(2, 4);
  scene.quad_Q << 0, 1, 4, 3, 1, 2, 5, 4;
  const PlanarFrame frame = planar_frame(scene, 2000);   // thin lines: 1.4 pixels
  const Image image = render(frame, [&](cairo_t* cr) { draw_quad_edges(cr, frame, scene); });
  for (double y : {0.1, 0.5, 0.9})
    EXPECT_GT(coverage(image.pixel_at(at(frame, 0.5, y)), kQuadEdgeColour), 0.3) << "the shared edge at y " << y;
  EXPECT_GT(coverage(image.pixel_at(at(frame, 0.25, 1)), kQuadEdgeColour), 0.3) << "the top edge";
  EXPECT_TRUE(same(image.pixel_at(at(frame, 0.25, 0.5)), kBackgroundColour));
  EXPECT_TRUE(same(image.pixel_at(at(frame, 0.75, 0.5)), kBackgroundColour));
}

TEST(DrawSkeleton, SeparatricesAreRed) {
  Scene scene = unit_square_scene();
  scene.skeleton.push_back((Eigen::MatrixXd(3, 3) << 0, 0.5, 0, 0.5, 0.5, 0, 0.5, 1, 0).finished());
  const PlanarFrame frame = planar_frame(scene, 2000);   // 4-pixel lines cover their pixels fully
  const Image image = render(frame, [&](cairo_t* cr) { draw_skeleton(cr, frame, scene); });
  EXPECT_TRUE(same(image.pixel_at(at(frame, 0.25, 0.5)), kSkeletonColour));
  EXPECT_TRUE(same(image.pixel_at(at(frame, 0.5, 0.75)), kSkeletonColour));
  EXPECT_TRUE(same(image.pixel_at(at(frame, 0.75, 0.5)), kBackgroundColour)) << "past the polyline's end";
  EXPECT_TRUE(same(image.pixel_at(at(frame, 0.25, 0.25)), kBackgroundColour));
}

TEST(DrawBoundary, OutlinesTheSquareButNotItsDiagonal) {
  const Scene scene = unit_square_scene();
  const PlanarFrame frame = planar_frame(scene, 2000);
  const Image image = render(frame, [&](cairo_t* cr) { draw_boundary(cr, frame, scene); });
  for (const auto& [x, y] : {std::pair{0.5, 0.0}, {1.0, 0.5}, {0.5, 1.0}, {0.0, 0.5}})
    EXPECT_TRUE(same(image.pixel_at(at(frame, x, y)), kBoundaryColour)) << x << ", " << y;
  EXPECT_TRUE(same(image.pixel_at(at(frame, 0.5, 0.5)), kBackgroundColour)) << "the interior diagonal";
}

// Property over the planar shared meshes (z = 0): every boundary vertex is covered by the outline.
TEST(DrawBoundary, CoversEveryBoundaryVertexOfThePlanarSharedMeshes) {
  for (const char* name : {"mouth.obj", "robot.obj"}) {
    const LoadedInput input = load_input(shared_mesh(name));
    Scene scene;
    scene.V = input.V;
    scene.F = input.F;
    const PlanarFrame frame = planar_frame(scene, 2000);   // half width 2 px > a pixel's half diagonal
    const Image image = render(frame, [&](cairo_t* cr) { draw_boundary(cr, frame, scene); });
    const Mesh mesh(static_cast<int>(input.V.rows()), input.F);
    int checked = 0;
    for (int loop = 0; loop < static_cast<int>(mesh.boundaryLoops().size()); ++loop)
      for (Halfedge h : mesh.boundaryLoop(loop)) {
        const Eigen::Vector2d p = frame.to_picture(input.V.row(mesh.tail(h).idx).transpose());
        EXPECT_TRUE(same(image.pixel_at(p), kBoundaryColour)) << name << " vertex " << mesh.tail(h).idx;
        ++checked;
      }
    EXPECT_GT(checked, 50) << name;
  }
}

}  // namespace
}  // namespace rq::test
