#pragma once
// The model made exactly planar, in CGAL's exact kernel, for the two places that compute
// with it exactly (the cut sections, src/classify/cuts.cpp, and the PLC,
// src/generate/plc.cpp). Include it only there: it pulls in CGAL.
//
// A model given in doubles has planar faces only up to rounding when they are slanted
// (any rotated model; most CAD exports): a plane through three points of a face leaves its
// other points off by about 1e-16 of its size, and exact predicates take that for
// geometry (slivers in sections, facets that cross). Here each surface gets one exact
// plane (through three of its points when all its points lie on it exactly, as in a model
// written with exact coordinates; else its fitted plane, dot(normal, x) = offset) and each
// point is moved onto the planes of the surfaces it lies on: projected onto the one plane,
// onto the line of two, or put at the common point of three (the three most independent,
// for a vertex of more). The points of an imprinted axial plane (BRep::axial_planes, a CAD
// part's) are put on it too, the plane being exact through its three points: the cut's
// section then runs along the facets' edges there. A model whose faces are exactly planar
// (and has no such plane) is unchanged.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "model/brep.hpp"

namespace funsheet {

struct ExactPlanarModel {
  using K = CGAL::Exact_predicates_exact_constructions_kernel;
  std::vector<std::optional<K::Plane_3>> planes;  // per surface (none for a curved one)
  std::vector<K::Point_3> points;                 // per input point, on its surfaces' planes
  std::vector<Vec3> approx;                       // the same, rounded to doubles
};

inline ExactPlanarModel exact_planar(const BRep& b) {
  using K = ExactPlanarModel::K;
  ExactPlanarModel out;
  auto p3 = [](const Vec3& v) { return K::Point_3(v.x, v.y, v.z); };
  out.planes.resize(b.surfaces.size());
  for (std::size_t s = 0; s < b.surfaces.size(); ++s) {
    const BRep::Surface& S = b.surfaces[s];
    if (!S.planar) continue;
    std::vector<Index> pts;
    for (Index pi : S.polygons)
      if (pi >= 0 && pi < static_cast<Index>(b.polygons.size()))
        for (Index v : b.polygons[pi])
          if (v >= 0 && v < static_cast<Index>(b.points.size())) pts.push_back(v);
    std::sort(pts.begin(), pts.end());
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    std::optional<K::Plane_3> exact;
    for (std::size_t k = 2; k < pts.size() && !exact; ++k)
      if (pts.size() >= 3 && !CGAL::collinear(p3(b.points[pts[0]]), p3(b.points[pts[1]]), p3(b.points[pts[k]])))
        exact = K::Plane_3(p3(b.points[pts[0]]), p3(b.points[pts[1]]), p3(b.points[pts[k]]));
    if (exact)
      for (Index v : pts)
        if (!exact->has_on(p3(b.points[v]))) {
          exact.reset();
          break;
        }
    if (exact) {
      // Oriented as the surface (outward).
      const auto n = exact->orthogonal_vector();
      const double d = CGAL::to_double(n.x()) * S.normal.x + CGAL::to_double(n.y()) * S.normal.y +
                       CGAL::to_double(n.z()) * S.normal.z;
      out.planes[s] = d >= 0 ? *exact : exact->opposite();
    } else {
      out.planes[s] = K::Plane_3(S.normal.x, S.normal.y, S.normal.z, -S.offset);
    }
  }
  // The planes at each point: its planar surfaces' (ids as surface ids), then the axial
  // planes it is on (ids from surfaces.size()).
  std::vector<K::Plane_3> plane(b.surfaces.size(), K::Plane_3(0, 0, 1, 0));
  std::vector<Vec3> plane_normal(b.surfaces.size());
  for (std::size_t s = 0; s < b.surfaces.size(); ++s)
    if (out.planes[s]) plane[s] = *out.planes[s], plane_normal[s] = b.surfaces[s].normal;
  std::vector<std::vector<int>> at(b.points.size());
  for (std::size_t pi = 0; pi < b.polygons.size(); ++pi) {
    const int s = pi < b.polygon_surface.size() ? b.polygon_surface[pi] : -1;
    if (s < 0 || s >= static_cast<int>(b.surfaces.size()) || !out.planes[s]) continue;
    for (Index v : b.polygons[pi])
      if (v >= 0 && v < static_cast<Index>(b.points.size()) &&
          std::find(at[v].begin(), at[v].end(), s) == at[v].end())
        at[v].push_back(s);
  }
  for (const BRep::AxialPlane& a : b.axial_planes) {
    const K::Plane_3 pl(p3(a.through[0]), p3(a.through[1]), p3(a.through[2]));
    if (pl.is_degenerate()) continue;
    plane.push_back(pl);
    plane_normal.push_back(a.normal);
    for (Index v : a.points)
      if (v >= 0 && v < static_cast<Index>(b.points.size())) at[v].push_back(static_cast<int>(plane.size()) - 1);
  }
  out.points.reserve(b.points.size());
  for (std::size_t v = 0; v < b.points.size(); ++v) {
    const K::Point_3 p = p3(b.points[v]);
    const std::vector<int>& S = at[v];
    std::optional<K::Point_3> q;
    bool on_all = true;
    for (int s : S) on_all = on_all && plane[s].has_on(p);
    if (on_all) q = p;
    auto normal = [&](int s) { return plane_normal[s]; };
    if (!q && S.size() >= 3) {
      // The three most independent planes.
      double best = 0;
      std::array<int, 3> pick{-1, -1, -1};
      for (std::size_t i = 0; i < S.size(); ++i)
        for (std::size_t j = i + 1; j < S.size(); ++j)
          for (std::size_t k = j + 1; k < S.size(); ++k) {
            const double det = std::abs(dot(normal(S[i]), cross(normal(S[j]), normal(S[k]))));
            if (det > best) best = det, pick = {S[i], S[j], S[k]};
          }
      if (best > 1e-9)
        if (auto r = CGAL::intersection(plane[pick[0]], plane[pick[1]], plane[pick[2]]))
          if (const K::Point_3* x = boost::get<K::Point_3>(&*r)) q = *x;
    }
    if (!q && S.size() >= 2) {
      // The two most independent planes: the point onto their line.
      double best = 0;
      std::array<int, 2> pick{-1, -1};
      for (std::size_t i = 0; i < S.size(); ++i)
        for (std::size_t j = i + 1; j < S.size(); ++j) {
          const double c = norm(cross(normal(S[i]), normal(S[j])));
          if (c > best) best = c, pick = {S[i], S[j]};
        }
      if (best > 1e-9)
        if (auto r = CGAL::intersection(plane[pick[0]], plane[pick[1]]))
          if (const K::Line_3* l = boost::get<K::Line_3>(&*r)) q = l->projection(p);
    }
    if (!q && !S.empty()) q = plane[S.front()].projection(p);
    out.points.push_back(q ? *q : p);
  }
  for (const auto& p : out.points)
    out.approx.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
  return out;
}

}  // namespace funsheet
