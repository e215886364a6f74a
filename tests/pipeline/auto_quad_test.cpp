// The quad pipeline with automatic cones on shared meshes: a valid quad mesh whose singular
// vertices are exactly the automatic cones (the pipeline refuses anything else).
#include <gtest/gtest.h>

#include <map>
#include <stdexcept>

#include "ricciquad/pipeline/load_input.h"
#include "ricciquad/pipeline/quad.h"
#include "test_support.h"

namespace rq {
namespace {

class AutoConesQuad : public testing::TestWithParam<const char*> {};

TEST_P(AutoConesQuad, GivesAValidQuadMeshWithExactlyTheAutomaticCones) {
  const LoadedInput input = load_input(test::shared_mesh(GetParam()));
  QuadOptions options;
  options.faces = 5000;
  const QuadResult r = quad_pipeline(input, cone_spec_for(input, ""), options);
  EXPECT_EQ(r.flat.cones_source, "auto");
  ASSERT_TRUE(r.flat.auto_cones.has_value());
  EXPECT_EQ(r.quality.inverted, 0);
  EXPECT_TRUE(r.topology.conforming);
  EXPECT_EQ(r.topology.euler, r.flat.input.euler);
  // Singular quad vertices: one per cone and corner of irregular valence, valence for valence.
  std::map<int, int> singular;
  for (const auto& [valence, count] : r.quality.interior_valence)
    if (valence != 4) singular[valence] += count;
  std::map<int, int> interior_cones;
  for (const Cone& c : r.flat.cones.cones)
    if (!c.boundary && c.valence != 4) ++interior_cones[c.valence];
  EXPECT_EQ(singular, interior_cones) << GetParam();
  EXPECT_EQ(static_cast<int>(r.quads.singular_vertices.size()),
            static_cast<int>(r.flat.cones.cones.size()));
}

TEST(AutoConesQuad, AQuadMeshWhoseSingularitiesAreNotTheConesIsAnInternalError) {
  const LoadedInput input = load_input(test::shared_mesh("bunny.off"));   // a sphere always has cones
  QuadOptions options;
  options.faces = 2000;
  QuadResult r = quad_pipeline(input, cone_spec_for(input, ""), options);
  ASSERT_FALSE(r.flat.cones.cones.empty());
  EXPECT_NO_THROW(require_valid_quad_mesh(r));
  r.flat.cones.cones.pop_back();   // the mesh now has a singular vertex no cone accounts for
  EXPECT_THROW(require_valid_quad_mesh(r), std::logic_error);
}

// kitten: a patch winds helically around the handle, so its development overlaps itself
// (patch_chart.h); 3holes and nefertiti: genus 3 and a disk with boundary corners.
INSTANTIATE_TEST_SUITE_P(SharedMeshes, AutoConesQuad,
                         testing::Values("kitten.off", "3holes.off", "nefertiti.off", "torus.obj", "bunny.off"));

}  // namespace
}  // namespace rq
