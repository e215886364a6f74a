// The eight's cone specs in examples/: they resolve on the shared eight.off, on its three-fold
// Loop refinement and on examples/eight.obj, and satisfy Gauss–Bonnet with the paper's valences.
#include <gtest/gtest.h>

#include "ricciquad/cones/cone_spec.h"
#include "ricciquad/io/read_mesh.h"
#include "ricciquad/mesh/loop_subdivision.h"
#include "ricciquad/mesh/validate.h"
#include "test_support.h"

namespace rq {
namespace {

struct Expected {
  const char* file;
  int cones;
  int valence;
};

class EightExample : public ::testing::TestWithParam<Expected> {};

void expect_resolves(const Expected& e, const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  const Mesh mesh(static_cast<int>(V.rows()), F);
  ASSERT_EQ(mesh.nVertices() - mesh.nEdges() + mesh.nFaces(), -2);
  const ConeSet cones = resolve_cones(read_cone_spec(test::example(e.file)), mesh, V);
  ASSERT_EQ(static_cast<int>(cones.cones.size()), e.cones);
  for (const Cone& c : cones.cones) EXPECT_EQ(c.valence, e.valence);
  const GaussBonnet gb = gauss_bonnet(mesh, cones);
  EXPECT_EQ(gb.prescribed, -8);
  EXPECT_TRUE(gb.ok());
}

TEST_P(EightExample, SatisfiesGaussBonnetOnTheCoarseAndRefinedEight) {
  const ValidatedMesh eight = require_valid(read_mesh(test::shared_mesh("eight.off")));
  ASSERT_EQ(eight.V.rows(), 315);
  for (int v = 0; v < 315; ++v) ASSERT_EQ(eight.input_vertex[v], v);   // the spec's indices are the file's
  expect_resolves(GetParam(), eight.V, eight.F);
  const TriangleArrays refined = loop_subdivision(eight.V, eight.F, 3);
  expect_resolves(GetParam(), refined.V, refined.F);
}

TEST_P(EightExample, SatisfiesGaussBonnetOnTheExampleMesh) {
  const ValidatedMesh eight = require_valid(read_mesh(test::example("eight.obj")));
  expect_resolves(GetParam(), eight.V, eight.F);
}

TEST(EightExampleMesh, IsThreeLoopRoundsOfTheSharedEight) {
  const ValidatedMesh coarse = require_valid(read_mesh(test::shared_mesh("eight.off")));
  const TriangleArrays refined = loop_subdivision(coarse.V, coarse.F, 3);
  const ValidatedMesh example = require_valid(read_mesh(test::example("eight.obj")));
  ASSERT_EQ(example.V.rows(), refined.V.rows());
  ASSERT_EQ(example.F.rows(), refined.F.rows());
  EXPECT_EQ(example.F, refined.F);
  EXPECT_LE((example.V - refined.V).cwiseAbs().maxCoeff(), 1e-12);   // stale file, not rounding (17 digits)
}

INSTANTIATE_TEST_SUITE_P(Paper, EightExample,
                         ::testing::Values(Expected{"eight-1.cones.json", 1, 12}, Expected{"eight-4.cones.json", 4, 6},
                                           Expected{"eight-8.cones.json", 8, 5}));

}  // namespace
}  // namespace rq
