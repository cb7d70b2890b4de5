#pragma once
// Helpers of the cut tests (cuts_*_test.cpp).
#include <vector>

#include "mesh/hex_mesh.hpp"

namespace funsheet::test {

/// Area of a planar polygon (Newell's vector, halved).
inline double polygon_area(const std::vector<Vec3>& p) {
  Vec3 s{0, 0, 0};
  for (size_t i = 0; i < p.size(); ++i) s += cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * norm(s);
}

}  // namespace funsheet::test
