// Union-find over 0..n-1 with path halving; the smaller root wins, so roots are deterministic.
#pragma once

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace erlangen {

struct DisjointSets {
  std::vector<std::int32_t> parent;

  explicit DisjointSets(std::int32_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }

  std::int32_t find(std::int32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }

  // Joins the sets of a and b; false when they were already one.
  bool unite(std::int32_t a, std::int32_t b) {
    a = find(a), b = find(b);
    if (a == b) return false;
    parent[std::max(a, b)] = std::min(a, b);
    return true;
  }
};

}  // namespace erlangen
