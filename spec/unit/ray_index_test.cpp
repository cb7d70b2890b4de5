// classify::detail::RayIndex (classify/ray_index.hpp), the rulings' first hits with the model,
// measured against the scan it replaces: every fan triangle of every polygon in order, the
// same Moller-Trumbore test, the first smallest s kept (written again here on purpose: it is the
// reference). On the corpus' blind hole (a CAD part: 1,092 facets, a curved wall) and a faceted
// corpus model (nonsweepable: 14 polygons, fan-split), from random points in and around the
// box in random directions, from model points skipping their own polygons (as a
// ruling's foot does), and along the axes from model points (rulings exactly -z, through
// facet edges and corners: the ties).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "classify/ray_index.hpp"
#include "mesh/bbox.hpp"
#include "model/read_model.hpp"

using namespace funsheet;

namespace {

/// The scan: first hit of o + s d (s > smin) over the polygons in order, or -1.
double scan(const BRep& b, const Vec3& o, const Vec3& d, Index skip, Index skip2, double smin, int& surface,
            std::size_t& polygon) {
  double best = std::numeric_limits<double>::infinity();
  surface = -1;
  for (std::size_t p = 0; p < b.polygons.size(); ++p) {
    const auto& poly = b.polygons[p];
    if (std::find(poly.begin(), poly.end(), skip) != poly.end() || std::find(poly.begin(), poly.end(), skip2) != poly.end())
      continue;
    for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
      const Vec3 a = b.points[poly[0]], e1 = b.points[poly[k]] - a, e2 = b.points[poly[k + 1]] - a;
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
      if (s > smin && s < best) best = s, surface = b.polygon_surface[p], polygon = p;
    }
  }
  return surface < 0 ? -1 : best;
}

void expect_same_hits(const BRep& b) {
  const classify::detail::RayIndex rays(b);
  BBox box;
  for (const Vec3& p : b.points) box.add(p);
  const Vec3 lo = box.lo, hi = box.hi, size = hi - lo;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-0.2, 1.2), N(-1, 1);
  auto direction = [&] {
    Vec3 d{N(rng), N(rng), N(rng)};
    return d * (1 / norm(d));
  };
  int hits = 0, cases = 0;
  auto compare = [&](const Vec3& o, const Vec3& d, Index skip, double smin) {
    int s1 = -2, s2 = -2;
    std::size_t p1 = 0, p2 = 0;
    const double t1 = scan(b, o, d, skip, skip, smin, s1, p1);
    const double t2 = rays.first_hit(o, d, skip, skip, smin, s2, p2);
    ++cases;
    ASSERT_EQ(t1, t2) << "from (" << o.x << ", " << o.y << ", " << o.z << ") along (" << d.x << ", " << d.y << ", " << d.z << ")";
    ASSERT_EQ(s1, s2);
    if (s1 >= 0) {
      ASSERT_EQ(p1, p2);
      ++hits;
    }
  };
  for (int i = 0; i < 2000; ++i) {
    const Vec3 o{lo.x + U(rng) * size.x, lo.y + U(rng) * size.y, lo.z + U(rng) * size.z};
    compare(o, direction(), kNone, 0);
  }
  for (Index v = 0; v < static_cast<Index>(b.points.size()); v += 3) {
    compare(b.points[v], direction(), v, 1e-9);
    for (const Vec3& d : {Vec3{0, 0, -1}, Vec3{0, 0, 1}, Vec3{1, 0, 0}, Vec3{0, -1, 0}}) compare(b.points[v], d, v, 1e-9);
  }
  EXPECT_GT(hits, cases / 4) << "too few rays hit the model to compare";
}

}  // namespace

TEST(RayIndex, FirstHitsAreTheScansOnACadPart) {
  expect_same_hits(read_model(std::string(FUNSHEET_SOURCE_DIR) + "/corpus/cad/blind_hole.step"));
}

TEST(RayIndex, FirstHitsAreTheScansOnAFacetedModel) {
  expect_same_hits(read_model(std::string(FUNSHEET_SOURCE_DIR) + "/corpus/nonsweepable.off"));
}
