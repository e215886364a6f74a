// Tests of patch development and point location.
#include "ricciquad/extract/patch_chart.h"

#include <gtest/gtest.h>

#include "../quantize/quantize_cases.h"

namespace rq {
namespace {

TEST(PatchChart, UnitSquareDevelopsAllFacesAndLocatesPointsExactly) {
  const test::SeamlessCase c = test::cell_domain(1, 1, 4, [](int, int) { return true; });
  PatchFrame frame;
  frame.seed_face = 0;
  frame.width = frame.height = 1;
  const PatchChart chart = develop_patch(c.mesh, c.uv.uv, frame, 0.05, VertexData<char>(static_cast<std::size_t>(c.mesh.nVertices()), 0));
  EXPECT_EQ(static_cast<int>(chart.faces.size()), c.mesh.nFaces());
  for (double x : {0.1, 0.37, 0.5, 0.93})
    for (double y : {0.07, 0.5, 0.81}) {
      const std::optional<SurfacePoint> p = locate_in_patch(c.mesh, chart, frame, Eigen::Vector2d(x, y));
      ASSERT_TRUE(p);
      const Eigen::Vector3d pos = surface_position(*p, c.V);
      EXPECT_NEAR(pos.x(), x, 1e-14);
      EXPECT_NEAR(pos.y(), y, 1e-14);
    }
  EXPECT_FALSE(locate_in_patch(c.mesh, chart, frame, Eigen::Vector2d(1.5, 0.5)));
}

TEST(PatchChart, InsetKeepsTheDevelopmentInsideOneSheetAroundACone) {
  // Three squares around a valence-3 cone; the patch is the square between spokes 0 and 1.
  // Going around the cone by 3π/2 would overlap the square in the plane if it were not stopped.
  const test::SeamlessCase c = test::cone_disk(3, 4);
  int seed = -1;   // a face of square 0 at the cone: uv (0,0), (1/4, 0), (1/4, 1/4)
  for (int f = 0; f < c.mesh.nFaces() && seed < 0; ++f)
    if (c.uv.uv[3 * f].isZero() && c.uv.uv[3 * f + 1] == Eigen::Vector2d(0.25, 0)) seed = f;
  ASSERT_GE(seed, 0);
  PatchFrame frame;
  frame.seed_face = seed;
  frame.width = frame.height = 1;
  const PatchChart chart = develop_patch(c.mesh, c.uv.uv, frame, 1e-9, VertexData<char>(static_cast<std::size_t>(c.mesh.nVertices()), 0));
  // square 0 has 4·4·2 faces; its neighbours across the spokes touch the square only on its
  // border, so exactly the faces of square 0 are developed.
  EXPECT_EQ(chart.faces.size(), 32u);
  for (double x : {0.15, 0.5, 0.85})
    for (double y : {0.15, 0.5, 0.85}) {
      const std::optional<SurfacePoint> p = locate_in_patch(c.mesh, chart, frame, Eigen::Vector2d(x, y));
      ASSERT_TRUE(p);
      const Eigen::Vector3d pos = surface_position(*p, c.V);
      // square 0 spans dir(0) = (1, 0) and dir(1) = (cos 120°, sin 120°)
      const Eigen::Vector3d expected = x * Eigen::Vector3d(1, 0, 0) + y * Eigen::Vector3d(-0.5, std::sqrt(3.0) / 2, 0);
      EXPECT_LT((pos - expected).norm(), 1e-12);
    }
}

}  // namespace
}  // namespace rq
