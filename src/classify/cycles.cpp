// Cycles of Type 2 curves, virtual curves, cuts and fun sheets (Sect. 3.2, 3.3 step 4).
#include "classify/cycles.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include "model/read_model.hpp"

namespace funsheet::classify {
namespace {

// Position of curve c at vertex v when arriving through end `end` of c.
int position_at(const BRep& b, int v, int c, int end) {
  const auto& cs = b.vertices[v].curves;
  int seen = 0;
  for (std::size_t k = 0; k < cs.size(); ++k)
    if (cs[k] == c) {
      // a curve with both ends at v appears twice: end 0 takes the first, end 1 the second
      if (b.curves[c].vertices[0] != b.curves[c].vertices[1] || seen == end) return static_cast<int>(k);
      ++seen;
    }
  return -1;
}

// The Type 2 curve continuing curve c through vertex v (opposite position), or -1.
int partner(const BRep& b, const CurveTypes& t, int v, int k) {
  const auto& cs = b.vertices[v].curves;
  const int n = static_cast<int>(cs.size());
  if (n % 2) return -1;
  const int k2 = (k + n / 2) % n;
  return t[cs[k2]] == 2 ? k2 : -1;
}

double bbox_diag(const BRep& b) {
  if (b.points.empty()) return 1;
  Vec3 lo = b.points[0], hi = lo;
  for (const Vec3& p : b.points) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  return norm(hi - lo);
}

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

}  // namespace

std::vector<Cycle> type2_cycles(const BRep& b, const CurveTypes& t) {
  std::vector<Cycle> out;
  std::vector<char> used(b.curves.size(), 0);
  // Walk from vertex v along curve c (leaving v); returns when the chain ends or closes.
  auto walk = [&](Cycle& cy, int v, int c) {
    const int start_c = c;
    for (;;) {
      used[c] = 1;
      cy.vertices.push_back(v);
      cy.curves.push_back(c);
      const auto& cv = b.curves[c].vertices;
      const int end = cv[0] == v && cv[1] != v ? 1 : (cv[0] == v ? 1 : 0);
      const int w = cv[end];
      const int k = position_at(b, w, c, end);
      const int k2 = k < 0 ? -1 : partner(b, t, w, k);
      const int c2 = k2 < 0 ? -1 : b.vertices[w].curves[k2];
      if (c2 == start_c && k2 >= 0) {  // back to the start: closed
        cy.closed = true;
        return;
      }
      if (c2 < 0 || used[c2]) {
        cy.vertices.push_back(w);
        return;
      }
      v = w;
      c = c2;
    }
  };
  // Open chains first, from their end with the smaller input point index.
  std::vector<int> order(b.vertices.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int x, int y) { return b.vertices[x].point < b.vertices[y].point; });
  for (int v : order) {
    const auto& cs = b.vertices[v].curves;
    for (std::size_t k = 0; k < cs.size(); ++k) {
      const int c = cs[k];
      if (t[c] != 2 || used[c] || partner(b, t, v, static_cast<int>(k)) >= 0) continue;
      Cycle cy;
      walk(cy, v, c);
      out.push_back(std::move(cy));
    }
  }
  // Closed chains (every vertex on them passes the chain through).
  for (std::size_t c = 0; c < b.curves.size(); ++c) {
    if (t[c] != 2 || used[c]) continue;
    Cycle cy;
    if (b.curves[c].vertices[0] < 0) {  // a closed curve without vertices
      used[c] = 1;
      cy.curves.push_back(static_cast<int>(c));
      cy.closed = true;
    } else {
      walk(cy, b.curves[c].vertices[0], static_cast<int>(c));
    }
    out.push_back(std::move(cy));
  }
  return out;
}

Decomposition decompose(const BRep& b, const CurveTypes& t) {
  // The solid of the sections, built on the first one (a convex model has none).
  std::unique_ptr<detail::Solid> solid_of_sections;
  auto solid = [&]() -> const detail::Solid& {
    if (!solid_of_sections) solid_of_sections = std::make_unique<detail::Solid>(b);
    return *solid_of_sections;
  };
  Decomposition d;
  d.cycles = type2_cycles(b, t);
  const double scale = bbox_diag(b);
  const double tol = 1e-7 * scale;
  auto vsurfaces = [&](int v) {
    std::set<int> s;
    for (int c : b.vertices[v].curves)
      for (int f : b.curves[c].surfaces) s.insert(f);
    return s;
  };

  for (std::size_t ci = 0; ci < d.cycles.size(); ++ci) {
    Cycle& cy = d.cycles[ci];
    // The cycle's polygon: its curves' polylines, in order.
    std::vector<Vec3> poly;
    std::vector<std::array<Vec3, 2>> segs;
    for (std::size_t k = 0; k < cy.curves.size(); ++k) {
      const auto& cur = b.curves[cy.curves[k]];
      std::vector<Index> pts = cur.points;
      if (!cy.vertices.empty() && b.vertices[cy.vertices[k]].point != pts.front())
        std::reverse(pts.begin(), pts.end());
      for (std::size_t j = 0; j + 1 < pts.size(); ++j) {
        poly.push_back(b.points[pts[j]]);
        segs.push_back({b.points[pts[j]], b.points[pts[j + 1]]});
      }
    }
    std::string label;
    for (int v : cy.vertices) label += (label.empty() ? "" : "-") + vname(b, v);
    if (!cy.closed) {
      poly.push_back(b.points[b.vertices[cy.vertices.back()].point]);
      const int u = cy.vertices.front(), w = cy.vertices.back();
      VirtualCurve vc;
      vc.cycle = static_cast<int>(ci);
      vc.vertices = {u, w};
      vc.kind = "plane";
      if (u != w) {
        auto su = vsurfaces(u), sw = vsurfaces(w);
        for (int s : su)
          if (sw.count(s) && b.surfaces[s].planar &&
              detail::segment_on_surface(b, s, b.points[b.vertices[u].point],
                                         b.points[b.vertices[w].point])) {
            vc.kind = "surface";
            vc.surface = s;
            break;
          }
      }
      cy.virtual_curve = static_cast<int>(d.virtual_curves.size());
      d.virtual_curves.push_back(vc);
    }
    std::array<Vec3, 3> plane;
    Vec3 n;
    bool straight = false;
    if (!fit_plane(poly, tol, plane, n)) {
      // A straight chain (e.g. one curve): the plane through it bisecting the dihedral
      // angle of its first curve, so that the cut splits the 2 hexes around it.
      const Vec3 p0 = poly.front();
      Vec3 dir;
      for (const Vec3& q : poly)
        if (norm(q - p0) > norm(dir)) dir = q - p0;
      bool collinear = norm(dir) > tol;
      for (const Vec3& q : poly) collinear = collinear && norm(cross(normalized(dir), q - p0)) <= tol;
      const auto& cur = b.curves[cy.curves.front()];
      const Vec3 n1 = b.surfaces[cur.surfaces[0]].normal, n2 = b.surfaces[cur.surfaces[1]].normal;
      if (!collinear || norm(n1 + n2) < 1e-9 || norm(n1 - n2) < 1e-9) {
        d.problems.push_back("cycle " + label + " is not planar: no cut computed");
        continue;
      }
      straight = true;
      plane = {p0, p0 + dir, p0 - (n1 + n2) * norm(dir)};  // exact for axis-aligned normals
      n = normalized(n1 - n2);
      // The bisecting plane may meet the boundary where a model vertex lies inside one of
      // its section's edges (the cut's border running into a curve it is not meant to
      // follow, e.g. the bisector of one groove landing on the edge of another): the level 3
      // sheets pillowed along it would then end on that curve and vertex, and the mesh
      // could not be fundamental there. Turn the plane about the chain, by steps of 1/12 of
      // the dihedral angle either way, to the first section that meets the boundary cleanly
      // (the one with fewer corners when both turns do).
      std::vector<std::array<Vec3, 2>> chain;
      for (size_t k = 0; k + 1 < poly.size(); ++k) chain.push_back({poly[k], poly[k + 1]});
      if (!clean_section(b, detail::section_at_segments(solid(), plane, chain).polygons, cy.vertices, tol)) {
        const Vec3 t = normalized(dir), bis = normalized((n1 + n2) * -1.0), side = cross(t, bis);
        const double step = b.curves[cy.curves.front()].dihedral_deg / 12 * M_PI / 180;
        bool found = false;
        for (int k = 1; k < 6 && !found; ++k) {
          size_t best_corners = 0;
          for (int sg : {-1, 1}) {
            const double phi = sg * k * step;
            const Vec3 d = bis * std::cos(phi) + side * std::sin(phi);
            const std::array<Vec3, 3> pl{p0, p0 + dir, p0 + d * norm(dir)};
            const auto polys = detail::section_at_segments(solid(), pl, chain).polygons;
            if (polys.empty() || !clean_section(b, polys, cy.vertices, tol)) continue;
            size_t corners = 0;
            for (const auto& q : polys) corners += polygon_shape(q, tol).size();
            if (found && corners >= best_corners) continue;
            found = true;
            best_corners = corners;
            plane = pl;
            Vec3 nn = normalized(cross(t, d));
            n = dot(nn, n1 - n2) >= 0 ? nn : nn * -1.0;
          }
        }
      }
    }
    Cut cut;
    cut.kind = "cycle";
    cut.cycle = static_cast<int>(ci);
    cut.normal = n;
    cut.offset = dot(n, plane[0]);
    detail::Section sec;
    if (!straight && (cy.closed || d.virtual_curves[cy.virtual_curve].kind == "surface"))
      sec = detail::section_inside_polygon(solid(), plane, poly);
    else
      sec = detail::section_at_segments(solid(), plane, segs);
    if (!straight && !cy.closed && d.virtual_curves[cy.virtual_curve].kind == "plane")
      for (const auto& q : sec.polygons)
        for (size_t k = 0; k < q.size(); ++k)
          for (int c : curves_along(b, q[k], q[(k + 1) % q.size()], tol)) {
            const auto& C = b.curves[c];
            if (t[c] == 2 || C.convex) continue;
            const Vec3 bis = b.surfaces[C.surfaces[0]].normal + b.surfaces[C.surfaces[1]].normal;
            if (std::abs(dot(bis, n)) > 1e-9 * norm(bis)) continue;  // the plane does not bisect it
            if (std::find(d.closure_curves.begin(), d.closure_curves.end(), c) == d.closure_curves.end())
              d.closure_curves.push_back(c);
          }
    cut.polygons = std::move(sec.polygons);
    cut.problem = sec.problem;
    if (cut.polygons.empty() && cut.problem.empty()) cut.problem = "empty section";
    // Two open chains whose closures run along each other (e.g. a chain closed by its plane's
    // section along a Type 2 curve that is itself a chain, cut by the same plane), or two
    // cycles in one plane with the same section (through opposite corners of a pocket), are
    // one cycle: they share one cut and its two level 3 sheets.
    int same = -1;
    for (size_t k = 0; k < d.cuts.size() && same < 0 && cut.problem.empty(); ++k)
      if (d.cuts[k].kind == "cycle" && d.cuts[k].problem.empty() && same_polygons(d.cuts[k].polygons, cut.polygons, tol))
        same = static_cast<int>(k);
    if (same >= 0) {
      cy.cut = same;
      continue;
    }
    if (!cut.problem.empty()) d.problems.push_back("cut of cycle " + label + ": " + cut.problem);
    cy.cut = static_cast<int>(d.cuts.size());
    d.cuts.push_back(std::move(cut));
  }

  // Surfaces glued across Type 2 curves: one level 1/2 fun sheet per set.
  std::vector<int> root(b.surfaces.size());
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int x) {
    while (root[x] != x) x = root[x] = root[root[x]];
    return x;
  };
  for (std::size_t c = 0; c < b.curves.size(); ++c)
    if (t[c] == 2) {
      int a = find(b.curves[c].surfaces[0]), e = find(b.curves[c].surfaces[1]);
      if (a != e) root[std::max(a, e)] = std::min(a, e);
    }
  // The planes of the surfaces of a set that continue into the volume (at a Type 3 curve):
  // one fun sheet runs along all of them, so each extension stops where another of its
  // set's extensions crosses it (a pocket's walls continue as a tube under the pocket, not
  // as four crossing planes, which would not make a 2-manifold sheet).
  std::vector<char> extended(b.surfaces.size(), 0);
  for (std::size_t c = 0; c < b.curves.size(); ++c)
    if (t[c] == 3)
      for (int s : b.curves[c].surfaces) extended[s] = 1;
  auto blockers_of = [&](int s) {
    std::vector<std::array<Vec3, 3>> out;
    for (std::size_t s2 = 0; s2 < b.surfaces.size(); ++s2) {
      if (static_cast<int>(s2) == s || !extended[s2] || !b.surfaces[s2].planar || find(static_cast<int>(s2)) != find(s)) continue;
      if (std::abs(std::abs(dot(b.surfaces[s2].normal, b.surfaces[s].normal)) - 1) < 1e-9) continue;  // parallel
      std::vector<Vec3> pts;
      for (Index p : b.surfaces[s2].polygons)
        for (Index q : b.polygons[p]) pts.push_back(b.points[q]);
      std::array<Vec3, 3> plane;
      Vec3 n;
      if (fit_plane(pts, tol, plane, n)) out.push_back(plane);
    }
    return out;
  };

  // Extension cuts: each surface at a Type 3 curve, continued along its plane.
  std::vector<std::vector<int>> surface_ext(b.surfaces.size());
  for (std::size_t c = 0; c < b.curves.size(); ++c) {
    if (t[c] != 3) continue;
    for (int s : b.curves[c].surfaces) {
      const auto& S = b.surfaces[s];
      if (!S.planar) {  // continued as a ruled surface (the same cylinder where it is one)
        detail::RuledExtension ext = detail::ruled_extension(b, solid(), s, static_cast<int>(c), tol);
        Cut cut;
        cut.kind = "extension";
        cut.surface = s;
        cut.curve = static_cast<int>(c);
        cut.normal = ext.normals.empty() ? S.normal : ext.normals.front();
        cut.offset = ext.polygons.empty() ? 0 : dot(cut.normal, ext.polygons.front().front());
        cut.polygons = std::move(ext.polygons);
        cut.polygon_normals = std::move(ext.normals);
        cut.problem = ext.problem;
        if (!cut.problem.empty()) {
          d.problems.push_back("surface " + std::to_string(s) + " at Type 3 curve " +
                               curve_name(b, static_cast<int>(c)) + " is not planar and " + cut.problem);
          continue;
        }
        surface_ext[s].push_back(static_cast<int>(d.cuts.size()));
        d.cuts.push_back(std::move(cut));
        continue;
      }
      std::vector<Vec3> pts;
      for (Index p : S.polygons)
        for (Index q : b.polygons[p]) pts.push_back(b.points[q]);
      std::array<Vec3, 3> plane;
      Vec3 n;
      if (!fit_plane(pts, tol, plane, n)) continue;
      std::vector<std::array<Vec3, 2>> segs;
      const auto& cp = b.curves[c].points;
      for (std::size_t j = 0; j + 1 < cp.size(); ++j) segs.push_back({b.points[cp[j]], b.points[cp[j + 1]]});
      detail::Section sec = detail::section_at_segments(solid(), plane, segs, blockers_of(s));
      sec.polygons = without_rounded_corners(std::move(sec.polygons), 1e-9 * scale);
      if (sec.polygons.empty() && b.curves[c].convex)
        sec.problem = "Type 3 on a convex curve: the surface's plane does not enter the solid";
      Cut cut;
      cut.kind = "extension";
      cut.surface = s;
      cut.curve = static_cast<int>(c);
      cut.normal = S.normal;
      cut.offset = dot(S.normal, plane[0]);
      cut.polygons = std::move(sec.polygons);
      cut.problem = sec.problem;
      if (cut.polygons.empty() && cut.problem.empty()) cut.problem = "empty section";
      bool dup = false;
      for (int e : surface_ext[s]) dup = dup || d.cuts[e].polygons == cut.polygons;
      if (dup) continue;
      // The same region as another surface's extension, facing the same way (two coplanar
      // surfaces joined through the volume, e.g. an outer wall and a hole's wall): one sheet
      // captures both (a level 2 sheet of two surfaces, Fig. 7b), along one cut.
      int shared = -1;
      if (cut.problem.empty())
        for (std::size_t e = 0; e < d.cuts.size() && shared < 0; ++e)
          if (d.cuts[e].kind == "extension" && d.cuts[e].problem.empty() && d.cuts[e].surface != s &&
              dot(d.cuts[e].normal, cut.normal) > 1 - 1e-9 && std::abs(d.cuts[e].offset - cut.offset) <= tol &&
              same_polygons(d.cuts[e].polygons, cut.polygons, tol))
            shared = static_cast<int>(e);
      if (shared >= 0) {
        int x = find(s), y = find(d.cuts[shared].surface);
        if (x != y) root[std::max(x, y)] = std::min(x, y);
        surface_ext[s].push_back(shared);
        continue;
      }
      if (!cut.problem.empty())
        d.problems.push_back("extension of surface " + std::to_string(s) + " at " +
                             curve_name(b, static_cast<int>(c)) + ": " + cut.problem);
      surface_ext[s].push_back(static_cast<int>(d.cuts.size()));
      d.cuts.push_back(std::move(cut));
    }
  }

  // Level 1/2: surfaces glued across Type 2 curves (the sets were made before the
  // extension cuts, which they bound).
  for (std::size_t s = 0; s < b.surfaces.size(); ++s) {
    if (find(static_cast<int>(s)) != static_cast<int>(s)) continue;
    FunSheet f;
    for (std::size_t s2 = 0; s2 < b.surfaces.size(); ++s2)
      if (find(static_cast<int>(s2)) == static_cast<int>(s)) {
        f.surfaces.push_back(static_cast<int>(s2));
        for (int e : surface_ext[s2])
          if (d.cuts[e].problem.empty() && std::find(f.cuts.begin(), f.cuts.end(), e) == f.cuts.end())
            f.cuts.push_back(e);
      }
    f.level = f.cuts.empty() ? 1 : 2;
    f.side = "inside";
    d.fun_sheets.push_back(std::move(f));
  }
  // Level 3: two per cycle cut; one along each extension cut, except that extensions of
  // one glued set that meet along an edge inside the volume (they stopped at each other's
  // planes: a sheet wrapping around a concave Type 2 curve's line, the tube under a
  // pocket) are one sheet.
  const std::size_t K = d.cuts.size();
  std::vector<int> ext_root(K);
  std::iota(ext_root.begin(), ext_root.end(), 0);
  auto efind = [&](int x) {
    while (ext_root[x] != x) x = ext_root[x] = ext_root[ext_root[x]];
    return x;
  };
  auto eunion = [&](int x, int y) {
    x = efind(x), y = efind(y);
    if (x != y) ext_root[std::max(x, y)] = std::min(x, y);
  };
  auto share_an_edge = [&](const Cut& a, const Cut& c) {
    int common = 0;
    for (const auto& pa : a.polygons)
      for (const Vec3& p : pa) {
        bool in = false;
        for (const auto& pc : c.polygons)
          for (const Vec3& q : pc) in = in || norm(p - q) <= tol;
        common += in;
      }
    return common >= 2;
  };
  for (std::size_t i = 0; i < K; ++i)
    for (std::size_t j = i + 1; j < K; ++j) {
      const Cut &a = d.cuts[i], &c = d.cuts[j];
      if (a.kind != "extension" || c.kind != "extension" || !a.problem.empty() || !c.problem.empty()) continue;
      if (find(a.surface) == find(c.surface) && share_an_edge(a, c)) eunion(static_cast<int>(i), static_cast<int>(j));
    }
  for (std::size_t k = 0; k < K; ++k) {
    const Cut& cut = d.cuts[k];
    if (!cut.problem.empty()) continue;
    if (cut.kind == "cycle") {
      d.fun_sheets.push_back({3, {}, {static_cast<int>(k)}, "+"});
      d.fun_sheets.push_back({3, {}, {static_cast<int>(k)}, "-"});
    } else if (efind(static_cast<int>(k)) == static_cast<int>(k)) {
      FunSheet f{3, {}, {}, "+"};
      for (std::size_t k2 = k; k2 < K; ++k2)
        if (d.cuts[k2].kind == "extension" && d.cuts[k2].problem.empty() && efind(static_cast<int>(k2)) == static_cast<int>(k))
          f.cuts.push_back(static_cast<int>(k2));
      d.fun_sheets.push_back(std::move(f));
    }
  }
  add_axial_cuts(b, solid(), d);
  return d;
}

}  // namespace funsheet::classify

namespace funsheet::classify {

void add_axial_cuts(const BRep& b, const detail::Solid& solid, Decomposition& d) {
  const double scale = bbox_diag(b);
  // A CAD part carries the planes it was meshed with (its facets have edges along their lines
  // on the boundary, model/cad.hpp): the section is then taken of exactly that plane.
  const bool imprinted = !b.axial_planes.empty();
  const std::vector<BRep::AxialPlane> planes = imprinted ? b.axial_planes : find_axial_planes(b);
  for (const BRep::AxialPlane& pl : planes) {
    std::string circles;
    for (int c : pl.curves) circles += (circles.empty() ? "" : ", ") + curve_name(b, c);
    Cut cut;
    cut.kind = "axial";
    cut.normal = pl.normal;
    cut.offset = dot(pl.normal, pl.through[0]);
    cut.curves = pl.curves;
    cut.reason = "a plane through the axis of circle" + std::string(pl.curves.size() > 1 ? "s " : " ") + circles +
                 ": the surfaces along " + (pl.curves.size() > 1 ? "them" : "it") + " have no corner";
    detail::Section sec = detail::section_all(solid, pl.through, imprinted);
    cut.polygons = without_rounded_corners(std::move(sec.polygons), 1e-9 * scale);
    cut.problem = cut.polygons.empty() && sec.problem.empty() ? "empty section" : sec.problem;
    if (!cut.problem.empty()) {
      d.problems.push_back("axial cut of " + circles + ": " + cut.problem);
      d.cuts.push_back(std::move(cut));
      continue;
    }
    d.fun_sheets.push_back({0, {}, {static_cast<int>(d.cuts.size())}, "+"});
    d.cuts.push_back(std::move(cut));
  }
}

}  // namespace funsheet::classify
