// Sect. 3.2: the surfaces at Type 3 curves continued into the volume (extension cuts),
// which carry the level 2 fun sheets past the curve and one level 3 sheet each.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "classify/decompose.hpp"

namespace funsheet::classify::parts {
namespace {

std::vector<Vec3> surface_points(const BRep& b, int s) {
  std::vector<Vec3> pts;
  for (Index p : b.surfaces[s].polygons)
    for (Index q : b.polygons[p]) pts.push_back(b.points[q]);
  return pts;
}

/// The planes of the other surfaces of s's glued set that continue into the volume (at a
/// Type 3 curve), not parallel to s: one fun sheet runs along all of them, so each extension
/// stops where another of its set's extensions crosses it (a pocket's walls continue as a
/// tube under the pocket, not as four crossing planes, which would not make a 2-manifold
/// sheet).
std::vector<std::array<Vec3, 3>> blockers_of(const Context& x, UnionFind& glued, const std::vector<char>& extended,
                                             int s) {
  const BRep& b = x.b;
  std::vector<std::array<Vec3, 3>> out;
  for (std::size_t s2 = 0; s2 < b.surfaces.size(); ++s2) {
    if (static_cast<int>(s2) == s || !extended[s2] || !b.surfaces[s2].planar || glued.find(s2) != glued.find(s)) continue;
    if (std::abs(std::abs(dot(b.surfaces[s2].normal, b.surfaces[s].normal)) - 1) < 1e-9) continue;  // parallel
    std::array<Vec3, 3> plane;
    Vec3 n;
    if (fit_plane(surface_points(b, static_cast<int>(s2)), x.tol, plane, n)) out.push_back(plane);
  }
  return out;
}

/// A curved surface at a Type 3 curve, continued as a ruled surface (ruled_extension.cpp:
/// the same cylinder where it is one).
void add_ruled_extension(const Context& x, int s, int c, std::vector<std::vector<int>>& ext, Decomposition& d) {
  detail::RuledExtension re = detail::ruled_extension(x.b, x.solid(), s, c, x.tol);
  Cut cut;
  cut.kind = "extension";
  cut.surface = s;
  cut.curve = c;
  cut.normal = re.normals.empty() ? x.b.surfaces[s].normal : re.normals.front();
  cut.offset = re.polygons.empty() ? 0 : dot(cut.normal, re.polygons.front().front());
  cut.polygons = std::move(re.polygons);
  cut.polygon_normals = std::move(re.normals);
  cut.problem = re.problem;
  if (!cut.problem.empty()) {
    d.problems.push_back("surface " + std::to_string(s) + " at Type 3 curve " + curve_name(x.b, c) +
                         " is not planar and " + cut.problem);
    return;
  }
  ext[s].push_back(static_cast<int>(d.cuts.size()));
  d.cuts.push_back(std::move(cut));
}

/// A tangent plane's section cut along the line of straight curve c: where that line runs on
/// past c's ends, the section's border there must be on the boundary (the solid behind it
/// empty), else the extension would end inside the solid. The problem, or "".
std::string border_inside(const Context& x, int c, const std::vector<std::vector<Vec3>>& polygons, const Vec3& ruling) {
  const BRep& b = x.b;
  const Vec3 a = b.points[b.curves[c].points.front()], e = b.points[b.curves[c].points.back()];
  const Vec3 t = normalized(e - a);
  const double len = norm(e - a);
  for (const auto& q : polygons)
    for (size_t k = 0; k < q.size(); ++k) {
      const Vec3 &p = q[k], &r = q[(k + 1) % q.size()];
      if (norm(cross(t, p - a)) > x.tol || norm(cross(t, r - a)) > x.tol) continue;  // not on the line
      // The parts of the edge past c's ends (one edge may run along c and on past it, and
      // meet the boundary over part of that only), each tested at 8 points.
      const double u0 = std::min(dot(p - a, t), dot(r - a, t)), u1 = std::max(dot(p - a, t), dot(r - a, t));
      for (auto [lo, hi] : {std::pair{u0, std::min(u1, 0.0)}, std::pair{std::max(u0, len), u1}}) {
        if (hi - lo <= x.tol) continue;
        for (int k = 0; k < 8; ++k) {
          const Vec3 m = a + t * (lo + (hi - lo) * (k + 0.5) / 8);
          if (detail::inside(x.solid(), m - ruling * (1e-6 * x.scale)))
            return "its tangent plane continues past the curve's end inside the solid, near (" + std::to_string(m.x) +
                   ", " + std::to_string(m.y) + ", " + std::to_string(m.z) + ")";
        }
      }
    }
  return "";
}

/// Why the section of an extension at a concave curve is empty: the other extensions of its
/// glued set close it off at the curve, or no part of the solid beside the curve is on its plane
/// (with the curve's dihedral angle: one barely over 180 degrees, a faceted curved face's).
std::string why_empty(const Context& x, int c, const std::array<Vec3, 3>& plane, const std::vector<std::array<Vec3, 2>>& segs,
                      bool set_blocks, const std::vector<std::array<Vec3, 3>>& own,
                      const std::array<Vec3, 2>* side) {
  if (set_blocks && !detail::section_at_segments(x.solid(), plane, segs, own, side).polygons.empty())
    return "empty section: the planes of the other extended surfaces of its glued set close it off at the curve";
  std::ostringstream why;
  why << "empty section: no part of the solid beside the curve lies on the surface's plane continued past it (dihedral "
      << std::setprecision(4) << x.b.curves[c].dihedral_deg << " deg)";
  return why.str();
}

/// Whether two sets of polygons on one plane (normal n) share an area: a grid of points strictly
/// inside one (20 per side of its box, farther than tol from its border) has one strictly inside
/// the other.
bool overlap(const std::vector<std::vector<Vec3>>& a, const std::vector<std::vector<Vec3>>& c, const Vec3& n,
             double tol) {
  const int ax = std::abs(n.x) > std::abs(n.y) ? (std::abs(n.x) > std::abs(n.z) ? 0 : 2) : (std::abs(n.y) > std::abs(n.z) ? 1 : 2);
  const int u = (ax + 1) % 3, v = (ax + 2) % 3;
  auto strictly_inside = [&](const std::vector<std::vector<Vec3>>& polys, double x, double y) {
    bool in = false;
    for (const auto& q : polys)
      for (size_t k = 0; k < q.size(); ++k) {
        const Vec3 &p0 = q[k], &p1 = q[(k + 1) % q.size()];
        const double x0 = p0[u], y0 = p0[v], x1 = p1[u], y1 = p1[v];
        const double dx = x1 - x0, dy = y1 - y0, L2 = dx * dx + dy * dy;
        const double t = L2 > 0 ? std::clamp(((x - x0) * dx + (y - y0) * dy) / L2, 0.0, 1.0) : 0;
        if (std::hypot(x - x0 - t * dx, y - y0 - t * dy) <= tol) return false;  // on a border
        if ((y0 > y) != (y1 > y) && x < x0 + (y - y0) * dx / dy) in = !in;
      }
    return in;
  };
  double lo_u = HUGE_VAL, hi_u = -HUGE_VAL, lo_v = HUGE_VAL, hi_v = -HUGE_VAL;
  for (const auto& q : a)
    for (const Vec3& p : q) lo_u = std::min(lo_u, p[u]), hi_u = std::max(hi_u, p[u]), lo_v = std::min(lo_v, p[v]), hi_v = std::max(hi_v, p[v]);
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      const double x = lo_u + (hi_u - lo_u) * (i + 0.5) / 20, y = lo_v + (hi_v - lo_v) * (j + 0.5) / 20;
      if (strictly_inside(a, x, y) && strictly_inside(c, x, y)) return true;
    }
  return false;
}

/// The planar extension over the same region as `cut`, facing the other way (two surfaces on
/// one plane facing each other across the solid, e.g. a Z profile's treads): two sheets, one
/// on each side of one set of faces (Cut::faces_of). -1 when there is none.
int facing_extension(const Context& x, const Decomposition& d, const Cut& cut) {
  for (std::size_t e = 0; e < d.cuts.size(); ++e) {
    const Cut& o = d.cuts[e];
    if (o.kind == "extension" && o.problem.empty() && o.faces_of < 0 && o.polygon_normals.empty() &&
        dot(o.normal, cut.normal) < -1 + 1e-9 && std::abs(o.offset + cut.offset) <= x.tol &&
        same_polygons(o.polygons, cut.polygons, x.tol))
      return static_cast<int>(e);
  }
  return -1;
}

/// Surface s at Type 3 curve c, continued along `plane` (its own, or its tangent plane along
/// c), whose "+" normal is s's outward one: the parts of the plane's section adjacent to c,
/// bounded by the blockers' lines; with a ruling direction, only the parts on its side of c.
void add_planar_extension(const Context& x, UnionFind& glued, const std::vector<char>& extended, int s, int c,
                          const std::array<Vec3, 3>& plane, const Vec3& normal, const Vec3* ruling,
                          std::vector<std::vector<int>>& ext, Decomposition& d) {
  const BRep& b = x.b;
  std::vector<std::array<Vec3, 2>> segs;
  const auto& cp = b.curves[c].points;
  for (std::size_t j = 0; j + 1 < cp.size(); ++j) segs.push_back({b.points[cp[j]], b.points[cp[j + 1]]});
  const std::vector<std::array<Vec3, 3>> of_set = blockers_of(x, glued, extended, s);
  std::vector<std::array<Vec3, 3>> blockers = of_set, own;
  std::array<Vec3, 2> side;
  if (ruling) {
    // A tangent plane may enter the solid on the surface's side of c too (the surface bending
    // away from it): the line of c, as a blocker, splits the section, and only the ruling's
    // side is kept.
    const Vec3 a = b.points[cp.front()], e = b.points[cp.back()];
    own.push_back({a, e, a + normal * norm(e - a)});
    blockers.push_back(own.back());
    side = {a, *ruling};
  }
  detail::Section sec = detail::section_at_segments(x.solid(), plane, segs, blockers, ruling ? &side : nullptr);
  sec.polygons = without_rounded_corners(std::move(sec.polygons), 1e-9 * x.scale);
  if (ruling && sec.problem.empty())
    if (std::string why = border_inside(x, c, sec.polygons, *ruling); !why.empty()) sec.problem = why;
  if (sec.polygons.empty() && b.curves[c].convex)
    sec.problem = "Type 3 on a convex curve: the surface's plane does not enter the solid";
  else if (sec.polygons.empty() && sec.problem.empty())
    sec.problem = why_empty(x, c, plane, segs, !of_set.empty(), own, ruling ? &side : nullptr);
  Cut cut;
  cut.kind = "extension";
  cut.surface = s;
  cut.curve = c;
  cut.normal = normal;
  cut.offset = dot(normal, plane[0]);
  cut.polygons = std::move(sec.polygons);
  cut.problem = sec.problem;
  if (cut.polygons.empty() && cut.problem.empty()) cut.problem = "empty section";
  for (int e : ext[s])
    if (d.cuts[e].polygons == cut.polygons) return;  // the same extension from another curve of s
  // The same region as another surface's extension, facing the same way (two coplanar
  // surfaces joined through the volume, e.g. an outer wall and a hole's wall): one sheet
  // captures both (a level 2 sheet of two surfaces, Fig. 7b), along one cut.
  if (cut.problem.empty())
    for (std::size_t e = 0; e < d.cuts.size(); ++e) {
      const Cut& o = d.cuts[e];
      if (o.kind == "extension" && o.problem.empty() && o.surface != s && dot(o.normal, cut.normal) > 1 - 1e-9 &&
          std::abs(o.offset - cut.offset) <= x.tol && same_polygons(o.polygons, cut.polygons, x.tol)) {
        glued.join(s, o.surface);
        ext[s].push_back(static_cast<int>(e));
        return;
      }
    }
  // Another surface's extension on the same plane, facing the same way, over part of the same
  // region (two coplanar surfaces whose continuations run into one another, e.g. two floors
  // at one height on either side of a rib; or one surface's from two curves, its set's
  // blockers grown in between): the two level 2 sheets would run along one
  // another, so one sheet captures both (Fig. 7b), along one cut: the section adjacent to
  // the Type 3 curves of both, bounded by the blockers of their joined set.
  if (cut.problem.empty())
    for (std::size_t e = 0; e < d.cuts.size(); ++e) {
      Cut& o = d.cuts[e];
      if (o.kind != "extension" || !o.problem.empty() || !o.polygon_normals.empty() ||
          dot(o.normal, cut.normal) <= 1 - 1e-9 || std::abs(o.offset - cut.offset) > x.tol ||
          !overlap(cut.polygons, o.polygons, cut.normal, x.tol))
        continue;
      glued.join(s, o.surface);
      std::vector<std::array<Vec3, 2>> seeds = segs;
      if (o.curves.empty()) o.curves = {o.curve};
      for (int oc : o.curves) {
        const auto& op = b.curves[oc].points;
        for (std::size_t j = 0; j + 1 < op.size(); ++j) seeds.push_back({b.points[op[j]], b.points[op[j + 1]]});
      }
      detail::Section merged = detail::section_at_segments(x.solid(), plane, seeds, blockers_of(x, glued, extended, s));
      merged.polygons = without_rounded_corners(std::move(merged.polygons), 1e-9 * x.scale);
      if (!merged.problem.empty() || merged.polygons.empty()) {
        cut.problem = "it lies on the plane of surface " + std::to_string(o.surface) +
                      "'s extension, facing the same way, over part of its region, and the section of both " +
                      (merged.problem.empty() ? std::string("is empty") : "fails: " + merged.problem);
        break;
      }
      o.polygons = std::move(merged.polygons);
      o.curves.push_back(c);
      ext[s].push_back(static_cast<int>(e));
      return;
    }
  if (cut.problem.empty()) cut.faces_of = facing_extension(x, d, cut);
  if (!cut.problem.empty())
    d.problems.push_back("extension of surface " + std::to_string(s) + " at " + curve_name(b, c) + ": " + cut.problem);
  ext[s].push_back(static_cast<int>(d.cuts.size()));
  d.cuts.push_back(std::move(cut));
}

}  // namespace

UnionFind glued_surfaces(const Context& x) {
  UnionFind glued(x.b.surfaces.size());
  for (std::size_t c = 0; c < x.b.curves.size(); ++c)
    if (x.t[c] == 2) glued.join(x.b.curves[c].surfaces[0], x.b.curves[c].surfaces[1]);
  return glued;
}

std::vector<std::vector<int>> extension_cuts(const Context& x, UnionFind& glued, Decomposition& d) {
  const BRep& b = x.b;
  std::vector<char> extended(b.surfaces.size(), 0);
  for (std::size_t c = 0; c < b.curves.size(); ++c)
    if (x.t[c] == 3)
      for (int s : b.curves[c].surfaces) extended[s] = 1;
  std::vector<std::vector<int>> ext(b.surfaces.size());
  for (std::size_t c = 0; c < b.curves.size(); ++c) {
    if (x.t[c] != 3) continue;
    for (int s : b.curves[c].surfaces) {
      const int ci = static_cast<int>(c);
      if (b.surfaces[s].planar) {
        std::array<Vec3, 3> plane;
        Vec3 n;
        if (fit_plane(surface_points(b, s), x.tol, plane, n))
          add_planar_extension(x, glued, extended, s, ci, plane, b.surfaces[s].normal, nullptr, ext, d);
      } else if (detail::TangentPlane tp; detail::tangent_plane_along(b, s, ci, x.tol, tp)) {
        add_planar_extension(x, glued, extended, s, ci, tp.plane, tp.normal, &tp.ruling, ext, d);
      } else {
        add_ruled_extension(x, s, ci, ext, d);
      }
    }
  }
  return ext;
}

}  // namespace funsheet::classify::parts
