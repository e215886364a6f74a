// Union–find: merging, idempotent unions, transitivity.
#include "ricciquad/mesh/disjoint_sets.h"

#include <gtest/gtest.h>

namespace rq {
namespace {

TEST(DisjointSets, StartsAsSingletons) {
  DisjointSets s(4);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(s.find(i), i);
}

TEST(DisjointSets, UnionsAreTransitiveAndReportedOnce) {
  DisjointSets s(6);
  EXPECT_TRUE(s.unite(0, 1));
  EXPECT_TRUE(s.unite(2, 1));
  EXPECT_FALSE(s.unite(0, 2));
  EXPECT_TRUE(s.unite(4, 5));
  EXPECT_EQ(s.find(0), s.find(2));
  EXPECT_EQ(s.find(4), s.find(5));
  EXPECT_NE(s.find(0), s.find(4));
  EXPECT_NE(s.find(3), s.find(0));
}

TEST(DisjointSets, LongChainCollapses) {
  const int n = 100000;
  DisjointSets s(n);
  for (int i = 1; i < n; ++i) s.unite(i - 1, i);
  const int root = s.find(0);
  for (int i = 0; i < n; i += 997) EXPECT_EQ(s.find(i), root);
}

}  // namespace
}  // namespace rq
