#pragma once
// The axis-aligned bounding box of a point set and its diagonal: the length scale that
// relative tolerances (welding, planarity, snapping) are fractions of.
#include <algorithm>
#include <span>

#include "mesh/hex_mesh.hpp"

namespace funsheet {

struct BBox {
  Vec3 lo{}, hi{};
  bool empty = true;
  void add(const Vec3& p) {
    if (empty) {
      lo = hi = p;
      empty = false;
      return;
    }
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  /// 0 for an empty box (and for a single point).
  double diagonal() const { return empty ? 0 : norm(hi - lo); }
};

/// The bounding-box diagonal of `points`; 0 when there are none.
inline double bbox_diagonal(std::span<const Vec3> points) {
  BBox b;
  for (const Vec3& p : points) b.add(p);
  return b.diagonal();
}

}  // namespace funsheet
