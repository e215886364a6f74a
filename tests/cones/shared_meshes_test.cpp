// Property tests over every shared mesh: resolution with automatic corners never fails on a valid
// mesh, and the Gauss–Bonnet check either holds or names both totals.
#include <gtest/gtest.h>

#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/core/error.h"
#include "ricciquad/io/read_mesh.h"
#include "ricciquad/mesh/topology.h"
#include "ricciquad/mesh/validate.h"
#include "test_support.h"

namespace rq {
namespace {

TEST(SharedMeshes, AutomaticCornersAndGaussBonnetTotals) {
  int checked = 0;
  for (const std::string& name : test::shared_mesh_names()) {
    const ValidatedMesh m = validate(read_mesh(test::shared_mesh(name)));
    if (!m.ok()) continue;   // refused meshes (non-manifold, polygonal) are the validator's tests
    const Mesh mesh(static_cast<int>(m.V.rows()), m.F);
    const ConeSet cones = resolve_cones(parse_cone_spec("{}", "auto"), mesh, m.V);
    const GaussBonnet gb = gauss_bonnet(mesh, cones);
    EXPECT_EQ(gb.required, 4 * topology(mesh, m.V).euler) << name;
    int prescribed = 0;
    for (const Cone& c : cones.cones) {
      EXPECT_TRUE(c.boundary) << name;   // "auto" only adds corners
      EXPECT_TRUE(mesh.isBoundary(Vertex{c.vertex})) << name;
      EXPECT_NE(c.valence, 2) << name;
      prescribed += 2 - c.valence;
    }
    EXPECT_EQ(gb.prescribed, prescribed) << name;
    try {
      require_gauss_bonnet(mesh, cones);
      EXPECT_TRUE(gb.ok()) << name;
    } catch (const InputError& e) {
      EXPECT_FALSE(gb.ok()) << name;
      const std::string text = e.what();
      EXPECT_NE(text.find("total curvature " + std::to_string(gb.prescribed) + " "), std::string::npos) << text;
      EXPECT_NE(text.find("requires 4χ = " + std::to_string(gb.required)), std::string::npos) << text;
    }
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

}  // namespace
}  // namespace rq
