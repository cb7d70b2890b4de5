// Geometry shared by the parts of decompose() (decompose.hpp).
#include <algorithm>
#include <cmath>

#include "classify/decompose.hpp"
#include "mesh/bbox.hpp"

namespace funsheet::classify::parts {

Context::Context(const BRep& brep, const CurveTypes& types) : b(brep), t(types) {
  scale = bbox_diag(brep);
  tol = 1e-7 * scale;
}

const detail::Solid& Context::solid() const {
  if (!solid_) solid_ = std::make_unique<detail::Solid>(b);
  return *solid_;
}

namespace {
/// The polygon without the corners that lie within tol of the segment of their neighbours
/// (in a model given in rounded coordinates, a section keeps such corners where the plane
/// crosses an edge of a boundary triangle).
std::vector<Vec3> without_flat_corners(std::vector<Vec3> p, double tol) {
  for (bool changed = true; changed && p.size() > 3;) {
    changed = false;
    for (size_t k = 0; k < p.size() && p.size() > 3; ++k) {
      const Vec3 &a = p[(k + p.size() - 1) % p.size()], &c = p[(k + 1) % p.size()];
      const Vec3 e = c - a;
      const double L2 = dot(e, e);
      const double t = L2 > 0 ? dot(p[k] - a, e) / L2 : 0;
      if (t > 0 && t < 1 && norm(a + e * t - p[k]) <= tol) {
        p.erase(p.begin() + static_cast<long>(k));
        changed = true;
      }
    }
  }
  return p;
}

}  // namespace

double bbox_diag(const BRep& b) { return b.points.empty() ? 1 : bbox_diagonal(b.points); }

// Three well-spread points of a point set and whether all lie on their plane (within tol).
bool fit_plane(const std::vector<Vec3>& pts, double tol, std::array<Vec3, 3>& plane, Vec3& normal) {
  if (pts.size() < 3) return false;
  std::size_t i1 = 0, i2 = 0;
  double best = -1;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (double d = norm(pts[i] - pts[0]); d > best) best = d, i1 = i;
  best = -1;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (double d = norm(cross(pts[i1] - pts[0], pts[i] - pts[0])); d > best) best = d, i2 = i;
  Vec3 n = cross(pts[i1] - pts[0], pts[i2] - pts[0]);
  if (!(norm(n) > tol * norm(pts[i1] - pts[0]))) return false;  // collinear
  n = normalized(n);
  for (const Vec3& p : pts)
    if (std::abs(dot(p - pts[0], n)) > tol) return false;
  plane = {pts[0], pts[i1], pts[i2]};
  normal = n;
  return true;
}

/// The polygons without the corners that rounding to doubles made one with the previous
/// (the plane crossing a facet at, or within rounding of, its corner: a model vertex within
/// rounding of the plane gives exact section points 1e-16 apart), and without the polygons
/// left with fewer than 3 corners.
std::vector<std::vector<Vec3>> without_rounded_corners(std::vector<std::vector<Vec3>> polygons, double eps) {
  std::vector<std::vector<Vec3>> out;
  for (auto& q : polygons) {
    std::vector<Vec3> r;
    for (const Vec3& x : q)
      if (r.empty() || norm(x - r.back()) > eps) r.push_back(x);
    while (r.size() > 1 && norm(r.front() - r.back()) <= eps) r.pop_back();
    if (r.size() >= 3) out.push_back(std::move(r));
  }
  return out;
}

std::string vname(const BRep& b, int v) { return std::to_string(b.vertices[v].point); }

// The curves with a segment running along the segment a-c (collinear, sharing a stretch).
std::vector<int> curves_along(const BRep& b, const Vec3& a, const Vec3& c, double tol) {
  std::vector<int> out;
  const Vec3 d = c - a;
  const double L2 = dot(d, d);
  if (L2 == 0) return out;
  auto off = [&](const Vec3& x) { return norm(cross(d, x - a)) / std::sqrt(L2); };
  for (size_t k = 0; k < b.curves.size(); ++k) {
    const auto& pts = b.curves[k].points;
    for (size_t j = 0; j + 1 < pts.size(); ++j) {
      const Vec3 &p = b.points[pts[j]], &q = b.points[pts[j + 1]];
      if (off(p) > tol || off(q) > tol) continue;
      double u0 = dot(p - a, d) / L2, u1 = dot(q - a, d) / L2;
      if (u0 > u1) std::swap(u0, u1);
      if (std::min(u1, 1.0) - std::max(u0, 0.0) > 1e-6) {
        out.push_back(static_cast<int>(k));
        break;
      }
    }
  }
  return out;
}

// Whether two sets of polygons have the same corners (within tol), whatever their order,
// once the corners within tol of their neighbours' segment are dropped.
bool same_polygons(const std::vector<std::vector<Vec3>>& a0, const std::vector<std::vector<Vec3>>& c0, double tol) {
  if (a0.size() != c0.size()) return false;
  std::vector<std::vector<Vec3>> a, c;
  for (const auto& p : a0) a.push_back(without_flat_corners(p, tol));
  for (const auto& p : c0) c.push_back(without_flat_corners(p, tol));
  auto covers = [&](const std::vector<Vec3>& p, const std::vector<Vec3>& q) {
    for (const Vec3& x : p)
      if (std::none_of(q.begin(), q.end(), [&](const Vec3& y) { return norm(x - y) <= tol; })) return false;
    return true;
  };
  for (const auto& p : a) {
    bool found = false;
    for (const auto& q : c) found = found || (p.size() == q.size() && covers(p, q) && covers(q, p));
    if (!found) return false;
  }
  return true;
}

/// The polygon as its shape: corners within tol of the previous one merged, then the corners
/// within tol of their neighbours' segment dropped. A section computed in rounded coordinates
/// (a rotated model) keeps a corner wherever the plane crosses a boundary triangle's edge or
/// vertex, so the same section can come as 4 corners or as 8 (two of them doubled); this is
/// the one form both give.
std::vector<Vec3> polygon_shape(const std::vector<Vec3>& q, double tol) {
  std::vector<Vec3> p;
  for (const Vec3& x : q)
    if (p.empty() || norm(x - p.back()) > tol) p.push_back(x);
  while (p.size() > 1 && norm(p.front() - p.back()) <= tol) p.pop_back();
  return without_flat_corners(std::move(p), tol);
}

// Whether a section meets the boundary cleanly: no model vertex (other than the chain's)
// lies inside one of the edges of its shape (polygon_shape), away from the edge's ends. The
// shape, not the computed corners: a model vertex that the plane passes through becomes a
// corner of the computed polygon or not depending on rounding (on the orientation of the
// model), and it is on the section's border either way.
bool clean_section(const BRep& b, const std::vector<std::vector<Vec3>>& polys0, const std::vector<int>& own,
                   double tol) {
  std::vector<std::vector<Vec3>> polys;
  for (const auto& q : polys0) polys.push_back(polygon_shape(q, tol));
  for (size_t v = 0; v < b.vertices.size(); ++v) {
    if (std::find(own.begin(), own.end(), static_cast<int>(v)) != own.end()) continue;
    const Vec3& p = b.points[b.vertices[v].point];
    for (const auto& q : polys)
      for (size_t k = 0; k < q.size(); ++k) {
        const Vec3 &a = q[k], &c = q[(k + 1) % q.size()];
        if (norm(p - a) <= tol || norm(p - c) <= tol) continue;
        const Vec3 d = c - a;
        const double L2 = dot(d, d);
        if (L2 == 0) continue;
        const double u = dot(p - a, d) / L2;
        if (u > 0 && u < 1 && norm(a + d * u - p) <= tol) return false;
      }
  }
  return true;
}

}  // namespace funsheet::classify::parts
