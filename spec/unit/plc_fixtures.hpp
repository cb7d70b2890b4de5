#pragma once
// Small hand-built BReps and cut polygons for the PLC and generator tests.
#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "generate/plc.hpp"
#include "model/brep.hpp"
#include "model/read_model.hpp"

namespace funsheet::testing {

/// The BRep of a polyhedron given by points and outward polygons (here every polygon is
/// its own surface, surface id = polygon index: no two polygons are coplanar neighbours).
inline BRep polyhedron(std::vector<Vec3> pts, std::vector<std::vector<Index>> polys) {
  return build_brep(std::move(pts), std::move(polys), "test-model");
}

/// The box [0,a] x [0,b] x [0,c]; surfaces 0..5 = x=0, x=a, y=0, y=b, z=0, z=a.
inline BRep box_brep(double a = 1, double b = 1, double c = 1) {
  return polyhedron({{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0}, {0, 0, c}, {a, 0, c}, {a, b, c}, {0, b, c}},
                    {{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}});
}

/// The convex polygon where the plane n.x = d meets the box [0,1]^3 (corners sorted
/// around their centroid), computed in doubles: its corners land near, not exactly on,
/// the box's edges, as a classification's would.
inline std::vector<Vec3> plane_section_of_unit_cube(Vec3 n, double d) {
  static const int E[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                               {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  const Vec3 C[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  std::vector<Vec3> pts;
  for (auto& e : E) {
    double fa = dot(n, C[e[0]]) - d, fb = dot(n, C[e[1]]) - d;
    if ((fa < 0) == (fb < 0) || fa == fb) continue;
    double t = fa / (fa - fb);
    pts.push_back(C[e[0]] + (C[e[1]] - C[e[0]]) * t);
  }
  if (pts.size() < 3) return {};
  Vec3 c{0, 0, 0};
  for (auto& p : pts) c += p;
  c = c / static_cast<double>(pts.size());
  Vec3 u = normalized(pts[0] - c), v = cross(normalized(n), u);
  std::sort(pts.begin(), pts.end(), [&](const Vec3& p, const Vec3& q) {
    return std::atan2(dot(p - c, v), dot(p - c, u)) < std::atan2(dot(q - c, v), dot(q - c, u));
  });
  pts.erase(std::unique(pts.begin(), pts.end(), [](const Vec3& p, const Vec3& q) { return norm(p - q) < 1e-12; }),
            pts.end());
  return pts;
}

inline double polygon_area(const std::vector<Vec3>& p) {
  Vec3 s{0, 0, 0};
  for (size_t i = 0; i < p.size(); ++i) s += cross(p[i], p[(i + 1) % p.size()]);
  return 0.5 * norm(s);
}

/// A rigid motion: the rotation of the unit quaternion (x, y, z, w), then the translation t,
/// in doubles (as docs/generator.md's "Rigid motions" measurement moves the corpus models).
struct RigidMotion {
  double x, y, z, w;
  Vec3 t;
  Vec3 operator()(const Vec3& p) const {
    return Vec3{(1 - 2 * (y * y + z * z)) * p.x + 2 * (x * y - z * w) * p.y + 2 * (x * z + y * w) * p.z,
                2 * (x * y + z * w) * p.x + (1 - 2 * (x * x + z * z)) * p.y + 2 * (y * z - x * w) * p.z,
                2 * (x * z - y * w) * p.x + 2 * (y * z + x * w) * p.y + (1 - 2 * (x * x + y * y)) * p.z} +
           t;
  }
};

/// Total triangle area of the PLC per marker.
inline std::map<int, double> area_per_marker(const generate::Plc& plc) {
  std::map<int, double> a;
  for (size_t t = 0; t < plc.triangles.size(); ++t) {
    const auto& v = plc.triangles[t];
    a[plc.markers[t]] += 0.5 * norm(cross(plc.points[v[1]] - plc.points[v[0]], plc.points[v[2]] - plc.points[v[0]]));
  }
  return a;
}

}  // namespace funsheet::testing
