// RayIndex (ray_index.hpp): a bounding volume hierarchy of the model's fan triangles, split at
// the median of their centres along the longest side, at most 4 triangles per leaf.
#include "classify/ray_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace funsheet::classify::detail {

void RayIndex::Box::add(const Vec3& p) {
  lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
  hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
}

/// Whether the ray o + t d (inv = 1 / d) meets the box, padded by pad, for some t in [t0, t1]
/// (slabs; a slab the ray runs parallel to is met when o lies in it).
bool RayIndex::Box::hit(const Vec3& o, const Vec3& inv, double t0, double t1, double pad) const {
  for (int a = 0; a < 3; ++a) {
    double ta = (lo[a] - pad - o[a]) * inv[a], tb = (hi[a] + pad - o[a]) * inv[a];
    if (std::isnan(ta) || std::isnan(tb)) {
      if (o[a] < lo[a] - pad || o[a] > hi[a] + pad) return false;
      continue;
    }
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta), t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

RayIndex::RayIndex(const BRep& b) : b_(b) {
  for (std::size_t p = 0; p < b.polygons.size(); ++p)
    for (std::size_t k = 1; k + 1 < b.polygons[p].size(); ++k) tris_.push_back({p, k});
  std::vector<Box> boxes(tris_.size());
  std::vector<Vec3> centres(tris_.size());
  for (std::size_t i = 0; i < tris_.size(); ++i) {
    const auto& poly = b.polygons[tris_[i].polygon];
    for (Index v : {poly[0], poly[tris_[i].k], poly[tris_[i].k + 1]}) boxes[i].add(b.points[v]);
    centres[i] = (boxes[i].lo + boxes[i].hi) * 0.5;
  }
  std::vector<std::size_t> order(tris_.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  if (order.empty()) return;
  nodes_.resize(1);
  build(0, order, 0, order.size(), boxes, centres);
  pad_ = 1e-9 * norm(nodes_[0].box.hi - nodes_[0].box.lo);
  std::vector<Tri> sorted;  // leaves index the triangles in `order`'s order
  for (std::size_t i : order) sorted.push_back(tris_[i]);
  tris_ = std::move(sorted);
}

void RayIndex::build(std::size_t id, std::vector<std::size_t>& order, std::size_t lo, std::size_t hi,
                     const std::vector<Box>& boxes, const std::vector<Vec3>& centres) {
  Box box;
  for (std::size_t i = lo; i < hi; ++i) box.add(boxes[order[i]]);
  nodes_[id].box = box;
  if (hi - lo <= 4) {
    nodes_[id].first = lo, nodes_[id].count = hi - lo;
    return;
  }
  const Vec3 ext = box.hi - box.lo;
  const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : ext.y >= ext.z ? 1 : 2;
  const std::size_t mid = (lo + hi) / 2;
  std::nth_element(order.begin() + static_cast<long>(lo), order.begin() + static_cast<long>(mid),
                   order.begin() + static_cast<long>(hi),
                   [&](std::size_t x, std::size_t y) { return centres[x][axis] < centres[y][axis]; });
  const std::size_t children = nodes_.size();
  nodes_.resize(children + 2);
  nodes_[id].first = children, nodes_[id].count = 0;
  build(children, order, lo, mid, boxes, centres);
  build(children + 1, order, mid, hi, boxes, centres);
}

double RayIndex::first_hit(const Vec3& o, const Vec3& d, Index skip, Index skip2, double smin, int& surface,
                           std::size_t& polygon) const {
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_p = 0, best_k = 0;
  surface = -1;
  if (nodes_.empty()) return -1;
  const Vec3 inv{1 / d.x, 1 / d.y, 1 / d.z};
  std::vector<std::size_t> stack{0};
  while (!stack.empty()) {
    const Node& n = nodes_[stack.back()];
    stack.pop_back();
    if (!n.box.hit(o, inv, smin, best, pad_)) continue;
    if (n.count == 0) {
      stack.push_back(n.first);
      stack.push_back(n.first + 1);
      continue;
    }
    for (std::size_t i = n.first; i < n.first + n.count; ++i) {
      const std::size_t p = tris_[i].polygon, k = tris_[i].k;
      const auto& poly = b_.polygons[p];
      if (std::find(poly.begin(), poly.end(), skip) != poly.end() || std::find(poly.begin(), poly.end(), skip2) != poly.end())
        continue;
      const Vec3 &a = b_.points[poly[0]], e1 = b_.points[poly[k]] - a, e2 = b_.points[poly[k + 1]] - a;
      const Vec3 h = cross(d, e2);
      const double det = dot(e1, h);
      if (std::abs(det) < 1e-300) continue;
      const Vec3 sv = o - a;
      const double u = dot(sv, h) / det;
      if (u < -1e-12 || u > 1 + 1e-12) continue;
      const Vec3 q = cross(sv, e1);
      const double v = dot(d, q) / det;
      if (v < -1e-12 || u + v > 1 + 1e-12) continue;
      const double s = dot(e2, q) / det;
      if (s > smin && (s < best || (s == best && (p < best_p || (p == best_p && k < best_k))))) {
        best = s, best_p = p, best_k = k;
        surface = b_.polygon_surface[p], polygon = p;
      }
    }
  }
  return surface < 0 ? -1 : best;
}

}  // namespace funsheet::classify::detail
