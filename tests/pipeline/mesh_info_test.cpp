// Findings and topology for `info` (src/pipeline/mesh_info.cpp).
#include "ricciquad/pipeline/mesh_info.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "ricciquad/mesh/generators.h"
#include "test_support.h"

namespace rq {
namespace {

TEST(MeshInfo, GridRectangleIsADiskWithItsPerimeter) {
  const TriangleArrays grid = grid_rectangle(4, 3, 2.0, 1.5);
  const MeshInfo info = mesh_info(grid.V, grid.F);
  ASSERT_TRUE(info.valid()) << info.error_summary;
  EXPECT_EQ(info.topology->euler, 1);
  EXPECT_EQ(info.topology->genus, 0);
  ASSERT_EQ(info.topology->boundary_loop_sizes.size(), 1u);
  EXPECT_EQ(info.topology->boundary_loop_sizes[0], 2 * (4 + 3));
  EXPECT_NEAR(info.topology->boundary_loop_lengths[0], 7.0, 1e-12);
  const nlohmann::json j = nlohmann::json::parse(mesh_info_json(info));
  EXPECT_EQ(j["vertices"], 20);
  EXPECT_EQ(j["faces"], 24);
  EXPECT_EQ(j["valid"], true);
  EXPECT_NE(mesh_info_text(info).find("euler characteristic 1"), std::string::npos);
}

TEST(MeshInfo, TorusHasGenusOne) {
  const TriangleArrays t = torus(12, 8, 2.0, 0.5);
  const MeshInfo info = mesh_info(t.V, t.F);
  ASSERT_TRUE(info.valid());
  EXPECT_EQ(info.topology->euler, 0);
  EXPECT_EQ(info.topology->genus, 1);
  EXPECT_TRUE(info.topology->boundary_loop_sizes.empty());
}

TEST(MeshInfo, InvalidSoupReportsWhatIsKnownAndTheErrors) {
  PolygonSoup soup;
  soup.V = Eigen::MatrixXd::Identity(3, 3);
  soup.faces = {{0, 1, 5}};
  const MeshInfo info = mesh_info(soup);
  EXPECT_FALSE(info.valid());
  EXPECT_FALSE(info.error_summary.empty());
  const nlohmann::json j = nlohmann::json::parse(mesh_info_json(info));
  EXPECT_EQ(j["vertices"], 3);
  EXPECT_EQ(j["faces"], 1);
  EXPECT_EQ(j["valid"], false);
  EXPECT_FALSE(j.contains("euler"));
  ASSERT_FALSE(j["findings"].empty());
  EXPECT_EQ(j["findings"][0]["severity"], "error");
  EXPECT_NE(mesh_info_text(info).find("not a valid mesh"), std::string::npos);
}

TEST(MeshInfo, InputInfoReadsFilesAndDomains) {
  const MeshInfo head = input_info(test::shared_mesh("head.off"));
  ASSERT_TRUE(head.valid());
  EXPECT_EQ(head.topology->boundary_loop_sizes.size(), 3u);
  const std::string dir = test::temp_dir();
  test::write_text(dir + "/d.json", R"({"outer": {"polygon": [[0,0],[1,0],[1,1],[0,1]]}, "mesh_size": 0.2})");
  const MeshInfo square = input_info(dir + "/d.json");
  ASSERT_TRUE(square.valid());
  EXPECT_EQ(square.topology->euler, 1);
  EXPECT_NEAR(square.topology->boundary_loop_lengths[0], 4.0, 1e-9);
}

}  // namespace
}  // namespace rq
