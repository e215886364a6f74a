// Planarity and consistency checks of a scene before it is drawn.
#include "ricciquad/render/planar_scene_check.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "picture_checks.h"
#include "ricciquad/core/error.h"
#include "ricciquad/io/read_mesh.h"
#include "ricciquad/mesh/generators.h"
#include "test_support.h"

namespace rq::test {
namespace {

TEST(RequirePlanar, AcceptsAConstantZPlaneAtAnyHeight) {
  TriangleArrays grid = grid_rectangle(3, 2, 3, 2);
  EXPECT_NO_THROW(require_planar(grid.V));
  grid.V.col(2).setConstant(7.5);
  EXPECT_NO_THROW(require_planar(grid.V));
}

TEST(RequirePlanar, ToleranceIsOneBillionthOfTheDiagonal) {
  TriangleArrays grid = grid_rectangle(3, 4, 3, 4);   // diagonal 5
  grid.V(7, 2) = 0.5 * 5e-9;
  EXPECT_NO_THROW(require_planar(grid.V));
  grid.V(7, 2) = 2 * 5e-9;
  const std::string message = input_error_message([&] { require_planar(grid.V); });
  EXPECT_NE(message.find("not planar"), std::string::npos) << message;
}

TEST(RequirePlanar, ASurfaceIsRefusedWithAPointerToHtml) {
  const TriangleArrays cube = cube_surface(2, false);
  const std::string message = input_error_message([&] { require_planar(cube.V); });
  EXPECT_NE(message.find("--svg"), std::string::npos) << message;
  EXPECT_NE(message.find("--html"), std::string::npos) << message;
}

TEST(RequirePlanar, NonFiniteVertexIsNamed) {
  TriangleArrays grid = grid_rectangle(2, 2, 2, 2);
  grid.V(4, 0) = std::numeric_limits<double>::quiet_NaN();
  const std::string message = input_error_message([&] { require_planar(grid.V); });
  EXPECT_NE(message.find("vertex 4"), std::string::npos) << message;
}

// Property over the shared meshes: the planar ones (z = 0 by their manifest) pass, the surfaces do not.
TEST(RequirePlanar, SharedMeshesArePlanarExactlyWhenTheirZIsConstant) {
  int planar = 0;
  for (const std::string& name : shared_mesh_names()) {
    PolygonSoup mesh;
    try {
      mesh = read_mesh(shared_mesh(name));
    } catch (const InputError&) {
      continue;   // not readable as a triangle mesh: not a case here
    }
    const double z_range = mesh.V.col(2).maxCoeff() - mesh.V.col(2).minCoeff();
    const bool flat = z_range == 0;
    planar += flat;
    if (flat)
      EXPECT_NO_THROW(require_planar(mesh.V)) << name;
    else
      EXPECT_THROW(require_planar(mesh.V), InputError) << name;
  }
  EXPECT_GE(planar, 2) << "mouth.obj and robot.obj are planar";
}

TEST(RequirePlanarScene, AcceptsTheUnitSquare) { EXPECT_NO_THROW(require_planar_scene(unit_square_scene())); }

TEST(RequirePlanarScene, EveryLayerCountsForPlanarity) {
  Scene scene = unit_square_scene();
  scene.skeleton.push_back((Eigen::MatrixXd(2, 3) << 0, 0, 0, 1, 1, 0.5).finished());
  EXPECT_THROW(require_planar_scene(scene), InputError);
  scene = unit_square_scene();
  scene.cones.push_back({Eigen::Vector3d(0.5, 0.5, 1), 5, false});
  EXPECT_THROW(require_planar_scene(scene), InputError);
}

TEST(RequirePlanarScene, MismatchedOrBrokenLayersAreNamed) {
  Scene scene = unit_square_scene();
  scene.uv.conservativeResize(5, 2);
  EXPECT_NE(input_error_message([&] { require_planar_scene(scene); }).find("uv"), std::string::npos);

  scene = unit_square_scene();
  scene.F(1, 2) = 9;
  EXPECT_NE(input_error_message([&] { require_planar_scene(scene); }).find("triangle 1"), std::string::npos);

  scene = unit_square_scene();
  scene.quad_V = scene.V;
  scene.quad_Q = (Eigen::MatrixXi(1, 4) << 0, 1, 2, 4).finished();
  EXPECT_NE(input_error_message([&] { require_planar_scene(scene); }).find("quad 0"), std::string::npos);

  scene = unit_square_scene();
  scene.quad_V = Eigen::MatrixXd::Zero(4, 2);   // positions without z
  EXPECT_NE(input_error_message([&] { require_planar_scene(scene); }).find("quad mesh"), std::string::npos);

  scene = unit_square_scene();
  scene.cross_field = Eigen::MatrixXd::Zero(2, 3);
  scene.cross_field(1, 0) = std::numeric_limits<double>::infinity();
  EXPECT_NE(input_error_message([&] { require_planar_scene(scene); }).find("cross field"), std::string::npos);

  scene = unit_square_scene();
  scene.skeleton.push_back((Eigen::MatrixXd(2, 3) << 0, 0, 0, std::nan(""), 1, 0).finished());
  EXPECT_NE(input_error_message([&] { require_planar_scene(scene); }).find("skeleton polyline 0 point 1"),
            std::string::npos);

  EXPECT_NE(input_error_message([] { require_planar_scene(Scene()); }).find("no surface"), std::string::npos);
}

TEST(MessageNumber, ShowsSixSignificantDigits) {
  EXPECT_EQ(message_number(0.000123456789), "0.000123457");
  EXPECT_EQ(message_number(2.5), "2.5");
}

}  // namespace
}  // namespace rq::test
