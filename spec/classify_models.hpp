#pragma once
// Small solids built in code for the classification tests (outward, counter-clockwise
// polygons), turned into BReps by the model reader's build_brep.
#include <cmath>
#include <string>
#include <vector>

#include "model/read_model.hpp"

namespace funsheet::testmodels {

struct Soup {
  std::vector<Vec3> points;
  std::vector<std::vector<Index>> polygons;
  BRep brep(const std::string& name = "test model") const { return build_brep(points, polygons, name); }
};

/// Prism (or frustum, top scaled by `scale` about (cx, cy)) over a counter-clockwise simple
/// polygon: points 0..n-1 bottom (z = 0), n..2n-1 top (z = h).
inline Soup extrusion(const std::vector<std::array<double, 2>>& poly, double h, double scale = 1,
                      double cx = 0, double cy = 0) {
  Soup s;
  const Index n = static_cast<Index>(poly.size());
  for (const auto& p : poly) s.points.push_back({p[0], p[1], 0});
  for (const auto& p : poly) s.points.push_back({cx + scale * (p[0] - cx), cy + scale * (p[1] - cy), h});
  std::vector<Index> bottom, top;
  for (Index i = n - 1; i >= 0; --i) bottom.push_back(i);
  for (Index i = 0; i < n; ++i) top.push_back(n + i);
  s.polygons.push_back(bottom);
  s.polygons.push_back(top);
  for (Index i = 0; i < n; ++i) s.polygons.push_back({i, (i + 1) % n, n + (i + 1) % n, n + i});
  return s;
}

/// Pyramid over a counter-clockwise polygon (points 0..n-1, z = 0) with apex n; with
/// `bipyramid`, a second apex n+1 below.
inline Soup pyramid(const std::vector<std::array<double, 2>>& poly, Vec3 apex, bool bipyramid = false,
                    Vec3 bottom_apex = {}) {
  Soup s;
  const Index n = static_cast<Index>(poly.size());
  for (const auto& p : poly) s.points.push_back({p[0], p[1], 0});
  s.points.push_back(apex);
  if (bipyramid) s.points.push_back(bottom_apex);
  if (!bipyramid) {
    std::vector<Index> base;
    for (Index i = n - 1; i >= 0; --i) base.push_back(i);
    s.polygons.push_back(base);
  }
  for (Index i = 0; i < n; ++i) s.polygons.push_back({i, (i + 1) % n, n});
  if (bipyramid)
    for (Index i = 0; i < n; ++i) s.polygons.push_back({(i + 1) % n, i, n + 1});
  return s;
}

/// Fig. 12: a four-sided pyramid. Base corners 0..3 counter-clockwise, apex 4.
inline Soup fig12_pyramid() { return pyramid({{{0, 0}}, {{2, 0}}, {{2, 2}}, {{0, 2}}}, {1, 1, 1.5}); }

inline Soup cube() { return extrusion({{{0, 0}}, {{1, 0}}, {{1, 1}}, {{0, 1}}}, 1); }

/// Extruded L (three unit squares); the concave vertical edge is at (1,1): points 3 and 9.
inline Soup extruded_l() {
  return extrusion({{{0, 0}}, {{2, 0}}, {{2, 1}}, {{1, 1}}, {{1, 2}}, {{0, 2}}}, 1);
}

/// A Z profile extruded along z by 1: the bars [0,7]x[0,4] and [3,10]x[4,8]. Its two concave
/// curves are at (7,4) (points 2, 10) and (3,4) (points 6, 14); the faces y = 4 beside them
/// (x in [7,10] facing -y, x in [0,3] facing +y) lie on one plane, facing each other.
inline Soup z_profile() {
  return extrusion({{{0, 0}}, {{7, 0}}, {{7, 4}}, {{10, 4}}, {{10, 8}}, {{3, 8}}, {{3, 4}}, {{0, 4}}}, 1);
}

/// The cube [0,2]^3 with the corner cube [1,2]^3 removed: point 7 = (1,1,1) has three
/// concave curves (to points 9, 11, 13).
inline Soup notched_box() {
  Soup s;
  s.points = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}, {0, 0, 2}, {2, 0, 2}, {0, 2, 2},
              {1, 1, 1}, {2, 2, 1}, {2, 1, 1}, {2, 1, 2}, {1, 2, 1}, {1, 2, 2}, {1, 1, 2}};
  s.polygons = {{0, 1, 5, 4},          {0, 4, 6, 3},           {0, 3, 2, 1},
                {1, 2, 8, 9, 10, 5},   {3, 6, 12, 11, 8, 2},   {4, 5, 10, 13, 12, 6},
                {7, 11, 12, 13},       {7, 13, 10, 9},         {7, 9, 8, 11}};
  return s;
}

/// Square pit: the box [0,2]^2 x [0,1] with an inverted square pyramid (apex (1,1,0.5),
/// rim [0.5,1.5]^2 at z = 1) removed from its top. Apex = point 12: four concave curves.
inline Soup pit_box() {
  Soup s;
  s.points = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0},          // 0-3 bottom
              {0, 0, 1}, {2, 0, 1}, {2, 2, 1}, {0, 2, 1},          // 4-7 top corners
              {0.5, 0.5, 1}, {1.5, 0.5, 1}, {1.5, 1.5, 1}, {0.5, 1.5, 1},  // 8-11 rim
              {1, 1, 0.5}};                                        // 12 apex
  s.polygons = {{0, 3, 2, 1},                                      // bottom
                {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7},  // walls
                {4, 5, 9, 8}, {5, 6, 10, 9}, {6, 7, 11, 10}, {7, 4, 8, 11},  // top ring
                {8, 9, 12}, {9, 10, 12}, {10, 11, 12}, {11, 8, 12}};         // pit
  return s;
}

}  // namespace funsheet::testmodels
