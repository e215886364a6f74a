// Loading mesh files and domain specs, and choosing the cone spec (src/pipeline/load_input.cpp).
#include "ricciquad/pipeline/load_input.h"

#include <gtest/gtest.h>

#include "ricciquad/core/error.h"
#include "test_support.h"

namespace rq {
namespace {

TEST(LoadInput, DomainSpecsAreRecognisedByExtension) {
  EXPECT_TRUE(is_domain_spec_path("a/b/square.json"));
  EXPECT_TRUE(is_domain_spec_path("SQUARE.JSON"));
  EXPECT_FALSE(is_domain_spec_path("bunny.off"));
  EXPECT_FALSE(is_domain_spec_path("json"));
  EXPECT_FALSE(is_domain_spec_path("cones.json.obj"));
}

TEST(LoadInput, MeshFileIsValidated) {
  const LoadedInput in = load_input(test::shared_mesh("eight.off"));
  EXPECT_EQ(in.V.rows(), 315);
  EXPECT_EQ(in.F.rows(), 634);
  EXPECT_EQ(in.file_vertices, 315);
  EXPECT_FALSE(in.from_domain);
  for (int v = 0; v < 315; ++v) ASSERT_EQ(in.input_vertex[v], v);
}

TEST(LoadInput, BadMeshIsAnInputError) {
  EXPECT_THROW(load_input(test::shared_mesh("cow_nonmanifold.obj")), InputError);
  EXPECT_THROW(load_input("/nonexistent/mesh.off"), InputError);
}

TEST(LoadInput, DomainSpecIsTriangulatedWithItsConesAsVertices) {
  const std::string dir = test::temp_dir();
  test::write_text(dir + "/square.json", R"({"outer": {"polygon": [[0,0],[1,0],[1,1],[0,1]]}, "mesh_size": 0.1,
      "cones": [{"position": [0.5, 0.5], "valence": 5}]})");
  std::vector<std::string> progress;
  const LoadedInput in = load_input(dir + "/square.json", [&](const std::string& s) { progress.push_back(s); });
  EXPECT_TRUE(in.from_domain);
  ASSERT_EQ(in.cones.cones.size(), 1u);
  ASSERT_TRUE(in.cones.cones[0].vertex.has_value());
  EXPECT_TRUE(in.V.row(*in.cones.cones[0].vertex).isApprox(Eigen::RowVector3d(0.5, 0.5, 0), 1e-12));
  EXPECT_EQ(static_cast<int>(in.input_vertex.size()), in.V.rows());
}

LoadedInput mesh_input_with_dropped_vertex_zero() {
  LoadedInput in;
  in.file_vertices = 4;
  in.input_vertex = {1, 2, 3};   // file vertex 0 was unreferenced
  return in;
}

TEST(ConeSpecFor, ReindexesFileVerticesOntoTheValidatedMesh) {
  const std::string dir = test::temp_dir();
  test::write_text(dir + "/c.json", R"({"cones": [{"vertex": 2, "valence": 5}], "corners": "none"})");
  const ConeSpec spec = cone_spec_for(mesh_input_with_dropped_vertex_zero(), dir + "/c.json");
  ASSERT_EQ(spec.cones.size(), 1u);
  EXPECT_EQ(*spec.cones[0].vertex, 1);
  EXPECT_EQ(spec.corners, ConeSpec::Corners::None);
}

TEST(ConeSpecFor, ConeOnADroppedVertexIsAnInputError) {
  const std::string dir = test::temp_dir();
  test::write_text(dir + "/c.json", R"({"cones": [{"vertex": 0, "valence": 5}]})");
  EXPECT_THROW(cone_spec_for(mesh_input_with_dropped_vertex_zero(), dir + "/c.json"), InputError);
}

TEST(ConeSpecFor, MeshWithoutConeFileGetsAutoCornersOnly) {
  const ConeSpec spec = cone_spec_for(mesh_input_with_dropped_vertex_zero(), "");
  EXPECT_TRUE(spec.cones.empty());
  EXPECT_EQ(spec.corners, ConeSpec::Corners::Auto);
}

TEST(ConeSpecFor, DomainKeepsItsConesAndRefusesASecondFile) {
  LoadedInput in;
  in.from_domain = true;
  in.cones.cones.push_back(ConeEntry{7, std::nullopt, 3});
  EXPECT_EQ(*cone_spec_for(in, "").cones.at(0).vertex, 7);
  EXPECT_THROW(cone_spec_for(in, "cones.json"), InputError);
}

}  // namespace
}  // namespace rq
