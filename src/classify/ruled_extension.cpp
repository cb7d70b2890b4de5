// The extension cut of a curved surface at a Type 3 curve (Sect. 3.3: "the surfaces
// adjacent to a Type 3 curve are extended into the volume"): the surface continued beyond
// the curve, as the ruled surface swept from each point of the curve along the surface's
// tangent direction normal to the curve. Where the surface is a cylinder (a blind hole's
// wall at its floor) those directions are its generators, all parallel, and the sweep is
// the cylinder itself. Each ruling runs to where it leaves the solid.
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <tuple>

#include "classify/cycles.hpp"
#include "classify/decompose.hpp"
#include "classify/ray_index.hpp"
#include "mesh/union_find.hpp"
#include "model/brep.hpp"
#include "model/cad.hpp"

namespace funsheet::classify::detail {
namespace {

Vec3 newell(const BRep& b, const std::vector<Index>& poly) {
  Vec3 n{0, 0, 0};
  for (size_t k = 0; k < poly.size(); ++k) n += cross(b.points[poly[k]], b.points[poly[(k + 1) % poly.size()]]);
  return n;
}

/// At an open curve's end vertex, the extension's side runs along the other curve of s there
/// continued (paper Fig. 12: the extension meets the adjacent sheet along it). On facets the
/// ruling computed from the facets' normals is tilted off that curve's surface by the
/// facets' chords, and its first step would leave the solid (a half-cylinder boss standing
/// against a side face, gmds' B45): it is replaced by that curve's first segment, reversed,
/// where the two are within 10 degrees.
void along_side_curves(const BRep& b, int s, int c, std::vector<Vec3>& ruling) {
  const BRep::Curve& C = b.curves[c];
  for (int end = 0; end < 2; ++end) {
    const int v = C.vertices[end];
    Vec3& r = end == 0 ? ruling.front() : ruling.back();
    for (int o : b.vertices[v].curves) {
      const BRep::Curve& D = b.curves[o];
      if (o == c || (D.surfaces[0] != s && D.surfaces[1] != s) || D.points.size() < 2) continue;
      const bool from_front = D.points.front() == b.vertices[v].point;
      const Vec3 p = b.points[b.vertices[v].point];
      const Vec3 q = b.points[from_front ? D.points[1] : D.points[D.points.size() - 2]];
      if (!(norm(q - p) > 0)) continue;
      const Vec3 along = normalized(p - q);
      if (dot(along, r) > std::cos(10 * M_PI / 180)) r = along;
    }
  }
}

/// The surface's polygons at each of its points.
std::map<Index, std::vector<Index>> polygons_at_points(const BRep& b, int s) {
  std::map<Index, std::vector<Index>> at;
  for (Index p : b.surfaces[s].polygons)
    for (Index q : b.polygons[p]) at[q].push_back(p);
  return at;
}

/// At surface s's point pt, where the curve runs along tau: the surface's outward normal (the
/// CAD's where there is one, found by projecting a point just off the surface; else the
/// angle-weighted normal of its facets) and the ruling, normal to the curve in the surface's
/// tangent plane, pointing away from the surface. False, with the problem, when there is none.
bool normal_and_ruling(const BRep& b, int s, const std::map<Index, std::vector<Index>>& at, Index pt,
                       const Vec3& tau, double diag, Vec3& normal, Vec3& ruling, std::string& problem) {
  const Vec3& p = b.points[pt];
  Vec3 nf{0, 0, 0}, inward{0, 0, 0};
  const auto it = at.find(pt);
  if (it != at.end())
    for (Index poly : it->second) {
      const auto& q = b.polygons[poly];
      const size_t k = std::find(q.begin(), q.end(), pt) - q.begin();
      const Vec3 u = b.points[q[(k + 1) % q.size()]] - p, w = b.points[q[(k + q.size() - 1) % q.size()]] - p;
      const double ang = std::acos(std::clamp(dot(normalized(u), normalized(w)), -1.0, 1.0));
      nf += normalized(newell(b, q)) * ang;
      Vec3 g{0, 0, 0};
      for (Index v : q) g += b.points[v];
      inward += g / static_cast<double>(q.size()) - p;
    }
  if (norm(nf) == 0) {
    problem = "the surface has no facet at curve point " + std::to_string(pt);
    return false;
  }
  nf = normalized(nf);
  if (b.cad) {
    // The exact normal: the foot of a point off the surface, above a point a little inside
    // the face (at the curve itself the foot may be clamped to the face's border).
    const double h = 1e-3 * diag;
    const Vec3 q = p + (norm(inward) > 0 ? normalized(inward) * h : Vec3{0, 0, 0}) + nf * h;
    const Vec3 d = q - b.cad->closest_on_surface(s, q);
    if (norm(d) > 0.5 * h && dot(d, nf) > 0) nf = normalized(d);
  }
  normal = nf;
  Vec3 t = cross(nf, tau);
  if (!(norm(t) > 0)) {
    problem = "no ruling at curve point " + std::to_string(pt);
    return false;
  }
  t = normalized(t);
  if (dot(t, inward) > 0) t = t * -1.0;
  ruling = t;
  return true;
}

/// Whether every ruling points well into the region the closed curve bounds: towards its
/// centroid, at more than 0.2 of the way (a cylinder's generators run across that direction,
/// up to the facets' tilt).
bool converging(const BRep& b, const std::vector<Index>& pts, const std::vector<Vec3>& ruling) {
  Vec3 g{0, 0, 0};
  for (Index p : pts) g += b.points[p];
  g = g / static_cast<double>(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) {
    const Vec3 in = g - b.points[pts[i]];
    if (!(norm(in) > 0) || dot(ruling[i], normalized(in)) <= 0.2) return false;
  }
  return true;
}

/// The disc the closed curve bounds, spanning it (detail::spanning_surface) with its interior
/// points on surface s's continuation, each triangle's "+" normal on s's outward side.
RuledExtension surface_disc(const BRep& b, const Solid& solid, int s, const std::vector<Index>& pts,
                            const std::vector<Vec3>& normal) {
  RuledExtension out;
  std::vector<Vec3> ring;
  for (Index p : pts) ring.push_back(solid.planar_points()[p]);
  std::function<Vec3(const Vec3&)> place;
  if (b.cad) place = [&](const Vec3& q) { return b.cad->closest_on_surface(s, q); };
  SpanningSurface disc = spanning_surface(solid, ring, place);
  if (!disc.problem.empty()) {
    out.problem = "its extension, the disc the curve bounds on the surface's continuation, is refused: " + disc.problem;
    return out;
  }
  Vec3 side{0, 0, 0};
  for (const Vec3& n : normal) side += n;
  const double sign = dot(side, disc.normal) >= 0 ? 1 : -1;
  out.polygons = std::move(disc.triangles);
  for (const Vec3& n : disc.normals) out.normals.push_back(n * sign);
  return out;
}

/// A cylinder (every normal at the curve perpendicular to one direction, its axis) is
/// continued along its generators: where the curve is not normal to them (a boss's base on a
/// curved face), the direction normal to the curve in the tangent plane would twist the tube.
/// The rulings become the axis, oriented as they were, when they all agree on its side.
void along_generators(const std::vector<Vec3>& normal, std::vector<Vec3>& ruling) {
  Vec3 axis{0, 0, 0};
  for (size_t i = 0; i < normal.size(); ++i)
    for (size_t j = i + 1; j < normal.size(); ++j)
      if (const Vec3 c = cross(normal[i], normal[j]); norm(c) > norm(axis)) axis = c;
  if (!(norm(axis) > 1e-6)) return;  // all normals alike: a plane's
  axis = normalized(axis);
  for (const Vec3& n : normal)
    if (std::abs(dot(n, axis)) > 1e-4) return;  // not a cylinder (the CAD normals to about 1e-5)
  const double side = dot(axis, ruling.front()) > 0 ? 1 : -1;
  for (const Vec3& r : ruling)
    if (dot(axis, r) * side < 1e-3) return;  // the rulings do not agree on the axis' side
  for (Vec3& r : ruling) r = axis * side;
}

/// Where a ruling leaves (or enters) the solid: the point, and the facet it crosses, as a key
/// that is the same for every facet of one planar surface (its surface id) and different for
/// each facet of a curved one (-2 - the polygon), so that between two rulings with one key
/// the crossing is one plane.
struct Exit {
  Vec3 at;
  int key = -1;
  int surface = -1;
};

/// Where a ruling is inside the solid, from its foot: its first exit, then (a ruling that
/// leaves the solid and enters it again, past a notch) an entry and an exit per further piece.
using Profile = std::vector<Exit>;

/// A ruling of the extension: its foot p on the curve, direction r, the surface's outward
/// normal n there, and its profile as seen from the rulings before it (left) and after it
/// (right); the two differ only where the exit jumps (the ruling grazes an edge of the exit,
/// and the solid goes on along it: a slot's wall parallel to the rulings), or where a piece
/// past a notch begins or ends.
struct Column {
  Vec3 p, r, n;
  Profile left, right;
};

std::vector<int> keys(const Profile& q) {
  std::vector<int> k;
  for (const Exit& e : q) k.push_back(e.key);
  return k;
}

/// The crossing of the ray p + t r after t = smin with the model (RayIndex::first_hit), or false.
bool cross_boundary(const BRep& b, const RayIndex& rays, const std::vector<Vec3>& at_plane, const Vec3& p,
                    const Vec3& r, Index skip, Index skip2, double smin, double& t, Exit& e) {
  size_t hit = 0;
  t = rays.first_hit(p, r, skip, skip2, smin, e.surface, hit);
  if (t < 0) return false;
  e.at = p + r * t;
  e.key = b.surfaces[e.surface].planar ? e.surface : -2 - static_cast<int>(hit);
  // A ruling along an axis that ends on a polygon perpendicular to it (all its corners with
  // one coordinate there): the exit takes that coordinate exactly, so that it lies on the
  // model's face, not an ulp off (the PLC would have a sliver there).
  const auto& q = b.polygons[hit];
  for (auto [rc, x, k] : {std::tuple{r.x, &e.at.x, 0}, std::tuple{r.y, &e.at.y, 1}, std::tuple{r.z, &e.at.z, 2}}) {
    if (std::abs(rc) != 1) continue;
    const double c = at_plane[q[0]][k];
    if (std::all_of(q.begin(), q.end(), [&](Index v) { return at_plane[v][k] == c; })) *x = c;
  }
  return true;
}

/// Whether a point is within d of the outside of the solid: one of the six axis steps of
/// length d from it leaves the solid (a segment on the boundary has its points so).
bool at_boundary(const Solid& solid, const Vec3& q, double d) {
  for (const Vec3& e : {Vec3{1, 0, 0}, Vec3{-1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, -1, 0}, Vec3{0, 0, 1}, Vec3{0, 0, -1}})
    if (!inside(solid, q + e * d)) return true;
  return false;
}

/// The rulings the pieces past a notch may take in one extension (each searches every
/// crossing along it): a fast refusal where they would take minutes.
constexpr long kPastNotchRulings = 20000;

/// The ruling's profile, with at most `pieces` pieces inside the solid (1: its first exit
/// only). With more, every crossing of the boundary along the ruling is found, and the parts
/// between them are inside or outside by their midpoints: a ruling through an edge of the
/// boundary (a graze: two crossings within tol) stays inside, and a part inside along a wall
/// (within tol of the outside) is none.
bool shoot(const BRep& b, const RayIndex& rays, const Solid& solid, const std::vector<Vec3>& at_plane, const Vec3& p,
           const Vec3& r, Index skip, Index skip2, double tol, int pieces, Profile& out, long& budget) {
  out.clear();
  if (pieces > 1 && --budget < 0) return false;
  double t = 0;
  Exit e;
  if (!cross_boundary(b, rays, at_plane, p, r, skip, skip2, tol, t, e)) return false;
  if (pieces == 1) {
    out.push_back(e);
    return true;
  }
  std::vector<std::pair<double, Exit>> xs{{t, e}};
  for (int k = 0; k < 4 * pieces && cross_boundary(b, rays, at_plane, p, r, skip, skip2, t + 1e-6 * tol, t, e); ++k)
    if (t - xs.back().first > tol) xs.push_back({t, e});
  // Whether the part before crossing i is inside (the first: the ruling starts into the solid).
  std::vector<char> in(xs.size() + 1, 0);
  in[0] = 1;
  for (size_t i = 1; i < xs.size(); ++i) {
    const Vec3 mid = p + r * (0.5 * (xs[i - 1].first + xs[i].first));
    in[i] = inside(solid, mid) && !at_boundary(solid, mid, tol);
  }
  for (size_t i = 0; i < xs.size() && static_cast<int>(out.size()) < 2 * pieces - 1; ++i)
    if (in[i] != in[i + 1]) out.push_back(xs[i].second);
  if (out.size() % 2 == 0) out.pop_back();  // an entry without its exit (the pieces counted)
  return !out.empty();
}

/// Whether the point at distance s from the foot along the ruling is inside by the profile.
bool inside_by(const Column& c, const Profile& q, double s) {
  double lo = 0;
  for (size_t i = 0; i < q.size(); i += 2) {
    const double hi = dot(q[i].at - c.p, c.r);
    if (s > lo && s < hi) return true;
    if (i + 1 < q.size()) lo = dot(q[i + 1].at - c.p, c.r);
  }
  return false;
}

/// At a change of the profile (x.left before it, x.right after it, on one ruling): the parts
/// of the ruling inside by one profile and outside by the other must lie on the boundary (a
/// wall along the ruling); points of the two within tol are made one. The problem, or "".
std::string join_profiles(const Solid& solid, Column& x, double tol, double diag, int pieces) {
  std::vector<double> at{0};
  for (const Profile* q : {&x.left, &x.right})
    for (const Exit& e : *q) at.push_back(dot(e.at - x.p, x.r));
  std::sort(at.begin(), at.end());
  for (size_t k = 0; k + 1 < at.size(); ++k) {
    if (at[k + 1] - at[k] <= tol) continue;
    const double mid = 0.5 * (at[k] + at[k + 1]);
    if (inside_by(x, x.left, mid) == inside_by(x, x.right, mid)) continue;
    for (double f : {0.25, 0.5, 0.75})
      if (!at_boundary(solid, x.p + x.r * (at[k] + (at[k + 1] - at[k]) * f), 1e-6 * diag)) {
        const int from = x.left.empty() ? -1 : x.left.back().surface, to = x.right.empty() ? -1 : x.right.back().surface;
        return "its extension's rulings jump at (" + std::to_string(x.p.x) + ", " + std::to_string(x.p.y) + ", " +
               std::to_string(x.p.z) + ") from surface " + std::to_string(from) + " to surface " + std::to_string(to) +
               " across the solid";
      }
  }
  // One point where the two meet within tol (on the edge between two facets); within a few
  // tol for the pieces past a notch (an entry and an exit where it closes to a point,
  // shoot's crossings within tol being one).
  const double near = pieces > 1 ? 4 * tol : tol;
  for (Exit& e : x.left)
    for (const Exit& f : x.right)
      if (norm(e.at - f.at) <= near) e.at = f.at;
  for (Profile* q : {&x.left, &x.right})
    for (size_t i = 1; i < q->size(); ++i)
      if (norm((*q)[i].at - (*q)[i - 1].at) <= near) (*q)[i].at = (*q)[i - 1].at;
  return "";
}

/// The rulings from column a to column c (both included; the feet of curve points a_point and
/// c_point, whose polygons the rulings between them skip): where their profiles cross
/// different facets (keys), the ruling at the change, found by bisection along the curve
/// segment (the foot and direction interpolated), with its two profiles (join_profiles). A
/// problem (and no column) when a ruling misses the boundary, a jump runs inside the solid,
/// or the changes do not end.
std::vector<Column> exit_columns(const BRep& b, const RayIndex& rays, const Solid& solid,
                                 const std::vector<Vec3>& at_plane, const Column& a, const Column& c, Index a_point,
                                 Index c_point, double tol, double diag, int pieces, long& budget,
                                 std::string& problem) {
  auto column_at = [&](double t, Column& out) {
    out.p = a.p + (c.p - a.p) * t;
    out.r = a.r == c.r ? a.r : normalized(a.r * (1 - t) + c.r * t);
    out.n = normalized(a.n * (1 - t) + c.n * t);
    if (!shoot(b, rays, solid, at_plane, out.p, out.r, a_point, c_point, tol, pieces, out.left, budget)) return false;
    out.right = out.left;
    return true;
  };
  std::vector<Column> cols{a, c};
  std::vector<double> ts{0, 1};
  std::vector<char> checked{0, 0};  // whether the span after column k was sampled
  for (size_t k = 0, rounds = 0; k + 1 < cols.size(); ++rounds) {
    // (the pieces past a notch: every crossing along each ruling is searched, so fewer)
    if (cols.size() > (pieces > 1 ? 256u : 4096u) || rounds > 65536) {
      problem = "its extension's exit changes facet more than " + std::to_string(pieces > 1 ? 256 : 4096) +
                " times between two curve points";
      return {};
    }
    const std::vector<int> ka = keys(cols[k].right), kc = keys(cols[k + 1].left);
    if (ka == kc) {
      // One key at both ends: a facet in between (an island of another surface) shows at a
      // sample; then the span is split there and its changes found.
      bool split = false;
      if (!checked[k])
        for (double f : {0.25, 0.5, 0.75}) {
          Column x;
          const double t = ts[k] + (ts[k + 1] - ts[k]) * f;
          if (!column_at(t, x)) break;
          if (keys(x.left) != ka) {
            cols.insert(cols.begin() + k + 1, x);
            ts.insert(ts.begin() + k + 1, t);
            checked.insert(checked.begin() + k + 1, 0);
            split = true;
            break;
          }
        }
      checked[k] = 1;
      if (!split) ++k;
      continue;
    }
    double lo = ts[k], hi = ts[k + 1];
    Column L = cols[k], H = cols[k + 1];
    for (int it = 0; it < 80 && hi - lo > 1e-16; ++it) {
      const double mid = 0.5 * (lo + hi);
      Column x;
      if (!column_at(mid, x)) {
        problem = budget < 0 ? "its extension past a notch needs more than " + std::to_string(kPastNotchRulings) + " rulings"
                             : "a ruling of its extension does not meet the boundary";
        return {};
      }
      if (keys(x.left) == ka) lo = mid, L = x;
      else hi = mid, H = x;
    }
    Column x = H;
    x.left = L.right;  // the profile before the change
    if (problem = join_profiles(solid, x, tol, diag, pieces); !problem.empty()) return {};
    // A change at a column's foot (its exit on a facet's edge): that column takes the profile
    // on the change's side, rather than a strip of no width beside it.
    auto take = [&](Profile& e, const Profile& from) {
      const Profile old = e;
      e = from;
      for (Exit& x : e)
        for (const Exit& o : old)
          if (norm(o.at - x.at) <= tol) x.at = o.at;  // the same point: no jump
    };
    if (norm(x.p - cols[k].p) <= 1e-6 * diag) {
      take(cols[k].right, x.right);
      continue;
    }
    if (norm(x.p - cols[k + 1].p) <= 1e-6 * diag) {
      take(cols[k + 1].left, x.left);
      continue;
    }
    cols.insert(cols.begin() + k + 1, x);
    ts.insert(ts.begin() + k + 1, 0.5 * (lo + hi));
    checked.insert(checked.begin() + k + 1, 0);  // the span up to it is sampled next
  }
  return cols;
}

/// An open curve's extension ends at its first and last rulings: each of their pieces (from
/// `from` to `to`) must run along the boundary (a surface at the end vertex holding it, as a
/// side wall normal to the curve holds a cylinder's generator), the solid just past it
/// (`along`: out past the curve's end) empty; else the level 2 sheet would end inside. The
/// problem, or "".
std::string side_inside(const Solid& solid, const Column& end, const Vec3& from, const Vec3& to, const Vec3& along,
                        double diag) {
  Vec3 away = along - end.r * dot(along, end.r);
  if (!(norm(away) > 0)) return "";
  away = normalized(away);
  for (double f : {0.25, 0.5, 0.75})
    if (inside(solid, from + (to - from) * f + away * (1e-6 * diag)))
      return "its extension's side at the curve's end (" + std::to_string(end.p.x) + ", " + std::to_string(end.p.y) +
             ", " + std::to_string(end.p.z) + ") runs inside the solid, on no surface";
  return "";
}

/// The strip between two columns as triangles, one polygon per piece of their profiles (a's
/// right, c's left: the same number of pieces), from its start (the foot, or the piece's
/// entry) to its exit on both; with the points of each column's other profile that lie inside
/// the piece (at a jump the nearer exit, where a notch begins its entry and exit), which
/// would otherwise meet the next strip's edge in a T. A quad is split along the diagonal from
/// a's start, a longer polygon by clipping its fattest ears. Each triangle with its piece.
std::vector<std::pair<std::vector<Vec3>, int>> strip_triangles(const Column& a, const Column& c) {
  std::vector<std::pair<std::vector<Vec3>, int>> out;
  const size_t pieces = std::min(a.right.size(), c.left.size()) / 2 + 1;
  auto inner = [](const Column& k, const Profile& other, const Vec3& from, const Vec3& to) {
    const double lo = dot(from - k.p, k.r), hi = dot(to - k.p, k.r);
    std::vector<std::pair<double, Vec3>> pts;
    for (const Exit& e : other) {
      const double s = dot(e.at - k.p, k.r);
      if (s > lo && s < hi && !(e.at == from) && !(e.at == to) &&
          std::none_of(pts.begin(), pts.end(), [&](const auto& q) { return q.second == e.at; }))
        pts.push_back({s, e.at});
    }
    std::sort(pts.begin(), pts.end(), [](const auto& u, const auto& v) { return u.first < v.first; });
    std::vector<Vec3> v;
    for (const auto& q : pts) v.push_back(q.second);
    return v;
  };
  for (size_t i = 0; i < pieces; ++i) {
    const Vec3 a0 = i == 0 ? a.p : a.right[2 * i - 1].at, a1 = a.right[2 * i].at;
    const Vec3 c0 = i == 0 ? c.p : c.left[2 * i - 1].at, c1 = c.left[2 * i].at;
    std::vector<Vec3> poly{a0, c0};
    for (const Vec3& q : inner(c, c.right, c0, c1)) poly.push_back(q);
    poly.push_back(c1);
    poly.push_back(a1);
    const std::vector<Vec3> back = inner(a, a.left, a0, a1);
    poly.insert(poly.end(), back.rbegin(), back.rend());
    if (poly.size() == 4) {  // the start a0's diagonal
      out.push_back({{poly[0], poly[1], poly[2]}, static_cast<int>(i)});
      out.push_back({{poly[0], poly[2], poly[3]}, static_cast<int>(i)});
      continue;
    }
    while (poly.size() > 3) {
      size_t best = 0;
      double quality = -1;
      for (size_t k = 0; k < poly.size(); ++k) {
        const Vec3 &u = poly[(k + poly.size() - 1) % poly.size()], &v = poly[k], &w = poly[(k + 1) % poly.size()];
        const double per = norm(v - u) + norm(w - v) + norm(u - w);
        const double q = per > 0 ? norm(cross(v - u, w - u)) / (per * per) : 0;
        if (q > quality) quality = q, best = k;
      }
      const size_t n = poly.size();
      out.push_back({{poly[(best + n - 1) % n], poly[best], poly[(best + 1) % n]}, static_cast<int>(i)});
      poly.erase(poly.begin() + best);
    }
    out.push_back({poly, static_cast<int>(i)});
  }
  return out;
}

/// The triangles connected through shared edges to one of piece 0 (a piece past a notch
/// that never meets the first pieces, e.g. across a gap of the part, is not the extension).
void keep_joined(RuledExtension& out, const std::vector<int>& piece) {
  const size_t T = out.polygons.size();
  UnionFind u(T);
  std::map<std::array<double, 6>, size_t> edge;
  for (size_t t = 0; t < T; ++t)
    for (size_t k = 0; k < 3; ++k) {
      Vec3 p = out.polygons[t][k], q = out.polygons[t][(k + 1) % 3];
      std::array<double, 6> key{p.x, p.y, p.z, q.x, q.y, q.z};
      if (std::array<double, 3>{q.x, q.y, q.z} < std::array<double, 3>{p.x, p.y, p.z})
        key = {q.x, q.y, q.z, p.x, p.y, p.z};
      auto [it, fresh] = edge.emplace(key, t);
      if (!fresh) u.join(it->second, t);
    }
  std::vector<char> rooted(T, 0);
  for (size_t t = 0; t < T; ++t)
    if (piece[t] == 0) rooted[u.find(t)] = 1;
  RuledExtension kept;
  for (size_t t = 0; t < T; ++t)
    if (rooted[u.find(t)]) kept.polygons.push_back(out.polygons[t]), kept.normals.push_back(out.normals[t]);
  out.polygons = std::move(kept.polygons);
  out.normals = std::move(kept.normals);
}

/// The extension swept from the curve points pts along their rulings, each ruling taken in at
/// most `pieces` pieces inside the solid: between two rulings leaving through different
/// facets (exit_columns), the rulings where the exit changes; an open curve's end rulings
/// must run along the boundary (side_inside); the strips as triangles facing the surface's
/// outward normal (the cut's "+" side).
RuledExtension sweep(const BRep& b, const RayIndex& rays, const Solid& solid, const std::vector<Vec3>& at_plane,
                     const std::vector<Index>& pts, const std::vector<Vec3>& ruling, const std::vector<Vec3>& normal,
                     bool open, double tol, double diag, int pieces) {
  RuledExtension out;
  long budget = kPastNotchRulings;  // (counted with pieces > 1 only)
  const size_t n = pts.size(), strips = open ? n - 1 : n;
  std::vector<Column> cols;
  for (size_t i = 0; i < n; ++i) {
    Column c{at_plane[pts[i]], ruling[i], normal[i], {}, {}};
    if (!shoot(b, rays, solid, at_plane, c.p, c.r, pts[i], pts[i], tol, pieces, c.left, budget)) {
      out.problem = "the ruling at curve point " + std::to_string(pts[i]) + " does not meet the boundary";
      return out;
    }
    c.right = c.left;
    cols.push_back(c);
  }
  std::vector<Column> all;
  for (size_t i = 0; i < strips; ++i) {
    std::vector<Column> strip = exit_columns(b, rays, solid, at_plane, cols[i], cols[(i + 1) % n], pts[i], pts[(i + 1) % n],
                                             tol, diag, pieces, budget, out.problem);
    if (!out.problem.empty()) return out;
    all.insert(all.end(), strip.begin(), strip.end() - 1);
  }
  if (open) {
    all.push_back(cols.back());
    for (auto [end, q, along] : {std::tuple{&all.front(), &all.front().right, b.points[pts[0]] - b.points[pts[1]]},
                                 std::tuple{&all.back(), &all.back().left, b.points[pts[n - 1]] - b.points[pts[n - 2]]}})
      for (size_t i = 0; i < q->size() && out.problem.empty(); i += 2)
        out.problem = side_inside(solid, *end, i == 0 ? end->p : (*q)[i - 1].at, (*q)[i].at, along, diag);
    if (!out.problem.empty()) return out;
  }
  const size_t m = all.size();
  std::vector<int> piece;
  for (size_t k = 0; k < (open ? m - 1 : m); ++k) {
    const Column &a = all[k], &c = all[(k + 1) % m];
    const Vec3 side = a.n + c.n;
    for (auto& [tri, i] : strip_triangles(a, c)) {
      Vec3 tn = cross(tri[1] - tri[0], tri[2] - tri[0]);
      if (!(norm(tn) > 0)) continue;
      tn = normalized(tn);
      if (dot(tn, side) < 0) tn = tn * -1.0;
      out.polygons.push_back(std::move(tri));
      out.normals.push_back(tn);
      piece.push_back(i);
    }
  }
  if (pieces > 1) keep_joined(out, piece);
  return out;
}

}  // namespace

RuledExtension ruled_extension(const BRep& b, const Solid& solid, int s, int c, double tol) {
  RuledExtension out;
  // The curve's points where the PLC will have them (on their planes: the same coordinates as
  // the other points of an axial plane they are on), so that a ruling along an axis stays
  // in the planes its point is on.
  const std::vector<Vec3>& at_plane = solid.planar_points();
  const BRep::Curve& C = b.curves[c];
  // A closed curve's points once (front == back); an open one's from vertex to vertex, whose
  // first and last rulings are the extension's sides.
  const bool open = C.vertices[0] >= 0;
  std::vector<Index> pts(C.points.begin(), C.points.end() - (open ? 0 : 1));
  const size_t n = pts.size();
  if (n < (open ? 2u : 3u)) {
    out.problem = "the curve has fewer than " + std::string(open ? "2" : "3") + " points";
    return out;
  }
  // Neighbours along the curve: around a closed one, clamped at an open one's ends.
  auto prev = [&](size_t i) { return open ? (i == 0 ? 0 : i - 1) : (i + n - 1) % n; };
  auto next = [&](size_t i) { return open ? std::min(i + 1, n - 1) : (i + 1) % n; };
  const auto at = polygons_at_points(b, s);
  const double diag = parts::bbox_diag(b);
  // Per curve point: the surface's outward normal and the ruling, normal to the curve in the
  // surface's tangent plane, pointing away from the surface.
  std::vector<Vec3> normal(n), ruling(n);
  for (size_t i = 0; i < n; ++i) {
    const Vec3 tau = b.points[pts[next(i)]] - b.points[pts[prev(i)]];
    if (!normal_and_ruling(b, s, at, pts[i], tau, diag, normal[i], ruling[i], out.problem)) return out;
  }
  // Rulings that all run into the region the curve bounds (a boss standing on a curved face:
  // the face continued under it) would cross each other: the extension is then the disc the
  // curve bounds, on the surface's continuation (its untrimmed CAD surface; on facets, the
  // harmonic disc).
  // A ruling turned against both its neighbours' was oriented from a misleading facet: along
  // the curve the rulings turn smoothly.
  for (size_t i = 0; i < n; ++i)
    if (prev(i) != i && next(i) != i && dot(ruling[i], ruling[prev(i)]) < 0 && dot(ruling[i], ruling[next(i)]) < 0)
      ruling[i] = ruling[i] * -1.0;
  if (!open && converging(b, pts, ruling)) return surface_disc(b, solid, s, pts, normal);
  along_generators(normal, ruling);
  if (open) along_side_curves(b, s, c, ruling);
  // Parallel rulings (a cylinder) are made one direction, exactly an axis where they are
  // one to rounding, so that the strips between them are planar and meet the model's
  // imprinted lines exactly.
  Vec3 mean{0, 0, 0};
  for (const Vec3& t : ruling) mean += t;
  if (norm(mean) > 0) {
    mean = normalized(mean);
    bool parallel = true;
    for (const Vec3& t : ruling) parallel = parallel && norm(t - mean) < 1e-6;
    if (parallel) {
      for (double* x : {&mean.x, &mean.y, &mean.z})
        if (std::abs(*x) < 1e-9) *x = 0;
      mean = normalized(mean);
      for (double* x : {&mean.x, &mean.y, &mean.z})
        if (std::abs(std::abs(*x) - 1) < 1e-12) *x = *x > 0 ? 1 : -1;
      std::fill(ruling.begin(), ruling.end(), mean);
    }
  }
  // A ruling that leaves the solid and enters it again (past a notch under the curve) makes
  // the rulings jump across the solid where the notch begins: its pieces past the notch are
  // then part of the extension too, where they join the first ones.
  const RayIndex rays(b);
  RuledExtension swept = sweep(b, rays, solid, at_plane, pts, ruling, normal, open, tol, diag, 1);
  if (swept.problem.find("across the solid") != std::string::npos) {
    RuledExtension further = sweep(b, rays, solid, at_plane, pts, ruling, normal, open, tol, diag, 2);
    if (further.problem.empty()) return further;
  }
  return swept;
}

bool tangent_plane_along(const BRep& b, int s, int c, double tol, TangentPlane& out) {
  const BRep::Curve& C = b.curves[c];
  if (C.vertices[0] < 0 || C.points.size() < 2) return false;
  const Vec3 a = b.points[C.points.front()], e = b.points[C.points.back()];
  const Vec3 tau = e - a;
  if (!(norm(tau) > tol)) return false;
  for (Index q : C.points)
    if (norm(cross(normalized(tau), b.points[q] - a)) > tol) return false;  // not straight
  const auto at = polygons_at_points(b, s);
  const double diag = parts::bbox_diag(b);
  std::string problem;
  Vec3 n0, r0;
  for (size_t i = 0; i < C.points.size(); ++i) {
    Vec3 n, r;
    if (!normal_and_ruling(b, s, at, C.points[i], tau, diag, n, r, problem)) return false;
    if (i == 0) n0 = n, r0 = r;
    else if (norm(n - n0) > 1e-5 || norm(r - r0) > 1e-5) return false;  // the tangent plane turns
  }
  out.normal = normalized(cross(tau, r0));
  if (dot(out.normal, n0) < 0) out.normal = out.normal * -1.0;
  out.ruling = r0;
  out.plane = {a, e, a + r0 * norm(tau)};
  return true;
}

}  // namespace funsheet::classify::detail
