// Union–find with path halving and union by size.
#include "ricciquad/mesh/disjoint_sets.h"

#include <numeric>
#include <utility>

namespace rq {

DisjointSets::DisjointSets(int n) : parent_(static_cast<std::size_t>(n)), setSize_(static_cast<std::size_t>(n), 1) {
  std::iota(parent_.begin(), parent_.end(), 0);
}

int DisjointSets::find(int x) {
  while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
  return x;
}

bool DisjointSets::unite(int a, int b) {
  a = find(a);
  b = find(b);
  if (a == b) return false;
  if (setSize_[a] < setSize_[b]) std::swap(a, b);
  parent_[b] = a;
  setSize_[a] += setSize_[b];
  return true;
}

}  // namespace rq
