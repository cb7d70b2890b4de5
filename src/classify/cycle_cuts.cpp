// Sect. 3.3 step 4: the cycles of Type 2 curves closed by virtual curves and cut. Each cycle
// splits the solid locally in two (two level 3 fun sheets along its cut).
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>

#include "classify/decompose.hpp"

namespace funsheet::classify::parts {
namespace {

/// A cycle's polygon: its curves' polylines in order (an open chain ends at its last
/// vertex), the segments of its curves, and its name in messages (its vertices' points).
struct CyclePolygon {
  std::vector<Vec3> poly;
  std::vector<std::array<Vec3, 2>> segs;
  std::string label;
};

CyclePolygon polygon_of(const BRep& b, const Cycle& cy) {
  CyclePolygon p;
  for (std::size_t k = 0; k < cy.curves.size(); ++k) {
    std::vector<Index> pts = b.curves[cy.curves[k]].points;
    if (!cy.vertices.empty() && b.vertices[cy.vertices[k]].point != pts.front()) std::reverse(pts.begin(), pts.end());
    for (std::size_t j = 0; j + 1 < pts.size(); ++j) {
      p.poly.push_back(b.points[pts[j]]);
      p.segs.push_back({b.points[pts[j]], b.points[pts[j + 1]]});
    }
  }
  for (int v : cy.vertices) p.label += (p.label.empty() ? "" : "-") + vname(b, v);
  if (!cy.closed) p.poly.push_back(b.points[b.vertices[cy.vertices.back()].point]);
  return p;
}

/// The area of a planar polygon (Newell).
double area(const std::vector<Vec3>& q) {
  Vec3 n{0, 0, 0};
  for (std::size_t i = 0; i < q.size(); ++i) n += cross(q[i], q[(i + 1) % q.size()]);
  return 0.5 * norm(n);
}

/// The virtual curve closing open chain ci: a straight segment on a planar surface holding
/// both ends (kind "surface"), else the section of the chain's plane (kind "plane").
VirtualCurve close_chain(const Context& x, int ci, const Cycle& cy) {
  const BRep& b = x.b;
  auto surfaces_at = [&](int v) {
    std::set<int> s;
    for (int c : b.vertices[v].curves)
      for (int f : b.curves[c].surfaces) s.insert(f);
    return s;
  };
  const int u = cy.vertices.front(), w = cy.vertices.back();
  VirtualCurve vc;
  vc.cycle = ci;
  vc.vertices = {u, w};
  vc.kind = "plane";
  if (u == w) return vc;
  const auto su = surfaces_at(u), sw = surfaces_at(w);
  for (int s : su)
    if (sw.count(s) && b.surfaces[s].planar &&
        detail::segment_on_surface(b, s, b.points[b.vertices[u].point], b.points[b.vertices[w].point])) {
      vc.kind = "surface";
      vc.surface = s;
      break;
    }
  return vc;
}

/// The plane of a cut: three points, its "+" normal, and whether it holds a straight chain.
struct CutPlane {
  std::array<Vec3, 3> plane;
  Vec3 n;
  bool straight = false;
  Vec3 dir;  // a straight chain's direction (its farthest point from the first)
};

/// A straight chain (e.g. one curve) is cut by the plane through it bisecting the dihedral
/// angle of its first curve, so that the cut splits the 2 hexes around it. False when the
/// chain is not straight, or its curve's surfaces are parallel.
bool straight_chain_plane(const Context& x, const Cycle& cy, const std::vector<Vec3>& poly, CutPlane& cp) {
  const BRep& b = x.b;
  const Vec3 p0 = poly.front();
  Vec3 dir;
  for (const Vec3& q : poly)
    if (norm(q - p0) > norm(dir)) dir = q - p0;
  bool collinear = norm(dir) > x.tol;
  for (const Vec3& q : poly) collinear = collinear && norm(cross(normalized(dir), q - p0)) <= x.tol;
  const auto& cur = b.curves[cy.curves.front()];
  const Vec3 n1 = b.surfaces[cur.surfaces[0]].normal, n2 = b.surfaces[cur.surfaces[1]].normal;
  if (!collinear || norm(n1 + n2) < 1e-9 || norm(n1 - n2) < 1e-9) return false;
  cp.straight = true;
  cp.dir = dir;
  cp.plane = {p0, p0 + dir, p0 - (n1 + n2) * norm(dir)};  // exact for axis-aligned normals
  cp.n = normalized(n1 - n2);
  return true;
}

/// The bisecting plane may meet the boundary where a model vertex lies inside one of its
/// section's edges (the cut's border running into a curve it is not meant to follow, e.g.
/// the bisector of one groove landing on the edge of another): the level 3 sheets pillowed
/// along it would then end on that curve and vertex, and the mesh could not be fundamental
/// there. Turns the plane about the chain, by steps of 1/12 of the dihedral angle either way,
/// to the first section that meets the boundary cleanly (the one with fewer corners when both
/// turns do); leaves it as it is when none does.
void turn_to_clean_section(const Context& x, const Cycle& cy, const std::vector<Vec3>& poly, CutPlane& cp) {
  const BRep& b = x.b;
  std::vector<std::array<Vec3, 2>> chain;
  for (size_t k = 0; k + 1 < poly.size(); ++k) chain.push_back({poly[k], poly[k + 1]});
  if (clean_section(b, detail::section_at_segments(x.solid(), cp.plane, chain).polygons, cy.vertices, x.tol)) return;
  const auto& cur = b.curves[cy.curves.front()];
  const Vec3 n1 = b.surfaces[cur.surfaces[0]].normal, n2 = b.surfaces[cur.surfaces[1]].normal;
  const Vec3 p0 = cp.plane[0], dir = cp.dir;
  const Vec3 t = normalized(dir), bis = normalized((n1 + n2) * -1.0), side = cross(t, bis);
  const double step = cur.dihedral_deg / 12 * M_PI / 180;
  bool found = false;
  for (int k = 1; k < 6 && !found; ++k) {
    size_t best_corners = 0;
    for (int sg : {-1, 1}) {
      const double phi = sg * k * step;
      const Vec3 d = bis * std::cos(phi) + side * std::sin(phi);
      const std::array<Vec3, 3> pl{p0, p0 + dir, p0 + d * norm(dir)};
      const auto polys = detail::section_at_segments(x.solid(), pl, chain).polygons;
      if (polys.empty() || !clean_section(b, polys, cy.vertices, x.tol)) continue;
      size_t corners = 0;
      for (const auto& q : polys) corners += polygon_shape(q, x.tol).size();
      if (found && corners >= best_corners) continue;
      found = true;
      best_corners = corners;
      cp.plane = pl;
      const Vec3 nn = normalized(cross(t, d));
      cp.n = dot(nn, n1 - n2) >= 0 ? nn : nn * -1.0;
    }
  }
}

/// An open cycle closed by its plane's section: the concave curves not of Type 2 that the
/// section runs along and that the plane bisects (the virtual curve is then that model
/// curve, split into two hexes by the cut: Type 2, see classify()).
void add_closure_curves(const Context& x, const std::vector<std::vector<Vec3>>& polygons, const Vec3& n,
                        Decomposition& d) {
  const BRep& b = x.b;
  for (const auto& q : polygons)
    for (size_t k = 0; k < q.size(); ++k)
      for (int c : curves_along(b, q[k], q[(k + 1) % q.size()], x.tol)) {
        const auto& C = b.curves[c];
        if (x.t[c] == 2 || C.convex) continue;
        const Vec3 bis = b.surfaces[C.surfaces[0]].normal + b.surfaces[C.surfaces[1]].normal;
        if (std::abs(dot(bis, n)) > 1e-9 * norm(bis)) continue;  // the plane does not bisect it
        if (std::find(d.closure_curves.begin(), d.closure_curves.end(), c) == d.closure_curves.end())
          d.closure_curves.push_back(c);
      }
}

void add_cut(const Context& x, Cycle& cy, const CyclePolygon& cp, Cut cut, Decomposition& d);

/// A cycle that is not planar, closed (by its curves or a virtual curve on a surface): cut by
/// a triangulated surface spanning it (detail::spanning_surface), each triangle with its own
/// "+" normal, as a curved extension's.
void spanning_cut(const Context& x, const CyclePolygon& cp, Cut& cut) {
  detail::SpanningSurface sp = detail::spanning_surface(x.solid(), cp.poly);
  cut.normal = sp.normal;
  cut.offset = sp.triangles.empty() ? 0 : dot(sp.normal, sp.triangles.front().front());
  cut.polygons = std::move(sp.triangles);
  cut.polygon_normals = std::move(sp.normals);
  cut.problem = sp.problem.empty() ? "" : "the cycle is not planar and " + sp.problem;
}

/// The cut of cycle ci, appended to d.cuts (or shared with an earlier cycle's).
void cut_cycle(const Context& x, int ci, Decomposition& d) {
  Cycle& cy = d.cycles[ci];
  const CyclePolygon cp = polygon_of(x.b, cy);
  if (!cy.closed) {
    cy.virtual_curve = static_cast<int>(d.virtual_curves.size());
    d.virtual_curves.push_back(close_chain(x, ci, cy));
  }
  const bool by_plane_section = !cy.closed && d.virtual_curves[cy.virtual_curve].kind == "plane";
  CutPlane pl;
  Cut cut;
  cut.kind = "cycle";
  cut.cycle = ci;
  if (!fit_plane(cp.poly, x.tol, pl.plane, pl.n)) {
    if (!straight_chain_plane(x, cy, cp.poly, pl)) {
      if (by_plane_section) {
        d.problems.push_back("cycle " + cp.label + " is not planar and its ends lie on no common planar surface: no cut computed");
        return;
      }
      spanning_cut(x, cp, cut);
      add_cut(x, cy, cp, std::move(cut), d);
      return;
    }
    turn_to_clean_section(x, cy, cp.poly, pl);
  }
  cut.normal = pl.n;
  cut.offset = dot(pl.n, pl.plane[0]);
  detail::Section sec = !pl.straight && !by_plane_section
                            ? detail::section_inside_polygon(x.solid(), pl.plane, cp.poly)
                            : detail::section_at_segments(x.solid(), pl.plane, cp.segs);
  if (!pl.straight && !by_plane_section && !sec.problem.empty()) {
    // All but a sliver of the polygon void (the ellipse where two crossing bores meet): the
    // cycle goes round a void, and no surface inside the solid spans it. The section of the
    // plane beside it, out to the boundary, would separate its sides; it is not built (its
    // level 3 sheets do not meet the curves as Def. 13 asks at the cycle's 4-valent vertices).
    double inside = 0;
    for (const auto& q : sec.polygons) inside += area(q);
    if (inside < 0.01 * area(cp.poly))
      sec.problem = "the polygon bounded by the cycle lies outside the solid (the cycle goes round a void, and no "
                    "surface inside the solid spans it; a cut beside it is not built)";
  }
  if (!pl.straight && by_plane_section) add_closure_curves(x, sec.polygons, pl.n, d);
  cut.polygons = std::move(sec.polygons);
  cut.problem = sec.problem;
  if (cut.polygons.empty() && cut.problem.empty()) {
    // Nothing of the solid on the cut's plane where the cut would be: the solid lies on one
    // side of that plane there, so no planar cut separates the cycle's sides.
    std::ostringstream why;
    why << std::setprecision(4) << "empty section: the cycle's plane (normal (" << pl.n.x << ", " << pl.n.y << ", "
        << pl.n.z << ") through (" << pl.plane[0].x << ", " << pl.plane[0].y << ", " << pl.plane[0].z
        << ")) meets the solid nowhere "
        << (!pl.straight && !by_plane_section ? "inside the polygon the cycle bounds" : "beside the cycle's curves");
    cut.problem = why.str();
  }
  add_cut(x, cy, cp, std::move(cut), d);
}

/// Appends the cut of cycle cy (or makes it share an earlier cycle's), with its problem.
void add_cut(const Context& x, Cycle& cy, const CyclePolygon& cp, Cut cut, Decomposition& d) {
  // Two open chains whose closures run along each other (e.g. a chain closed by its plane's
  // section along a Type 2 curve that is itself a chain, cut by the same plane), or two
  // cycles in one plane with the same section (through opposite corners of a pocket), are
  // one cycle: they share one cut and its two level 3 sheets.
  if (cut.problem.empty())
    for (size_t k = 0; k < d.cuts.size(); ++k)
      if (d.cuts[k].kind == "cycle" && d.cuts[k].problem.empty() && same_polygons(d.cuts[k].polygons, cut.polygons, x.tol)) {
        cy.cut = static_cast<int>(k);
        return;
      }
  if (!cut.problem.empty()) d.problems.push_back("cut of cycle " + cp.label + ": " + cut.problem);
  cy.cut = static_cast<int>(d.cuts.size());
  d.cuts.push_back(std::move(cut));
}

}  // namespace

void cut_cycles(const Context& x, Decomposition& d) {
  for (std::size_t ci = 0; ci < d.cycles.size(); ++ci) cut_cycle(x, static_cast<int>(ci), d);
}

}  // namespace funsheet::classify::parts
