#pragma once
// The first hit of a ray with a model's polygons, through a bounding volume hierarchy of its
// fan triangles: the rulings of a curved surface's extension (ruled_extension.cpp) are shot
// by the thousand, and a part read from CAD has thousands of facets.
#include <cmath>
#include <cstddef>
#include <vector>

#include "model/brep.hpp"

namespace funsheet::classify::detail {

class RayIndex {
 public:
  explicit RayIndex(const BRep& b);

  /// First hit of the ray o + s d (s > smin) with the model's polygons, fan-triangulated
  /// (Moller-Trumbore, edges within 1e-12 of the barycentric range), skipping those with a
  /// corner `skip` or `skip2` (a ruling's foot's, or the ends of the curve segment it stands
  /// on): s, and the hit polygon and its surface; s < 0 (surface -1) when none. Ties go to the
  /// lower polygon, then the lower fan triangle: the same hit as a scan of every polygon in
  /// order.
  double first_hit(const Vec3& o, const Vec3& d, Index skip, Index skip2, double smin, int& surface,
                   std::size_t& polygon) const;

 private:
  struct Tri {
    std::size_t polygon, k;  // fan triangle (0, k, k + 1) of the polygon
  };
  struct Box {
    Vec3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    void add(const Vec3& p);
    void add(const Box& b) { add(b.lo), add(b.hi); }
    bool hit(const Vec3& o, const Vec3& inv, double t0, double t1, double pad) const;
  };
  struct Node {
    Box box;
    std::size_t first = 0, count = 0;  // a leaf's triangles; an inner node's children at first, first + 1
  };
  void build(std::size_t id, std::vector<std::size_t>& order, std::size_t lo, std::size_t hi,
             const std::vector<Box>& boxes, const std::vector<Vec3>& centres);

  const BRep& b_;
  std::vector<Tri> tris_;
  std::vector<Node> nodes_;
  double pad_ = 0;  // boxes are met within this (1e-9 of the model's box diagonal)
};

}  // namespace funsheet::classify::detail
