// Bounded Loop subdivision (src/pipeline/refine.cpp).
#include "ricciquad/pipeline/refine.h"

#include <gtest/gtest.h>

#include "ricciquad/core/error.h"

namespace rq {
namespace {

TEST(RefineMesh, CountsAndKeptBoundaryCorners) {
  const TriangleArrays grid = grid_rectangle(3, 2, 3.0, 2.0);
  const TriangleArrays once = refine_mesh(grid.V, grid.F, 1);
  EXPECT_EQ(once.F.rows(), 4 * grid.F.rows());
  EXPECT_EQ(once.V.rows(), grid.V.rows() + 23);   // one new vertex per edge: E = V + F − χ = 23
  EXPECT_TRUE(once.V.row(0).isApprox(grid.V.row(0)));   // corners stay
  const TriangleArrays twice = refine_mesh(grid.V, grid.F, 2);
  EXPECT_EQ(twice.F.rows(), 16 * grid.F.rows());
}

TEST(RefineMesh, RefusesZeroRounds) {
  const TriangleArrays grid = grid_rectangle(1, 1, 1.0, 1.0);
  EXPECT_THROW(refine_mesh(grid.V, grid.F, 0), InputError);
}

TEST(RefineMesh, RefusesMoreThanFiftyMillionFacesAndSaysWhatFits) {
  const TriangleArrays grid = grid_rectangle(10, 10, 1.0, 1.0);   // 200 faces: 200·4^9 ≈ 52M
  try {
    refine_mesh(grid.V, grid.F, 9);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--times 8"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rq
