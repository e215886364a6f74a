// Tests of the target-size helpers.
#include <gtest/gtest.h>

#include <cmath>

#include "quantize_cases.h"
#include "ricciquad/core/error.h"
#include "ricciquad/quantize/patch_sides.h"
#include "ricciquad/quantize/quantize.h"

namespace rq {
namespace {

TEST(TargetSize, UvAreaOfAnLShapeAndAFlatCube) {
  const test::TracedCase l = test::traced("l", test::cell_domain(2, 2, 5, [](int i, int j) { return !(i == 1 && j == 1); }));
  EXPECT_NEAR(skeleton_uv_area(l.skeleton), 3.0, 1e-12);
  const test::TracedCase cube = test::traced("cube", test::flat_cube(3));
  EXPECT_NEAR(skeleton_uv_area(cube.skeleton), 24.0, 1e-12);
}

TEST(TargetSize, FacesGiveSqrtOfAreaPerFace) {
  const test::TracedCase c = test::traced("rect", test::cell_domain(3, 2, 4, [](int, int) { return true; }));
  EXPECT_NEAR(target_size_for_faces(c.skeleton, 600), 0.1, 1e-12);
  EXPECT_NEAR(target_size_for_faces(c.skeleton, 6), 1.0, 1e-12);
  EXPECT_THROW(target_size_for_faces(c.skeleton, 0), InputError);
}

TEST(TargetSize, DefaultIsHalfTheInputFaceCountButAtLeastOnePerPatch) {
  const test::TracedCase c = test::traced("cube", test::flat_cube(3));
  EXPECT_NEAR(default_target_size(c.skeleton, 216), target_size_for_faces(c.skeleton, 108), 1e-15);
  EXPECT_NEAR(default_target_size(c.skeleton, 2), target_size_for_faces(c.skeleton, 6), 1e-15);
}

TEST(TargetSize, FaceCountOfTheQuantizationTracksTheRequest) {
  for (const test::TracedCase& c : test::traced_cases())
    for (int faces : {400, 1600}) {
      SCOPED_TRACE(c.name + " faces=" + std::to_string(faces));
      const Quantization q = quantize_skeleton(c.skeleton, target_size_for_faces(c.skeleton, faces));
      // quads of a patch = product of the integer lengths of two adjacent sides
      double quads = 0;
      for (int p = 0; p < static_cast<int>(c.skeleton.patches.size()); ++p) {
        const PatchSides s = patch_sides(c.skeleton.patches[static_cast<std::size_t>(p)], p);
        int a = 0, b = 0;
        for (const SideDart& d : s[0]) a += q.segments[static_cast<std::size_t>(d.arc)];
        for (const SideDart& d : s[1]) b += q.segments[static_cast<std::size_t>(d.arc)];
        quads += a * b;
      }
      EXPECT_NEAR(quads / faces, 1.0, 0.2);
    }
}

}  // namespace
}  // namespace rq
