// The demo's mesh step (src/pipeline/demo.cpp); the whole demo runs end to end in tests/cli.
#include "ricciquad/viewer/demo.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "ricciquad/core/error.h"
#include "ricciquad/pipeline/default_domain.h"
#include "test_support.h"

namespace rq {
namespace {

TEST(Demo, MeshStepWritesSpecAndMeshOfThePapersSize) {
  const std::string dir = test::temp_dir() + "/demo";
  const DemoMesh demo = demo_mesh(dir);
  EXPECT_EQ(test::read_text(demo.spec_path), default_domain_json());
  EXPECT_TRUE(std::filesystem::is_regular_file(demo.mesh_path));
  ASSERT_TRUE(demo.info.valid()) << demo.info.error_summary;
  EXPECT_EQ(demo.info.topology->euler, -1);
  EXPECT_EQ(demo.info.topology->boundary_loop_sizes.size(), 3u);
  EXPECT_GT(demo.input.V.rows(), 9000);
  EXPECT_LT(demo.input.V.rows(), 12000);
  EXPECT_EQ(demo.input.cones.cones.size(), 4u);
  for (const std::string& later : {demo.flat_path, demo.quad_path, demo.skeleton_path, demo.report_path})
    EXPECT_FALSE(std::filesystem::exists(later)) << later << " is written by demo_quad only";
}

TEST(Demo, FolderThatCannotBeCreatedIsAnInputError) {
  const std::string dir = test::temp_dir();
  test::write_text(dir + "/file", "x");
  EXPECT_THROW(demo_mesh(dir + "/file/demo"), InputError);
}

}  // namespace
}  // namespace rq
