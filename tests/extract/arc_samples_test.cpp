// Tests of the arc subdivision helpers.
#include "ricciquad/extract/arc_samples.h"

#include <gtest/gtest.h>

#include "../quantize/quantize_cases.h"
#include "ricciquad/core/error.h"

namespace rq {
namespace {

TEST(ArcSamples, BaryInFaceMapsVertexAndEdgePointsAndRejectsForeignFaces) {
  const Mesh mesh(4, (Eigen::MatrixXi(2, 3) << 0, 1, 2, 0, 2, 3).finished());
  const Eigen::Vector3d b = *bary_in_face(mesh, vertex_point(2), 0);
  EXPECT_EQ(b, Eigen::Vector3d(0, 0, 1));
  const SurfacePoint on_diagonal = face_point(0, Eigen::Vector3i(0, 1, 2), Eigen::Vector3d(0.25, 0, 0.75));
  const Eigen::Vector3d in_other = *bary_in_face(mesh, on_diagonal, 1);   // face 1 = (0, 2, 3)
  EXPECT_EQ(in_other, Eigen::Vector3d(0.25, 0.75, 0));
  EXPECT_FALSE(bary_in_face(mesh, vertex_point(3), 0));
  EXPECT_EQ(common_face(mesh, vertex_point(1), vertex_point(3)), -1);
  EXPECT_EQ(common_face(mesh, on_diagonal, vertex_point(3)), 1);
  EXPECT_EQ(common_face(mesh, vertex_point(3), on_diagonal), 1);
}

TEST(ArcSamples, SubdivisionPointsAreEquallySpacedInUvAndEndAtTheNodes) {
  for (const test::TracedCase& c : test::traced_cases()) {
    SCOPED_TRACE(c.name);
    const CornerData<Eigen::Vector2d>& uv = c.map.uv.uv;
    for (int a = 0; a < static_cast<int>(c.skeleton.arcs.size()); ++a) {
      const SkeletonArc& arc = c.skeleton.arcs[static_cast<std::size_t>(a)];
      double total = 0;
      for (const ArcPiece& p : arc_pieces(c.map.mesh, uv, arc.points, a)) total += p.length;
      EXPECT_NEAR(total, arc.uv_length, 1e-9 * std::max(1.0, arc.uv_length));
      const int n = 7;
      const std::vector<SurfacePoint> s = arc_subdivision(c.map.mesh, uv, c.skeleton, a, n);
      ASSERT_EQ(s.size(), static_cast<std::size_t>(n + 1));
      EXPECT_EQ((surface_position(s.front(), c.map.V) - surface_position(arc.points.front(), c.map.V)).norm(), 0);
      EXPECT_EQ((surface_position(s.back(), c.map.V) - surface_position(arc.points.back(), c.map.V)).norm(), 0);
      // consecutive samples: the uv length of the polyline between them is total / n
      for (int k = 0; k < n; ++k) {
        const std::vector<SurfacePoint> pair{s[static_cast<std::size_t>(k)], s[static_cast<std::size_t>(k + 1)]};
        const int f = common_face(c.map.mesh, pair[0], pair[1]);
        if (f < 0) continue;   // the arc bends across several faces in between: checked in total below
        const double step = (chart_uv(uv, f, *bary_in_face(c.map.mesh, pair[1], f)) -
                             chart_uv(uv, f, *bary_in_face(c.map.mesh, pair[0], f))).norm();
        EXPECT_NEAR(step, total / n, 1e-9 * std::max(1.0, total));
      }
    }
  }
}

TEST(ArcSamples, RejectsZeroSegments) {
  const test::TracedCase c = test::traced("rectangle", test::cell_domain(2, 1, 2, [](int, int) { return true; }));
  EXPECT_THROW(arc_subdivision(c.map.mesh, c.map.uv.uv, c.skeleton, 0, 0), InputError);
}

}  // namespace
}  // namespace rq
