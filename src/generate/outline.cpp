// Coarse PLC facets for the model's surfaces (see outline.hpp).
#include "generate/outline.hpp"

#include <algorithm>
#include <map>

#include "mesh/bbox.hpp"
#include "model/brep.hpp"

namespace funsheet::generate {
namespace {

/// The boundary of a surface's polygons as one loop of directed edges (edges used once;
/// an edge and its reverse inside the surface cancel), or empty when it is not exactly one
/// simple loop (holes, pinches).
std::vector<Index> single_outline(const BRep& m, const BRep::Surface& s) {
  std::map<std::pair<Index, Index>, int> count;
  for (Index p : s.polygons) {
    const auto& poly = m.polygons[p];
    for (size_t i = 0; i < poly.size(); ++i) ++count[{poly[i], poly[(i + 1) % poly.size()]}];
  }
  std::map<Index, Index> next;
  size_t edges = 0;
  for (const auto& [e, n] : count) {
    if (n != 1) return {};
    if (count.count({e.second, e.first})) continue;  // interior edge
    if (!next.emplace(e.first, e.second).second) return {};  // two boundary edges leave e.first
    ++edges;
  }
  if (next.empty()) return {};
  std::vector<Index> loop{next.begin()->first};
  for (;;) {
    auto it = next.find(loop.back());
    if (it == next.end()) return {};
    if (it->second == loop.front()) break;
    loop.push_back(it->second);
    if (loop.size() > edges) return {};
  }
  if (loop.size() != edges) return {};  // more than one loop
  return loop;
}

double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  Vec3 ab = b - a;
  double t = dot(p - a, ab) / dot(ab, ab);
  if (t <= 0 || t >= 1) return -1;  // not strictly between the ends: never "on" the segment
  return norm(p - (a + ab * t));
}

}  // namespace

std::vector<SurfaceFacet> surface_facets(const BRep& m, double tolerance) {
  if (tolerance <= 0) tolerance = 1e-9 * bbox_diagonal(m.points);
  const size_t S = m.surfaces.size();
  std::vector<std::vector<Index>> outline(S);
  std::vector<char> merge(S, 0);
  for (size_t s = 0; s < S; ++s) {
    if (!m.surfaces[s].planar) continue;
    outline[s] = single_outline(m, m.surfaces[s]);
    merge[s] = !outline[s].empty();
  }
  // Points inside straight curves between two merged surfaces are dropped; a surface left
  // with fewer than 3 corners is not merged, which may keep its curves' points: repeat.
  std::vector<char> drop(m.points.size(), 0);
  for (bool changed = true; changed;) {
    changed = false;
    std::fill(drop.begin(), drop.end(), 0);
    for (const BRep::Curve& c : m.curves) {
      if (c.vertices[0] < 0 || c.points.size() < 3) continue;
      if (c.surfaces[0] < 0 || c.surfaces[1] < 0 || !merge[c.surfaces[0]] || !merge[c.surfaces[1]]) continue;
      const Vec3 &a = m.points[c.points.front()], &b = m.points[c.points.back()];
      bool straight = true;
      for (size_t k = 1; k + 1 < c.points.size() && straight; ++k) {
        double d = distance_to_segment(m.points[c.points[k]], a, b);
        straight = d >= 0 && d <= tolerance;
      }
      if (straight)
        for (size_t k = 1; k + 1 < c.points.size(); ++k) drop[c.points[k]] = 1;
    }
    for (size_t s = 0; s < S; ++s) {
      if (!merge[s]) continue;
      size_t kept = std::count_if(outline[s].begin(), outline[s].end(), [&](Index p) { return !drop[p]; });
      if (kept < 3) {
        merge[s] = 0;
        changed = true;
      }
    }
  }
  std::vector<SurfaceFacet> out;
  for (size_t s = 0; s < S; ++s) {
    if (merge[s]) {
      SurfaceFacet f;
      f.surface = static_cast<int>(s);
      for (Index p : outline[s])
        if (!drop[p]) f.loop.push_back(p);
      out.push_back(std::move(f));
      continue;
    }
    for (Index p : m.surfaces[s].polygons) out.push_back({m.polygons[p], static_cast<int>(s)});
  }
  return out;
}

}  // namespace funsheet::generate
