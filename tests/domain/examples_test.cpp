// The paper's rectangle-with-two-holes experiments in examples/: each meshes, resolves its cones
// and satisfies Gauss–Bonnet, with the singularities the paper lists, placed symmetrically.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/domain/domain.h"
#include "test_support.h"

namespace rq {
namespace {

struct Expected {
  const char* file;
  int interior;           // interior cones
  int interior_valence;
  int corners;            // boundary corners of valence 1
};

class RectHolesExample : public ::testing::TestWithParam<Expected> {};

TEST_P(RectHolesExample, MeshesAndSatisfiesGaussBonnet) {
  const Expected e = GetParam();
  const DomainSpec spec = read_domain_spec(test::example(e.file));
  const DomainMesh d = triangulate_domain(spec);
  EXPECT_NEAR(static_cast<double>(d.V.rows()), 10500.0, 1050.0);
  const Mesh mesh(static_cast<int>(d.V.rows()), d.F);
  const ConeSet cones = resolve_cones(d.cones, mesh, d.V);
  EXPECT_NO_THROW(require_gauss_bonnet(mesh, cones));
  int interior = 0, corners = 0;
  for (const Cone& c : cones.cones) {
    if (c.boundary) {
      ++corners;
      EXPECT_EQ(c.valence, 1);
    } else {
      ++interior;
      EXPECT_EQ(c.valence, e.interior_valence);
    }
  }
  EXPECT_EQ(interior, e.interior);
  EXPECT_EQ(corners, e.corners);
  // Symmetric under both mirror axes of the domain, x = 2 and y = 1.
  const auto has_cone = [&](double x, double y, int valence) {
    for (const Cone& c : cones.cones)
      if (std::abs(c.position.x() - x) < 1e-12 && std::abs(c.position.y() - y) < 1e-12 && c.valence == valence)
        return true;
    return false;
  };
  for (const Cone& c : cones.cones) {
    EXPECT_TRUE(has_cone(4 - c.position.x(), c.position.y(), c.valence)) << c.position.transpose();
    EXPECT_TRUE(has_cone(c.position.x(), 2 - c.position.y(), c.valence)) << c.position.transpose();
  }
}

TEST(Examples, EveryJsonFileParsesAsADomainOrConeSpec) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::example(""))) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".json") continue;
    const bool cone_spec = name.size() > 11 && name.substr(name.size() - 11) == ".cones.json";
    if (cone_spec) {
      EXPECT_NO_THROW(read_cone_spec(entry.path().string())) << name;
    } else {
      EXPECT_NO_THROW(read_domain_spec(entry.path().string())) << name;
    }
    ++files;
  }
  EXPECT_GE(files, 7);
}

INSTANTIATE_TEST_SUITE_P(Paper, RectHolesExample,
                         ::testing::Values(Expected{"rect-holes-1.json", 1, 8, 0}, Expected{"rect-holes-2.json", 2, 6, 0},
                                           Expected{"rect-holes-4.json", 4, 5, 0},
                                           Expected{"rect-holes-12.json", 8, 5, 4}));

}  // namespace
}  // namespace rq
