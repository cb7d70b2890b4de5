#pragma once
// Union-find over 0..n-1 with path halving; the root of a class is its smallest member, so
// class ids derived from roots are stable for a given input order.
#include <algorithm>
#include <numeric>
#include <vector>

#include "mesh/hex_mesh.hpp"

namespace funsheet {

struct UnionFind {
  std::vector<Index> p;
  explicit UnionFind(size_t n) : p(n) { std::iota(p.begin(), p.end(), 0); }
  Index find(Index i) {
    while (p[i] != i) i = p[i] = p[p[i]];
    return i;
  }
  void join(Index a, Index b) {
    a = find(a);
    b = find(b);
    if (a != b) p[std::max(a, b)] = std::min(a, b);
  }
};

}  // namespace funsheet
