#pragma once
/// @file union_find.hpp
/// Disjoint sets over 0 … n−1 with path halving; the smaller index is the root, so the root of a
/// set does not depend on the order of unions. Shared by the surface inspection and input repair.
#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

namespace zome {

class UnionFind {
public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::size_t(0)); }
  std::size_t find(std::size_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

private:
  std::vector<std::size_t> parent_;
};

}  // namespace zome
