// The seamless layout (docs/design.md §7) written by flatten on the paper's experiments and on
// shared meshes — quarter-turn transitions, axis-aligned boundaries, target angle sums, no
// inverted triangle — checked from the uv alone; the eight's single valence-12 cone is refused.
#include <gtest/gtest.h>

#include <string>

#include "ricciquad/core/error.h"
#include "ricciquad/pipeline/flatten.h"
#include "test_support.h"
#include "uv_checks.h"

namespace rq {
namespace {

void expect_seamless_flatten(const LoadedInput& input, const ConeSpec& spec) {
  const FlattenResult r = flatten(input, spec);
  ASSERT_TRUE(r.seamless);
  EXPECT_EQ(r.distortion.inverted, 0);
  expect_seamless_and_aligned(r, 1e-9);
  expect_angle_sums_match_targets(r);
  expect_no_inverted_triangle(r);
}

class SeamlessDomainExample : public testing::TestWithParam<const char*> {};

TEST_P(SeamlessDomainExample, IsSeamlessAndAligned) {
  const LoadedInput input = load_input(test::example(GetParam()));
  expect_seamless_flatten(input, input.cones);
}

INSTANTIATE_TEST_SUITE_P(Paper, SeamlessDomainExample,
                         testing::Values("rect-holes-1.json", "rect-holes-2.json", "rect-holes-4.json",
                                         "rect-holes-12.json"));

class SeamlessEightExample : public testing::TestWithParam<const char*> {};

TEST_P(SeamlessEightExample, IsSeamless) {
  const LoadedInput input = load_input(test::example("eight.obj"));
  expect_seamless_flatten(input, cone_spec_for(input, test::example(GetParam())));
}

INSTANTIATE_TEST_SUITE_P(Paper, SeamlessEightExample, testing::Values("eight-4.cones.json", "eight-8.cones.json"));

TEST(SeamlessFlatten, SharedMeshesWithoutConesAreSeamless) {
  for (const char* name : {"torus.obj", "kitten.off", "head.off"}) {
    SCOPED_TRACE(name);
    expect_seamless_flatten(load_input(test::shared_mesh(name)), ConeSpec{});
  }
}

TEST(SeamlessFlatten, TheEightsSingleValence12ConeIsRefusedWithAReason) {
  const LoadedInput input = load_input(test::example("eight.obj"));
  try {
    flatten(input, cone_spec_for(input, test::example("eight-1.cones.json")));
    FAIL() << "the valence-12 cone was made seamless; if that is now genuinely possible, check the map and change this test";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("seamless"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rq
