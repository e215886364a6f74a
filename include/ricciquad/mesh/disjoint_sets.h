// Disjoint sets (union–find) over 0..n−1, shared by welding, fan and component checks.
#pragma once
#include <vector>

namespace rq {

/// Union–find with path halving and union by size (Tarjan 1975): near-constant time per call.
class DisjointSets {
 public:
  explicit DisjointSets(int n);
  /// Representative of x's set.
  int find(int x);
  /// Merges the sets of a and b; returns false when they were already one set.
  bool unite(int a, int b);
  int size() const { return static_cast<int>(parent_.size()); }

 private:
  std::vector<int> parent_, setSize_;
};

}  // namespace rq
