// The PLC builder (see plc.hpp). The one translation unit of src/generate that uses CGAL.
//
// Route: (1) facets = model polygons + cut polygons, each with its exact plane; (2) for each
// pair of non-parallel facets, the exact intersection of the two closed polygons (segments
// and isolated points on the line of the two planes); (3) all segments (facet borders and
// intersections) split at every point where they meet; (4) each facet triangulated in its
// plane (constrained Delaunay) with every sub-segment and point lying in it as constraints;
// (5) the triangles converted to doubles and checked (validate_plc).
#include "generate/plc.hpp"
#include "generate/outline.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>

#include "mesh/bbox.hpp"
#include "model/brep.hpp"
#include "model/exact_planar.hpp"

namespace funsheet::generate {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using P3 = K::Point_3;
using P2 = K::Point_2;
using FT = K::FT;

// ---- exact points, one id per distinct point -------------------------------------------

Vec3 to_vec(const P3& q) { return {CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())}; }

struct Points {
  std::vector<P3> p;
  std::vector<Vec3> approx;
  std::map<P3, Index> id;  // K::Point_3's operator< is lexicographic and exact
  Index add(const P3& q) {
    auto [it, inserted] = id.emplace(q, static_cast<Index>(p.size()));
    if (inserted) {
      p.push_back(q);
      approx.push_back(to_vec(q));
    }
    return it->second;
  }
};

P3 exact(const Vec3& v) { return P3(v.x, v.y, v.z); }

// ---- planar facets ---------------------------------------------------------------------

struct Facet {
  std::vector<Index> loop;  // corners, in order
  int marker = 0;
  K::Plane_3 plane;
  int drop = 2;         // coordinate dropped to project onto 2D
  bool ccw = true;      // orientation of the projected loop
  std::string name;     // for messages
  std::vector<P2> poly; // projected loop
  CGAL::Bbox_3 box;
};

P2 project(const P3& p, int drop) {
  switch (drop) {
    case 0: return P2(p.y(), p.z());
    case 1: return P2(p.z(), p.x());
    default: return P2(p.x(), p.y());
  }
}

int dominant_axis(const K::Vector_3& n) {
  FT ax = CGAL::abs(n.x()), ay = CGAL::abs(n.y()), az = CGAL::abs(n.z());
  if (ax >= ay && ax >= az) return 0;
  if (ay >= az) return 1;
  return 2;
}

/// Closed-polygon membership in the facet's plane (p assumed on the plane).
bool in_closed(const Facet& f, const P3& p) {
  return CGAL::bounded_side_2(f.poly.begin(), f.poly.end(), project(p, f.drop), K()) !=
         CGAL::ON_UNBOUNDED_SIDE;
}
bool in_open_2d(const Facet& f, const P2& p) {
  return CGAL::bounded_side_2(f.poly.begin(), f.poly.end(), p, K()) == CGAL::ON_BOUNDED_SIDE;
}

// Constrained Delaunay triangulation of a facet's plane, vertices carrying PLC point ids.
using Vb = CGAL::Triangulation_vertex_base_with_info_2<Index, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::No_constraint_intersection_tag>;
// (Splitting a non-planar polygon: a point may lie on a constraint, as in a T.)
using CdtT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::No_constraint_intersection_requiring_constructions_tag>;

using Seg = std::pair<Index, Index>;
Seg seg(Index a, Index b) { return a < b ? Seg{a, b} : Seg{b, a}; }

/// What a cut polygon must contain besides its loop: the points and segments where other
/// cuts cross it (see add_crossings() below).
struct Inside {
  std::vector<Index> points;
  std::vector<Seg> segments;
};

/// Whether the points lie exactly on one plane (set when they do).
bool exact_plane(const Points& pts, const std::vector<Index>& loop, const std::vector<Index>& extra,
                 K::Plane_3& plane) {
  size_t k = 2;
  while (k < loop.size() && CGAL::collinear(pts.p[loop[0]], pts.p[loop[1]], pts.p[loop[k]])) ++k;
  if (k >= loop.size()) return false;
  plane = K::Plane_3(pts.p[loop[0]], pts.p[loop[1]], pts.p[loop[k]]);
  for (Index v : loop)
    if (!plane.has_on(pts.p[v])) return false;
  for (Index v : extra)
    if (!plane.has_on(pts.p[v])) return false;
  return true;
}

std::vector<Index> dedup_loop(std::vector<Index> loop) {
  std::vector<Index> out;
  for (Index v : loop)
    if (out.empty() || out.back() != v) out.push_back(v);
  while (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

/// The loop without its spikes: corners where it turns back on itself (the next corner on the
/// segment to the previous one, within tol), as a section has where its plane only touches the
/// model along an edge. Repeated until none is left.
std::vector<Index> without_spikes(std::vector<Index> loop, const Points& pts, double tol) {
  for (bool changed = true; changed && loop.size() >= 3;) {
    changed = false;
    for (size_t k = 0; k < loop.size() && loop.size() >= 3; ++k) {
      const Vec3& a = pts.approx[loop[(k + loop.size() - 1) % loop.size()]];
      const Vec3& v = pts.approx[loop[k]];
      const Vec3& c = pts.approx[loop[(k + 1) % loop.size()]];
      const Vec3 u = v - a, w = c - v;
      const double lu = norm(u), lw = norm(w);
      if (lu == 0 || lw == 0 || dot(u, w) >= 0 || norm(cross(u, w)) / std::max(lu, lw) > tol) continue;
      loop.erase(loop.begin() + static_cast<std::ptrdiff_t>(k));
      changed = true;
      break;
    }
    loop = dedup_loop(std::move(loop));
  }
  return loop;
}

/// A loop that passes through one corner twice or more (pinched), as its simple loops: each
/// time the walk comes back to a corner it is on, the loop between the two visits is one part.
/// Parts with fewer than 3 corners (a spike, there and back) are dropped.
std::vector<std::vector<Index>> simple_parts(const std::vector<Index>& loop) {
  std::vector<std::vector<Index>> out;
  std::vector<Index> path;
  std::map<Index, size_t> at;  // corner -> its position on the path
  auto close = [&](size_t from) {
    std::vector<Index> part(path.begin() + static_cast<std::ptrdiff_t>(from), path.end());
    for (size_t k = from + 1; k < path.size(); ++k) at.erase(path[k]);
    path.resize(from + 1);
    if (part.size() >= 3) out.push_back(std::move(part));
  };
  for (Index v : loop) {
    if (auto it = at.find(v); it != at.end()) {
      close(it->second);
      continue;
    }
    at[v] = path.size();
    path.push_back(v);
  }
  if (path.size() >= 3) out.push_back(std::move(path));
  return out;
}

/// Where two of a non-planar polygon's constraints (its edges, the segments where other cuts
/// cross it) meet in their projection other than at a shared end: " near (x, y, z) (an edge of
/// the polygon and a crossing)", for the message; "" when none do.
std::string first_crossing(const Points& pts, const std::vector<Index>& loop, const Inside& inside, int drop) {
  std::vector<std::pair<Seg, bool>> all;  // segment, whether it is an edge of the loop
  for (size_t i = 0; i < loop.size(); ++i) all.push_back({{loop[i], loop[(i + 1) % loop.size()]}, true});
  for (const Seg& g : inside.segments) all.push_back({g, false});
  for (size_t i = 0; i < all.size(); ++i)
    for (size_t j = i + 1; j < all.size(); ++j) {
      const auto [a, b] = all[i].first;
      const auto [c, d] = all[j].first;
      const K::Segment_2 u(project(pts.p[a], drop), project(pts.p[b], drop)),
          v(project(pts.p[c], drop), project(pts.p[d], drop));
      if (seg(a, b) == seg(c, d) || u.is_degenerate() || v.is_degenerate() || !CGAL::do_intersect(u, v)) continue;
      if (a == c || a == d || b == c || b == d) {  // meeting only at their shared end is allowed
        const auto x = CGAL::intersection(u, v);
        if (x && boost::get<P2>(&*x)) continue;
      }
      std::ostringstream o;
      const Vec3 m = (pts.approx[a] + pts.approx[b] + pts.approx[c] + pts.approx[d]) * 0.25;
      o << " near (" << m.x << ", " << m.y << ", " << m.z << ") ("
        << (all[i].second ? "an edge of the polygon" : "a crossing") << " and "
        << (all[j].second ? "an edge of the polygon" : "a crossing") << ")";
      return o.str();
    }
  return "";
}

/// A loop's best-fit (Newell) normal in doubles: twice its area vector.
Vec3 newell_normal(const std::vector<Index>& loop, const Points& pts) {
  Vec3 nw{0, 0, 0};
  for (size_t i = 0; i < loop.size(); ++i) {
    const Vec3& a = pts.approx[loop[i]];
    const Vec3& b = pts.approx[loop[(i + 1) % loop.size()]];
    nw += Vec3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
  }
  return nw;
}

/// The axis dropped to project a loop: the dominant one of its Newell normal.
int newell_drop(const std::vector<Index>& loop, const Points& pts) {
  const Vec3 nw = newell_normal(loop, pts);
  return dominant_axis(K::Vector_3(nw.x, nw.y, nw.z));
}

/// Makes facets from one input polygon: itself when exactly planar, else the triangles of
/// its constrained triangulation in its best-fit projection (each one exactly planar).
void add_polygon(std::vector<Facet>& facets, const Points& pts, std::vector<Index> loop,
                 int marker, const std::string& name, const Inside& inside = {}) {
  loop = dedup_loop(std::move(loop));
  {
    std::set<Index> distinct(loop.begin(), loop.end());
    if (distinct.size() != loop.size() || loop.size() < 3)
      throw Error(name + ": fewer than 3 distinct corners or a repeated corner");
  }
  // Best-fit normal (Newell) picks the projection; exact planarity decides the route.
  const int drop = newell_drop(loop, pts);
  std::vector<P2> poly;
  for (Index v : loop) poly.push_back(project(pts.p[v], drop));
  if (!CGAL::is_simple_2(poly.begin(), poly.end(), K())) {
    std::ostringstream s;
    s.precision(9);
    s << name << ": polygon is self-intersecting (or degenerate) in its plane: its " << loop.size() << " corners";
    for (size_t i = 0; i < loop.size() && i < 4; ++i)
      s << " (" << pts.approx[loop[i]].x << ", " << pts.approx[loop[i]].y << ", " << pts.approx[loop[i]].z << ")";
    s << (loop.size() > 4 ? " ..." : "");
    throw Error(s.str());
  }
  if (CGAL::polygon_area_2(poly.begin(), poly.end(), K()) == 0)
    throw Error(name + ": polygon has zero area");
  // Exact plane through the corners (and what must lie inside), if there is one.
  std::vector<Index> extra = inside.points;
  for (const Seg& g : inside.segments) extra.push_back(g.first), extra.push_back(g.second);
  K::Plane_3 plane;
  const bool planar = exact_plane(pts, loop, extra, plane);
  auto make = [&](std::vector<Index> l, const K::Plane_3& pl, const std::string& nm) {
    Facet f;
    f.loop = std::move(l);
    f.marker = marker;
    f.plane = pl;
    f.drop = dominant_axis(pl.orthogonal_vector());
    for (Index v : f.loop) f.poly.push_back(project(pts.p[v], f.drop));
    f.ccw = CGAL::orientation_2(f.poly.begin(), f.poly.end(), K()) == CGAL::COUNTERCLOCKWISE;
    f.name = nm;
    f.box = pts.p[f.loop[0]].bbox();
    for (Index v : f.loop) f.box += pts.p[v].bbox();
    facets.push_back(std::move(f));
  };
  if (planar) {
    make(loop, plane, name);
    return;
  }
  // Not exactly planar (rounded coordinates): split into planar triangles, along the
  // segments where other cuts cross it.
  CdtT cdt;
  std::map<Index, CdtT::Vertex_handle> vh;
  std::set<CdtT::Vertex_handle> taken;
  auto vertex = [&](Index v) {
    auto it = vh.find(v);
    if (it != vh.end()) return it->second;
    auto h = cdt.insert(project(pts.p[v], drop));
    if (!taken.insert(h).second) throw Error(name + ": two of its points coincide in its projection");
    h->info() = v;
    return vh[v] = h;
  };
  for (Index v : loop) vertex(v);
  for (Index v : extra) vertex(v);
  try {
    for (size_t i = 0; i < loop.size(); ++i) cdt.insert_constraint(vertex(loop[i]), vertex(loop[(i + 1) % loop.size()]));
    for (const Seg& g : inside.segments) cdt.insert_constraint(vertex(g.first), vertex(g.second));
  } catch (const Error&) {
    throw;
  } catch (const std::exception&) {
    throw Error(name + ": the segments where other cuts cross it cross each other" + first_crossing(pts, loop, inside, drop));
  }
  bool ccw = CGAL::orientation_2(poly.begin(), poly.end(), K()) == CGAL::COUNTERCLOCKWISE;
  int t = 0;
  for (auto fit = cdt.finite_faces_begin(); fit != cdt.finite_faces_end(); ++fit) {
    P2 c = CGAL::centroid(fit->vertex(0)->point(), fit->vertex(1)->point(), fit->vertex(2)->point());
    if (CGAL::bounded_side_2(poly.begin(), poly.end(), c, K()) != CGAL::ON_BOUNDED_SIDE) continue;
    std::vector<Index> tri{fit->vertex(0)->info(), fit->vertex(1)->info(), fit->vertex(2)->info()};
    if (!ccw) std::swap(tri[1], tri[2]);
    K::Plane_3 tp(pts.p[tri[0]], pts.p[tri[1]], pts.p[tri[2]]);
    make(tri, tp, name + " (triangle " + std::to_string(t++) + " of a non-planar polygon)");
  }
}

// ---- snapping cut corners onto the model ----------------------------------------------

double dist(const Vec3& a, const Vec3& b) { return norm(a - b); }

/// The exact point that lies on the given planes (on the first three independent ones),
/// nearest q along them.
P3 onto_planes(const P3& q, const std::vector<K::Plane_3>& planes) {
  // Planes within rounding of parallel to one already used (a cut on a model face's plane,
  // each made exactly planar on its own) are the same plane here: their line of
  // intersection would lie anywhere.
  auto unit = [](const K::Plane_3& pl) {
    const K::Vector_3 n = pl.orthogonal_vector();
    return normalized(Vec3{CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z())});
  };
  std::vector<K::Plane_3> use;
  std::vector<Vec3> un;
  for (const K::Plane_3& pl : planes) {
    if (use.size() == 3) break;
    const Vec3 n = unit(pl);
    if (use.size() >= 1 && norm(cross(un[0], n)) < 1e-9) continue;
    if (use.size() == 2 && (norm(cross(un[1], n)) < 1e-9 || std::abs(dot(cross(un[0], un[1]), n)) < 1e-9)) continue;
    use.push_back(pl);
    un.push_back(n);
  }
  if (use.size() == 1) return use[0].has_on(q) ? q : use[0].projection(q);
  if (use.size() == 2)
    if (auto r = CGAL::intersection(use[0], use[1]))
      if (const K::Line_3* l = boost::get<K::Line_3>(&*r)) return l->has_on(q) ? q : l->projection(q);
  if (use.size() == 3)
    if (auto r = CGAL::intersection(use[0], use[1], use[2]))
      if (const P3* x = boost::get<P3>(&*r)) return *x;
  return q;
}

/// Snaps p onto an existing point, a model edge, an earlier cut's edge (`cut_edges`) or a model
/// facet within tol (exactly), and onto the planes `on` (those of the planar cut polygons it
/// must lie in). A corner of one cut on another's edge (two extensions meeting on a face) off
/// that edge by rounding would leave a sliver triangle in the face, which TetGen's tolerance
/// collapses (its own points closer than 1e-8 of the box merged: a crash in 1.5.0).
P3 snap(const Vec3& p, const Points& pts, const std::vector<Facet>& model, double tol,
        const std::vector<K::Plane_3>& on = {}, const std::vector<Seg>& cut_edges = {}, double cut_edge_tol = 0) {
  for (size_t i = 0; i < pts.approx.size(); ++i)
    if (dist(pts.approx[i], p) <= tol) return pts.p[i];
  P3 q = exact(p);
  // p onto the edge ab, when within `within` of it (and off its ends).
  auto onto_edge = [&](Index ia, Index ib, double within) -> std::optional<P3> {
    const Vec3& a = pts.approx[ia];
    const Vec3& b = pts.approx[ib];
    const Vec3 d = b - a;
    const double L2 = dot(d, d);
    if (L2 == 0) return std::nullopt;
    const double t = dot(p - a, d) / L2;
    if (t <= 0 || t >= 1 || dist(a + d * t, p) > within) return std::nullopt;
    const K::Line_3 edge(pts.p[ia], pts.p[ib]);
    // On the edge and on the planes it must stay on, where the edge crosses one near p (a
    // plane the edge does not meet near p is one p is not on: a cut p is not in).
    for (const K::Plane_3& pl : on)
      if (auto r = CGAL::intersection(edge, pl))
        if (const P3* x = boost::get<P3>(&*r); x && dist(to_vec(*x), p) <= within) return *x;
    return edge.projection(q);
  };
  for (const Facet& f : model)
    for (size_t i = 0; i < f.loop.size(); ++i)
      if (auto x = onto_edge(f.loop[i], f.loop[(i + 1) % f.loop.size()], tol)) return *x;
  for (const Seg& e : cut_edges)
    if (auto x = onto_edge(e.first, e.second, cut_edge_tol)) return *x;
  for (const Facet& f : model) {
    K::Vector_3 n = f.plane.orthogonal_vector();
    Vec3 na{CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z())};
    double nn = norm(na);
    if (nn == 0) continue;
    double d = std::abs(dot(p - pts.approx[f.loop[0]], na)) / nn;
    if (d > tol) continue;
    std::vector<K::Plane_3> planes{f.plane};
    planes.insert(planes.end(), on.begin(), on.end());
    P3 onp = onto_planes(q, planes);
    if (in_closed(f, onp) && dist(to_vec(onp), p) <= tol) return onp;
  }
  return onto_planes(q, on);
}

/// Whether the loop is a simple polygon in the projection add_polygon uses (the plane of its
/// Newell normal's dominant axis).
bool simple_in_projection(const std::vector<Index>& loop, const Points& pts) {
  if (loop.size() < 3) return true;  // add_polygon reports it
  const int drop = newell_drop(loop, pts);
  std::vector<P2> poly;
  for (Index v : loop) poly.push_back(project(pts.p[v], drop));
  return CGAL::is_simple_2(poly.begin(), poly.end(), K());
}

/// The loop with a corner at every PLC point (a model vertex, an earlier cut's corner) that
/// lies within tol of one of its edges, exactly there: a section whose edge runs through a
/// model vertex, each rounded on its own, would pass it by an ulp and leave a sliver triangle
/// between the two in the model's face (TetGen merges points that close, and 1.5.0 crashes).
std::vector<Index> through_nearby_points(const std::vector<Index>& loop, Points& corners, const Points& pts, double tol) {
  // The edge each point is near; a point near two (a sliver of a polygon, both of whose long
  // edges pass it) goes into neither: the loop would pass it twice.
  std::map<size_t, std::pair<size_t, double>> at;  // point -> (edge, parameter)
  std::set<size_t> ambiguous;
  for (size_t k = 0; k < loop.size(); ++k) {
    const Vec3 a = corners.approx[loop[k]], b = corners.approx[loop[(k + 1) % loop.size()]];
    const Vec3 d = b - a;
    const double L2 = dot(d, d);
    if (L2 == 0) continue;
    for (size_t i = 0; i < pts.approx.size(); ++i) {
      const double t = dot(pts.approx[i] - a, d) / L2;
      if (t <= 0 || t >= 1 || dist(a + d * t, pts.approx[i]) > tol) continue;
      if (dist(pts.approx[i], a) <= tol || dist(pts.approx[i], b) <= tol) continue;
      if (!at.emplace(i, std::pair{k, t}).second) ambiguous.insert(i);
    }
  }
  std::vector<std::vector<std::pair<double, Index>>> on(loop.size());
  for (const auto& [i, e] : at)
    if (!ambiguous.count(i)) on[e.first].emplace_back(e.second, corners.add(pts.p[i]));
  std::vector<Index> out;
  for (size_t k = 0; k < loop.size(); ++k) {
    out.push_back(loop[k]);
    std::sort(on[k].begin(), on[k].end());
    for (const auto& [t, v] : on[k]) out.push_back(v);
  }
  out = dedup_loop(std::move(out));
  // Where that folds the loop (a sliver of a ruled strip, whose other edge passes the point
  // too, in the projection), the loop stays as it was.
  if (out.size() != loop.size() && !simple_in_projection(out, corners)) return loop;
  return out;
}

/// The model surfaces (facet markers) within tol of p: a facet's plane within tol, and p's
/// projection onto it inside the facet or within tol of its border.
std::set<int> surfaces_near(const Vec3& p, const std::vector<Facet>& model, const Points& pts, double tol) {
  std::set<int> out;
  CGAL::Bbox_3 pb(p.x - tol, p.y - tol, p.z - tol, p.x + tol, p.y + tol, p.z + tol);
  for (const Facet& f : model) {
    if (out.count(f.marker) || !CGAL::do_overlap(f.box, pb)) continue;
    const P3 q = f.plane.projection(exact(p));
    if (dist(to_vec(q), p) > tol) continue;
    bool on = in_closed(f, q);
    for (size_t k = 0; k < f.loop.size() && !on; ++k) {
      const Vec3 a = pts.approx[f.loop[k]], e = pts.approx[f.loop[(k + 1) % f.loop.size()]] - a;
      const double E2 = dot(e, e);
      const double t = E2 > 0 ? std::clamp(dot(p - a, e) / E2, 0.0, 1.0) : 0.0;
      on = dist(a + e * t, p) <= tol;
    }
    if (on) out.insert(f.marker);
  }
  return out;
}

/// The loop with a corner wherever an edge of it that runs along a model surface crosses an
/// edge between two of that surface's facets (within tol; the corner exactly on that edge).
/// The surface's facets, each planar on its own in rounded coordinates, meet there at a
/// bend of rounding; a straight border across them would be a chord that leaves the solid by
/// the bend (a sliver of cut outside the model).
/// The model edges between two facets of one planar surface, with that surface (on a curved
/// one the chord is the facets' own approximation, and a corner at each of their edges would
/// cost exact constructions by the thousand).
std::map<Seg, int> edges_inside_planar_surfaces(const BRep& brep, const std::vector<Facet>& model) {
  std::map<Seg, std::set<int>> markers;  // model edge -> the markers of its facets
  for (const Facet& f : model)
    for (size_t k = 0; k < f.loop.size(); ++k) markers[seg(f.loop[k], f.loop[(k + 1) % f.loop.size()])].insert(f.marker);
  std::map<Seg, int> out;
  for (const auto& [e, m] : markers) {
    const int s = *m.begin();
    if (m.size() == 1 && s >= 0 && s < static_cast<int>(brep.surfaces.size()) && brep.surfaces[s].planar) out[e] = s;
  }
  return out;
}

std::vector<Index> along_model_edges(const std::vector<Index>& loop, Points& corners,
                                     const std::map<Seg, int>& inner_edges, const std::vector<Facet>& model,
                                     const Points& pts, double tol, const std::optional<K::Plane_3>& own) {
  std::vector<std::set<int>> near(loop.size());
  for (size_t i = 0; i < loop.size(); ++i) near[i] = surfaces_near(corners.approx[loop[i]], model, pts, tol);
  std::vector<Index> out;
  for (size_t i = 0; i < loop.size(); ++i) {
    const size_t j = (i + 1) % loop.size();
    const Index ia = loop[i], ib = loop[j];
    out.push_back(ia);
    std::set<int> along;  // the surfaces both ends are on
    std::set_intersection(near[i].begin(), near[i].end(), near[j].begin(), near[j].end(),
                          std::inserter(along, along.begin()));
    if (along.empty()) continue;
    const Vec3 a = corners.approx[ia], b = corners.approx[ib];
    const Vec3 d = b - a;
    const double L2 = dot(d, d);
    if (L2 <= tol * tol) continue;
    CGAL::Bbox_3 eb = corners.p[ia].bbox() + corners.p[ib].bbox();
    eb = CGAL::Bbox_3(eb.xmin() - tol, eb.ymin() - tol, eb.zmin() - tol, eb.xmax() + tol, eb.ymax() + tol, eb.zmax() + tol);
    std::vector<std::pair<double, P3>> found;  // parameter along a-b, the point
    for (const auto& [e, surface] : inner_edges) {
      if (!along.count(surface)) continue;
      const auto [u, v] = e;
      if (!CGAL::do_overlap(pts.p[u].bbox() + pts.p[v].bbox(), eb)) continue;
      const Vec3 pu = pts.approx[u], ev = pts.approx[v] - pu;
      const double E2 = dot(ev, ev);
      if (E2 <= tol * tol) continue;
      // The closest points of the lines a + s d and pu + t ev.
      const Vec3 w = a - pu;
      const double B = dot(d, ev), den = L2 * E2 - B * B;
      if (den <= 1e-12 * L2 * E2) continue;  // parallel: along the edge, not across it
      const double sd = (B * dot(ev, w) - E2 * dot(d, w)) / den, te = (L2 * dot(ev, w) - B * dot(d, w)) / den;
      if (sd <= 0 || sd >= 1 || te <= 0 || te >= 1) continue;
      const Vec3 x = a + d * sd;
      if (norm(x - (pu + ev * te)) > tol || norm(x - a) <= tol || norm(x - b) <= tol) continue;
      if (norm(x - pu) <= tol || norm(x - pts.approx[v]) <= tol) continue;  // at the edge's end: its vertex is not crossed
      const K::Line_3 edge(pts.p[u], pts.p[v]);
      P3 q = edge.projection(exact(x));
      if (own)  // and on the polygon's own plane, where the edge crosses it
        if (auto r = CGAL::intersection(edge, *own))
          if (const P3* z = boost::get<P3>(&*r)) q = *z;
      found.push_back({sd, q});
    }
    std::sort(found.begin(), found.end(), [](const auto& l, const auto& r) { return l.first < r.first; });
    for (const auto& [t, q] : found) {
      const Vec3 x = to_vec(q);
      if (dist(x, corners.approx[out.back()]) <= tol || dist(x, b) <= tol) continue;  // several edges through one point
      const Index id = corners.add(q);
      if (id != out.back() && id != ib) out.push_back(id);
    }
  }
  return out;
}

// ---- where two cut polygons cross ------------------------------------------------------
//
// A cut polygon through model vertices of a model given in rounded coordinates (any rotated
// model) is exactly planar only by chance; add_polygon then splits it into planar triangles.
// Two such polygons that cross would meet along a zigzag of nearly coincident exact points
// (each pair of triangles on its own line), which rounding to doubles merges. So their
// crossing is computed once, in doubles: the segment of the line of their fitted planes that
// lies in both; its ends are snapped as the corners are, it is split where it meets other
// crossings, and it is put into both polygons (a point on a polygon's edge into its loop),
// which are then triangulated along it and meet exactly there.

struct Fitted {
  Vec3 n, c;  // unit normal (Newell), centroid of the corners
  int drop = 2;
};

Fitted fitted(const Points& pts, const std::vector<Index>& loop) {
  Fitted F;
  for (size_t i = 0; i < loop.size(); ++i) {
    const Vec3& a = pts.approx[loop[i]];
    const Vec3& b = pts.approx[loop[(i + 1) % loop.size()]];
    F.n += Vec3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
    F.c += a;
  }
  F.n = normalized(F.n);
  F.c = F.c / static_cast<double>(loop.size());
  const double ax = std::abs(F.n.x), ay = std::abs(F.n.y), az = std::abs(F.n.z);
  F.drop = ax >= ay && ax >= az ? 0 : (ay >= az ? 1 : 2);
  return F;
}

std::array<double, 2> flat(const Vec3& v, int drop) {
  return drop == 0 ? std::array<double, 2>{v.y, v.z} : drop == 1 ? std::array<double, 2>{v.z, v.x}
                                                                  : std::array<double, 2>{v.x, v.y};
}

/// Even-odd test in the polygon's projection.
bool inside_flat(const Points& pts, const std::vector<Index>& loop, int drop, const Vec3& q) {
  const auto Q = flat(q, drop);
  bool in = false;
  for (size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
    const auto A = flat(pts.approx[loop[i]], drop), B = flat(pts.approx[loop[j]], drop);
    if ((A[1] > Q[1]) != (B[1] > Q[1]) && Q[0] < (B[0] - A[0]) * (Q[1] - A[1]) / (B[1] - A[1]) + A[0]) in = !in;
  }
  return in;
}

/// The parameter intervals of the line o + t d (d a unit vector in F's plane) inside the polygon.
std::vector<std::pair<double, double>> on_line(const Points& pts, const std::vector<Index>& loop, const Fitted& F,
                                               const Vec3& o, const Vec3& d, double tol) {
  const Vec3 across = cross(d, F.n);
  std::vector<double> ts;
  std::vector<std::pair<double, double>> along;  // edges on the line (a cut ending on another)
  for (size_t i = 0; i < loop.size(); ++i) {
    const Vec3& u = pts.approx[loop[i]];
    const Vec3& v = pts.approx[loop[(i + 1) % loop.size()]];
    const double su = dot(across, u - o), sv = dot(across, v - o);
    if (std::abs(su) <= tol) ts.push_back(dot(u - o, d));
    if ((su > tol && sv < -tol) || (su < -tol && sv > tol)) ts.push_back(dot(u + (v - u) * (su / (su - sv)) - o, d));
    if (std::abs(su) <= tol && std::abs(sv) <= tol)
      along.emplace_back(std::min(dot(u - o, d), dot(v - o, d)), std::max(dot(u - o, d), dot(v - o, d)));
  }
  std::sort(ts.begin(), ts.end());
  std::vector<std::pair<double, double>> in = along;
  for (size_t i = 0; i + 1 < ts.size(); ++i)
    if (ts[i + 1] - ts[i] > tol && inside_flat(pts, loop, F.drop, o + d * (0.5 * (ts[i] + ts[i + 1]))))
      in.emplace_back(ts[i], ts[i + 1]);
  std::sort(in.begin(), in.end());
  std::vector<std::pair<double, double>> out;
  for (auto [a, b] : in) {
    if (b - a <= tol) continue;
    if (!out.empty() && a - out.back().second <= tol) out.back().second = std::max(out.back().second, b);
    else out.emplace_back(a, b);
  }
  return out;
}

struct CutLoop {
  std::vector<Index> loop;
  int marker = 0;
  std::string name;
  Inside inside;
};

/// Puts into the cut polygons the segments where those that are not exactly planar cross
/// the others (see above).
void add_crossings(std::vector<CutLoop>& cuts, Points& pts, const std::vector<Facet>& model, double tol, double near) {
  struct Crossing {
    Index a, b;
    size_t p, q;  // the two polygons
  };
  std::vector<Crossing> xs;
  std::vector<char> planar(cuts.size());
  std::vector<K::Plane_3> plane(cuts.size());
  std::vector<Fitted> F(cuts.size());
  for (size_t i = 0; i < cuts.size(); ++i) {
    planar[i] = cuts[i].loop.size() >= 3 && exact_plane(pts, cuts[i].loop, {}, plane[i]);
    if (cuts[i].loop.size() >= 3) F[i] = fitted(pts, cuts[i].loop);
  }
  // A point of a crossing stays on the plane of each planar polygon it lies in, so that
  // polygon stays planar.
  auto planes_of = [&](std::initializer_list<size_t> polys) {
    std::vector<K::Plane_3> out;
    for (size_t c : polys)
      if (planar[c]) out.push_back(plane[c]);
    return out;
  };
  // A crossing that ends on a polygon's edge ends exactly on it (off it by rounding, the
  // edge split there would bend, and a corner of another cut on it would be a sliver's tip).
  auto edges_of = [&](std::initializer_list<size_t> polys) {
    std::vector<Seg> out;
    for (size_t c : polys)
      for (size_t k = 0; k < cuts[c].loop.size(); ++k) out.push_back(seg(cuts[c].loop[k], cuts[c].loop[(k + 1) % cuts[c].loop.size()]));
    return out;
  };
  for (size_t i = 0; i < cuts.size(); ++i)
    for (size_t j = i + 1; j < cuts.size(); ++j) {
      if (cuts[i].marker == cuts[j].marker || (planar[i] && planar[j])) continue;
      if (cuts[i].loop.size() < 3 || cuts[j].loop.size() < 3) continue;
      Vec3 d = cross(F[i].n, F[j].n);
      if (norm(d) < 1e-6) continue;  // parallel (coplanar overlaps are caught by validate_plc)
      const double hi = dot(F[i].n, F[i].c), hj = dot(F[j].n, F[j].c);
      const Vec3 o = (cross(F[j].n, d) * hi + cross(d, F[i].n) * hj) / dot(d, d);
      d = normalized(d);
      const std::vector<K::Plane_3> planes = planes_of({i, j});
      const std::vector<Seg> edges = edges_of({i, j});
      for (auto [a0, a1] : on_line(pts, cuts[i].loop, F[i], o, d, tol))
        for (auto [b0, b1] : on_line(pts, cuts[j].loop, F[j], o, d, tol)) {
          const double t0 = std::max(a0, b0), t1 = std::min(a1, b1);
          if (t1 - t0 <= tol) continue;
          const Index a = pts.add(snap(o + d * t0, pts, model, tol, planes, edges, near));
          const Index b = pts.add(snap(o + d * t1, pts, model, tol, planes, edges, near));
          if (a != b) xs.push_back({a, b, i, j});
        }
    }
  if (xs.empty()) return;
  // Split the crossings where they meet (three cuts through a line or a point).
  std::vector<std::vector<Index>> on(xs.size());
  for (size_t i = 0; i < xs.size(); ++i)
    for (size_t j = i + 1; j < xs.size(); ++j) {
      const Vec3 &p = pts.approx[xs[i].a], u = pts.approx[xs[i].b] - p;
      const Vec3 &q = pts.approx[xs[j].a], v = pts.approx[xs[j].b] - q;
      // Closest points of the two segments (clamped).
      const double uu = dot(u, u), vv = dot(v, v), uv = dot(u, v), w0u = dot(p - q, u), w0v = dot(p - q, v);
      if (uu == 0 || vv == 0) continue;  // ends that coincide in doubles: validate_plc reports them
      const double den = uu * vv - uv * uv;
      double s = den > 1e-300 ? std::clamp((uv * w0v - vv * w0u) / den, 0.0, 1.0) : 0.0;
      double t = std::clamp((w0v + s * uv) / vv, 0.0, 1.0);
      s = std::clamp((t * uv - w0u) / uu, 0.0, 1.0);
      const Vec3 x = p + u * s, y = q + v * t;
      if (norm(x - y) > tol) continue;
      const Index m = pts.add(snap((x + y) * 0.5, pts, model, tol, planes_of({xs[i].p, xs[i].q, xs[j].p, xs[j].q}),
                                   edges_of({xs[i].p, xs[i].q, xs[j].p, xs[j].q}), near));
      on[i].push_back(m);
      on[j].push_back(m);
    }
  for (size_t i = 0; i < xs.size(); ++i) {
    std::vector<Index> along = on[i];
    along.push_back(xs[i].a);
    along.push_back(xs[i].b);
    const Vec3 o = pts.approx[xs[i].a], d = pts.approx[xs[i].b] - o;
    std::sort(along.begin(), along.end(), [&](Index x, Index y) { return dot(pts.approx[x] - o, d) < dot(pts.approx[y] - o, d); });
    along.erase(std::unique(along.begin(), along.end()), along.end());
    for (size_t k = 0; k + 1 < along.size(); ++k)
      for (size_t c : {xs[i].p, xs[i].q}) cuts[c].inside.segments.push_back(seg(along[k], along[k + 1]));
  }
  // Each polygon: the points on its edges into its loop, the others inside it.
  for (CutLoop& c : cuts) {
    if (c.inside.segments.empty()) continue;
    std::sort(c.inside.segments.begin(), c.inside.segments.end());
    c.inside.segments.erase(std::unique(c.inside.segments.begin(), c.inside.segments.end()), c.inside.segments.end());
    std::set<Index> corners(c.loop.begin(), c.loop.end()), added;
    std::vector<std::vector<std::pair<double, Index>>> on_edge(c.loop.size());
    for (const Seg& g : c.inside.segments)
      for (Index v : {g.first, g.second}) {
        if (corners.count(v) || !added.insert(v).second) continue;
        bool edge = false;
        for (size_t k = 0; k < c.loop.size() && !edge; ++k) {
          const Vec3& a = pts.approx[c.loop[k]];
          const Vec3 e = pts.approx[c.loop[(k + 1) % c.loop.size()]] - a;
          if (dot(e, e) == 0) continue;
          const double t = dot(pts.approx[v] - a, e) / dot(e, e);
          if (t > 0 && t < 1 && norm(a + e * t - pts.approx[v]) <= tol) on_edge[k].emplace_back(t, v), edge = true;
        }
        if (!edge) c.inside.points.push_back(v);
      }
    std::vector<Index> loop;
    for (size_t k = 0; k < c.loop.size(); ++k) {
      loop.push_back(c.loop[k]);
      std::sort(on_edge[k].begin(), on_edge[k].end());
      for (auto& [t, v] : on_edge[k]) loop.push_back(v);
    }
    c.loop = std::move(loop);
  }
}

// ---- pairwise facet intersections -------------------------------------------------------

bool boxes_meet(const CGAL::Bbox_3& a, const CGAL::Bbox_3& b) {
  return a.xmin() <= b.xmax() && b.xmin() <= a.xmax() && a.ymin() <= b.ymax() &&
         b.ymin() <= a.ymax() && a.zmin() <= b.zmax() && b.zmin() <= a.zmax();
}

/// Exact intersection of two closed planar polygons on non-parallel planes: segments and
/// isolated points along the planes' common line.
void intersect_facets(const Facet& A, const Facet& B, Points& pts, std::set<Seg>& segments,
                      std::vector<Index>& points) {
  if (!boxes_meet(A.box, B.box)) return;
  auto L = CGAL::intersection(A.plane, B.plane);
  if (!L) return;
  const K::Line_3* line = boost::get<K::Line_3>(&*L);
  if (!line) return;  // coplanar: overlaps are caught by validate_plc
  std::vector<P3> cand;
  auto crossings = [&](const Facet& F, const K::Plane_3& other) {
    for (size_t i = 0; i < F.loop.size(); ++i) {
      const P3& a = pts.p[F.loop[i]];
      const P3& b = pts.p[F.loop[(i + 1) % F.loop.size()]];
      CGAL::Oriented_side sa = other.oriented_side(a), sb = other.oriented_side(b);
      if (sa == CGAL::ON_ORIENTED_BOUNDARY) cand.push_back(a);
      if (sa != CGAL::ON_ORIENTED_BOUNDARY && sb != CGAL::ON_ORIENTED_BOUNDARY && sa != sb) {
        auto x = CGAL::intersection(K::Segment_3(a, b), other);
        if (x)
          if (const P3* p = boost::get<P3>(&*x)) cand.push_back(*p);
      }
    }
  };
  crossings(A, B.plane);
  crossings(B, A.plane);
  if (cand.empty()) return;
  // Ordered along the line by the coordinate on which its direction is largest (exact, and
  // on the input points' own coordinates: a parameter (p - o) d would be a construction
  // whose equality at a shared corner GMP must evaluate in full).
  const K::Vector_3 d = line->to_vector();
  const double dx = std::abs(CGAL::to_double(d.x())), dy = std::abs(CGAL::to_double(d.y())),
               dz = std::abs(CGAL::to_double(d.z()));
  const int axis = dx >= dy && dx >= dz ? 0 : dy >= dz ? 1 : 2;
  std::vector<std::pair<FT, P3>> along;
  for (const P3& p : cand) along.emplace_back(p[axis], p);
  std::sort(along.begin(), along.end(), [](auto& x, auto& y) { return x.first < y.first; });
  along.erase(std::unique(along.begin(), along.end(),
                          [](auto& x, auto& y) { return x.first == y.first; }),
              along.end());
  std::vector<char> in_both(along.size());
  for (size_t i = 0; i < along.size(); ++i)
    in_both[i] = in_closed(A, along[i].second) && in_closed(B, along[i].second);
  for (size_t i = 0; i < along.size(); ++i) {
    if (!in_both[i]) continue;
    Index pi = pts.add(along[i].second);
    points.push_back(pi);
    if (i + 1 < along.size() && in_both[i + 1]) {
      P3 m = CGAL::midpoint(along[i].second, along[i + 1].second);
      if (in_closed(A, m) && in_closed(B, m)) segments.insert(seg(pi, pts.add(along[i + 1].second)));
    }
  }
}

// ---- splitting all segments where they meet ---------------------------------------------

/// Distance between segments pq and rs in doubles (closest points of two segments, clamped
/// to both): a filter before the exact test, since segments of one cut polygon are coplanar
/// and every exact test on them falls through the interval filter to GMP.
double segment_distance(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s) {
  const Vec3 d1 = q - p, d2 = s - r, w = p - r;
  const double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, w);
  double t1 = 0, t2 = 0;
  if (a <= 0 && e <= 0) return norm(w);
  if (a <= 0) {
    t2 = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = dot(d1, w);
    if (e <= 0) {
      t1 = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = dot(d1, d2), den = a * e - b * b;
      t1 = den > 0 ? std::clamp((b * f - c * e) / den, 0.0, 1.0) : 0.0;
      t2 = (b * t1 + f) / e;
      if (t2 < 0) t2 = 0, t1 = std::clamp(-c / a, 0.0, 1.0);
      else if (t2 > 1) t2 = 1, t1 = std::clamp((b - c) / a, 0.0, 1.0);
    }
  }
  return norm(w + d1 * t1 - d2 * t2);
}

std::vector<Seg> split_segments(const std::set<Seg>& input, Points& pts) {
  std::vector<Seg> segs(input.begin(), input.end());
  std::vector<std::vector<Index>> splits(segs.size());
  std::vector<CGAL::Bbox_3> box(segs.size());
  for (size_t i = 0; i < segs.size(); ++i)
    box[i] = pts.p[segs[i].first].bbox() + pts.p[segs[i].second].bbox();
  // Apart by more than rounding could make (1e-9 of the extent; doubles err by ~1e-16 of it):
  // then the exact segments do not meet either.
  const double apart = 1e-9 * bbox_diagonal(pts.approx);
  for (size_t i = 0; i < segs.size(); ++i)
    for (size_t j = i + 1; j < segs.size(); ++j) {
      auto [a, b] = segs[i];
      auto [c, d] = segs[j];
      if (a == c || a == d || b == c || b == d) continue;  // meet at the shared end (or overlap: below)
      if (!boxes_meet(box[i], box[j])) continue;
      if (segment_distance(pts.approx[a], pts.approx[b], pts.approx[c], pts.approx[d]) > apart) continue;
      K::Segment_3 s(pts.p[a], pts.p[b]), t(pts.p[c], pts.p[d]);
      if (!CGAL::do_intersect(s, t)) continue;
      auto x = CGAL::intersection(s, t);
      if (!x) continue;
      if (const P3* p = boost::get<P3>(&*x)) {
        Index q = pts.add(*p);
        splits[i].push_back(q);
        splits[j].push_back(q);
      }  // collinear overlaps: their ends are points, split below
    }
  for (size_t i = 0; i < segs.size(); ++i) {
    K::Segment_3 s(pts.p[segs[i].first], pts.p[segs[i].second]);
    for (size_t q = 0; q < pts.p.size(); ++q) {
      Index qi = static_cast<Index>(q);
      if (qi == segs[i].first || qi == segs[i].second) continue;
      if (!boxes_meet(box[i], pts.p[q].bbox())) continue;
      const Vec3& x = pts.approx[q];
      if (segment_distance(pts.approx[segs[i].first], pts.approx[segs[i].second], x, x) > apart) continue;
      if (s.has_on(pts.p[q])) splits[i].push_back(qi);
    }
  }
  std::set<Seg> out;
  for (size_t i = 0; i < segs.size(); ++i) {
    const P3& o = pts.p[segs[i].first];
    K::Vector_3 d = pts.p[segs[i].second] - o;
    std::vector<Index> on = splits[i];
    on.push_back(segs[i].first);
    on.push_back(segs[i].second);
    std::sort(on.begin(), on.end());
    on.erase(std::unique(on.begin(), on.end()), on.end());
    std::sort(on.begin(), on.end(), [&](Index x, Index y) { return (pts.p[x] - o) * d < (pts.p[y] - o) * d; });
    for (size_t k = 0; k + 1 < on.size(); ++k) out.insert(seg(on[k], on[k + 1]));
  }
  return {out.begin(), out.end()};
}

/// The snapping tolerance: `snap_tolerance` if positive, else 1e-9 of the model's bbox
/// diagonal, widened to 4 times how far a surface read as planar within the reader's
/// tolerance (e.g. an STL in float32) lies off its plane: cut corners computed on that plane
/// are snapped within it.
double plc_tolerance(const BRep& model, double snap_tolerance) {
  if (snap_tolerance > 0) return snap_tolerance;
  double tol = 1e-9 * bbox_diagonal(model.points);
  double flat = 0;
  for (const BRep::Surface& S : model.surfaces) {
    if (!S.planar) continue;
    for (Index pi : S.polygons)
      if (pi >= 0 && pi < static_cast<Index>(model.polygons.size()))
        for (Index v : model.polygons[pi])
          if (v >= 0 && v < static_cast<Index>(model.points.size()))
            flat = std::max(flat, std::abs(dot(S.normal, model.points[v]) - S.offset));
  }
  return std::max(tol, 4 * flat);
}

void check_model_polygons(const BRep& model, const std::string& src) {
  for (size_t i = 0; i < model.polygons.size(); ++i) {
    for (Index v : model.polygons[i])
      if (v < 0 || v >= static_cast<Index>(model.points.size()))
        throw Error(src + ": polygon " + std::to_string(i) + " refers to a missing point");
    int marker = i < model.polygon_surface.size() ? model.polygon_surface[i] : 0;
    if (marker < 0 || marker >= kCutLabelBase)
      throw Error(src + ": polygon " + std::to_string(i) + " has no valid surface id");
  }
}

/// One facet per planar surface (outline.hpp). The surfaces must partition the polygons as
/// polygon_surface says; a BRep edited by hand may not, and then its polygons are used as
/// they are.
std::vector<SurfaceFacet> model_surface_facets(const BRep& model) {
  bool partition = !model.surfaces.empty() && model.polygon_surface.size() == model.polygons.size();
  size_t listed = 0;
  for (size_t sid = 0; sid < model.surfaces.size() && partition; ++sid)
    for (Index pi : model.surfaces[sid].polygons) {
      ++listed;
      if (pi < 0 || pi >= static_cast<Index>(model.polygons.size()) ||
          model.polygon_surface[pi] != static_cast<int>(sid))
        partition = false;
    }
  partition = partition && listed == model.polygons.size();
  std::vector<SurfaceFacet> surface = partition ? surface_facets(model) : std::vector<SurfaceFacet>{};
  if (surface.empty())
    for (size_t i = 0; i < model.polygons.size(); ++i)
      surface.push_back({model.polygons[i], i < model.polygon_surface.size() ? model.polygon_surface[i] : 0});
  return surface;
}

/// The model's facets; only the points they use enter the PLC (a point inside a merged
/// surface would otherwise be inserted into its facet), on their surfaces' exact planes
/// (model/exact_planar.hpp), so that each surface's facet is exactly planar and the cut
/// corners snap onto it consistently. Adds the points used to `input_points`.
std::vector<Facet> add_model_facets(const BRep& model, const std::string& src, Points& pts, std::set<Index>& input_points) {
  const std::vector<SurfaceFacet> surface = model_surface_facets(model);
  const ExactPlanarModel planar = exact_planar(model);
  std::vector<Index> model_ids(model.points.size(), kNone);
  for (const SurfaceFacet& f : surface)
    for (Index v : f.loop)
      if (model_ids[v] == kNone) model_ids[v] = pts.add(planar.points[v]);
  std::vector<Facet> facets;
  for (const SurfaceFacet& sf : surface) {
    std::vector<Index> loop;
    for (Index v : sf.loop) loop.push_back(model_ids[v]);
    add_polygon(facets, pts, loop, sf.surface, src + ": surface " + std::to_string(sf.surface));
  }
  for (Index v : model_ids)
    if (v != kNone) input_points.insert(v);
  return facets;
}

/// The cut polygons' loops, their corners snapped onto the model's facets and onto the
/// imprinted axial planes (a CAD part's, BRep::axial_planes), exactly, as exact_planar has
/// the model's points on them: a cut corner within tol of one is put on it too (a ruled
/// extension's end on a face, whose ruling runs in the plane: off it by an ulp, it would
/// cross the plane's cut in a sliver). Adds the corners to `input_points`.
std::vector<CutLoop> cut_loops(const BRep& model, const std::vector<CutPolygon>& cuts, const std::string& src,
                               const std::vector<Facet>& model_facets, double tol, Points& pts,
                               std::set<Index>& input_points) {
  std::vector<std::pair<K::Plane_3, std::array<double, 4>>> axial;
  for (const BRep::AxialPlane& a : model.axial_planes) {
    const K::Plane_3 pl(exact(a.through[0]), exact(a.through[1]), exact(a.through[2]));
    if (!pl.is_degenerate()) axial.push_back({pl, {a.normal.x, a.normal.y, a.normal.z, dot(a.normal, a.through[0])}});
  }
  const std::map<Seg, int> inner_edges = edges_inside_planar_surfaces(model, model_facets);
  std::vector<CutLoop> loops;
  std::vector<Seg> cut_edges;  // the loops' so far, for the next cuts' corners
  // A point is put into a loop's edge within rounding only, not within the tolerance widened
  // for a float32 STL (plc_tolerance): there, model vertices off a section's edge by the
  // file's noise are not on it, and going through them would fold the polygon.
  const double near = std::min(tol, 1e-9 * bbox_diagonal(model.points));
  for (const CutPolygon& c : cuts) {
    if (c.id < 0) throw Error(src + ": cut with negative id " + std::to_string(c.id));
    if (c.faces_of >= 0) {  // on another cut's faces: that cut's triangles carry it
      if (std::none_of(cuts.begin(), cuts.end(), [&](const CutPolygon& o) { return o.id == c.faces_of && o.faces_of < 0; }))
        throw Error(src + ": cut " + std::to_string(c.id) + " lies on the faces of cut " + std::to_string(c.faces_of) +
                    ", which has none");
      continue;
    }
    CutLoop cl;
    cl.marker = cut_label(c.id);
    cl.name = src + ": cut " + std::to_string(c.id);
    for (const Vec3& p : c.points)
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw Error(cl.name + " has a non-finite corner");
    // The plane of the corners that are PLC points already (model vertices, earlier cuts'
    // corners), when three are not on one line and every corner is within tol of it: the other
    // corners (on model edges and faces) are snapped onto it too, so that the polygon stays
    // exactly planar (a tilted section's corners, each rounded on its own, would make it a
    // zigzag of triangles across the model).
    std::optional<K::Plane_3> own;
    {
      std::vector<P3> at_model;
      for (const Vec3& p : c.points)
        for (size_t i = 0; i < pts.approx.size(); ++i)
          if (dist(pts.approx[i], p) <= tol) {
            at_model.push_back(pts.p[i]);
            break;
          }
      for (size_t i = 2; i < at_model.size() && !own; ++i)
        if (!CGAL::collinear(at_model[0], at_model[1], at_model[i])) own = K::Plane_3(at_model[0], at_model[1], at_model[i]);
      if (own) {
        const K::Vector_3 n = own->orthogonal_vector();
        const double nn = std::sqrt(CGAL::to_double(n.squared_length()));
        const Vec3 nu{CGAL::to_double(n.x()) / nn, CGAL::to_double(n.y()) / nn, CGAL::to_double(n.z()) / nn};
        const Vec3 o = to_vec(at_model[0]);
        for (const Vec3& p : c.points)
          if (std::abs(dot(p - o, nu)) > tol) own.reset();
      }
    }
    Points corners;  // the snapped corners, numbered on their own until the loop is cleaned
    std::vector<Index> loop;
    for (const Vec3& p : c.points) {
      std::vector<K::Plane_3> on;
      if (own) on.push_back(*own);
      for (const auto& [pl, n] : axial)
        if (std::abs(n[0] * p.x + n[1] * p.y + n[2] * p.z - n[3]) <= tol) on.push_back(pl);
      loop.push_back(corners.add(snap(p, pts, model_facets, tol, on, cut_edges, near)));
    }
    // A thin polygon (a section between two planes a few degrees apart) may turn back on
    // itself or touch itself once its corners are snapped onto the model: one loop per simple
    // part, without the spikes (a loop left with no part is reported by add_polygon).
    loop = through_nearby_points(dedup_loop(std::move(loop)), corners, pts, near);
    loop = without_spikes(std::move(loop), corners, tol);
    loop = along_model_edges(loop, corners, inner_edges, model_facets, pts, tol, own);
    std::vector<std::vector<Index>> parts = simple_parts(loop);
    if (parts.empty()) parts.push_back(std::move(loop));
    for (const std::vector<Index>& part : parts) {
      CutLoop pl = cl;
      for (Index v : part) {
        const Index id = pts.add(corners.p[v]);
        pl.loop.push_back(id);
        input_points.insert(id);
      }
      for (size_t k = 0; k < pl.loop.size(); ++k) cut_edges.push_back(seg(pl.loop[k], pl.loop[(k + 1) % pl.loop.size()]));
      loops.push_back(std::move(pl));
    }
  }
  // The crossings' ends snapped onto the polygons' edges; where that folds a polygon (a
  // sliver triangle of a ruled strip, whose edges an ulp moves across each other), as before.
  {
    std::vector<CutLoop> snapped = loops;
    Points with = pts;
    add_crossings(snapped, with, model_facets, tol, near);
    if (std::all_of(snapped.begin(), snapped.end(), [&](const CutLoop& c) { return simple_in_projection(c.loop, with); })) {
      loops = std::move(snapped);
      pts = std::move(with);
    } else {
      add_crossings(loops, pts, model_facets, tol, 0);
    }
  }
  return loops;
}

/// A facet's plane in doubles, when its loop is far from degenerate: Newell's normal (unit)
/// and offset, with `sound` false for a sliver (area below 1e-6 of its perimeter squared),
/// whose normal rounding could tilt.
struct ApproxPlane {
  Vec3 n{0, 0, 0};
  double d = 0;
  bool sound = false;
};

ApproxPlane approx_plane(const Facet& f, const Points& pts) {
  ApproxPlane a;
  Vec3 c{0, 0, 0};
  double perimeter = 0;
  for (size_t k = 0; k < f.loop.size(); ++k) {
    c += pts.approx[f.loop[k]];
    perimeter += norm(pts.approx[f.loop[(k + 1) % f.loop.size()]] - pts.approx[f.loop[k]]);
  }
  a.n = newell_normal(f.loop, pts);
  const double twice_area = norm(a.n);
  if (!(twice_area > 2e-6 * perimeter * perimeter)) return a;
  a.n = a.n / twice_area;
  a.d = dot(a.n, c / static_cast<double>(f.loop.size()));
  a.sound = true;
  return a;
}

/// Whether facet F lies strictly on one side of plane P by more than `apart` (doubles; the
/// exact test would find no crossing).
bool clearly_one_side(const Facet& F, const ApproxPlane& P, const Points& pts, double apart) {
  if (!P.sound) return false;
  int side = 0;
  for (Index q : F.loop) {
    const double h = dot(P.n, pts.approx[q]) - P.d;
    const int s = h > apart ? 1 : h < -apart ? -1 : 0;
    if (s == 0 || (side != 0 && s != side)) return false;
    side = s;
  }
  return true;
}

/// Facet borders and the pairwise intersections of facets (a cut's with any other: the
/// model's facets are closed already), split wherever they meet. Two facets of one cut (the
/// triangles of a ruled strip, of a non-planar polygon's triangulation, or a polygon's
/// simple parts) meet along their shared borders only: they are not intersected (a ruled
/// extension has thousands of neighbouring triangles, whose shared corners the exact
/// comparisons along their common lines evaluate in full: trimesh's angle block spent
/// minutes there). Should two of them cross, validate_plc says so.
std::vector<Seg> facet_segments(const std::vector<Facet>& facets, Points& pts) {
  std::set<Seg> segments;
  std::vector<Index> loose;
  std::vector<std::vector<Index>> corners(facets.size());  // each facet's, sorted
  for (size_t i = 0; i < facets.size(); ++i) {
    const Facet& f = facets[i];
    for (size_t k = 0; k < f.loop.size(); ++k) segments.insert(seg(f.loop[k], f.loop[(k + 1) % f.loop.size()]));
    corners[i] = f.loop;
    std::sort(corners[i].begin(), corners[i].end());
  }
  // A filter in doubles before the exact plane crossings (whose predicates on points snapped
  // onto planes fall through to GMP): a pair where one facet is clearly on one side of the
  // other's plane does not cross.
  const double apart = 1e-9 * bbox_diagonal(pts.approx);
  std::vector<ApproxPlane> planes;
  for (const Facet& f : facets) planes.push_back(approx_plane(f, pts));
  for (size_t i = 0; i < facets.size(); ++i)
    for (size_t j = i + 1; j < facets.size(); ++j) {
      if (!is_cut_label(facets[i].marker) && !is_cut_label(facets[j].marker)) continue;
      if (facets[i].marker == facets[j].marker) continue;
      if (!boxes_meet(facets[i].box, facets[j].box)) continue;
      // A triangle sharing an edge with another facet meets it within that edge (the line
      // of their planes' crossing holds the edge, and the triangle meets the line there
      // only), a border segment already: a ruled strip's triangles along the model's facets
      // at its curve. The exact crossing of such a pair is all degenerate cases.
      if (facets[i].loop.size() == 3 || facets[j].loop.size() == 3) {
        std::vector<Index> shared;
        std::set_intersection(corners[i].begin(), corners[i].end(), corners[j].begin(), corners[j].end(),
                              std::back_inserter(shared));
        if (shared.size() >= 2) continue;
      }
      if (clearly_one_side(facets[i], planes[j], pts, apart) || clearly_one_side(facets[j], planes[i], pts, apart))
        continue;
      intersect_facets(facets[i], facets[j], pts, segments, loose);
    }
  return split_segments(segments, pts);
}

/// Triangulates each facet with every point and segment lying in it (a constrained Delaunay
/// triangulation in its plane); the PLC's points are those the triangles use.
Plc triangulate_facets(const std::vector<Facet>& facets, const std::vector<Seg>& subs, const Points& pts,
                       const std::set<Index>& input_points) {
  Plc plc;
  std::vector<Index> used(pts.p.size(), kNone);
  auto out_id = [&](Index v) {
    if (used[v] == kNone) {
      used[v] = static_cast<Index>(plc.points.size());
      plc.points.push_back(pts.approx[v]);
      if (!input_points.count(v)) ++plc.intersection_points;
    }
    return used[v];
  };
  for (const Facet& f : facets) {
    std::vector<char> inside(pts.p.size(), 0);
    Cdt cdt;
    std::map<Index, Cdt::Vertex_handle> vh;
    for (size_t q = 0; q < pts.p.size(); ++q) {
      if (!boxes_meet(f.box, pts.p[q].bbox())) continue;
      if (!f.plane.has_on(pts.p[q]) || !in_closed(f, pts.p[q])) continue;
      inside[q] = 1;
      auto h = cdt.insert(project(pts.p[q], f.drop));
      h->info() = static_cast<Index>(q);
      vh[static_cast<Index>(q)] = h;
    }
    try {
      for (const Seg& s : subs) {
        if (!inside[s.first] || !inside[s.second]) continue;
        if (!in_closed(f, CGAL::midpoint(pts.p[s.first], pts.p[s.second]))) continue;
        cdt.insert_constraint(vh[s.first], vh[s.second]);
      }
    } catch (const std::exception&) {
      throw Error(f.name + ": internal error: crossing constraints left after splitting");
    }
    for (auto fit = cdt.finite_faces_begin(); fit != cdt.finite_faces_end(); ++fit) {
      const P2 &a = fit->vertex(0)->point(), &b = fit->vertex(1)->point(), &c = fit->vertex(2)->point();
      if (!in_open_2d(f, CGAL::centroid(a, b, c))) continue;
      std::array<Index, 3> t{fit->vertex(0)->info(), fit->vertex(1)->info(), fit->vertex(2)->info()};
      if (!f.ccw) std::swap(t[1], t[2]);
      plc.triangles.push_back({out_id(t[0]), out_id(t[1]), out_id(t[2])});
      plc.markers.push_back(f.marker);
    }
  }
  return plc;
}

}  // namespace

// ---- flat triangles -----------------------------------------------------------------

void split_flat_triangles(Plc& plc) {
  using E = CGAL::Exact_predicates_inexact_constructions_kernel;
  auto P = [&](Index i) { return E::Point_3(plc.points[i].x, plc.points[i].y, plc.points[i].z); };
  for (size_t round = 0; round < plc.triangles.size(); ++round) {
    size_t flat = plc.triangles.size();
    int mid = -1;
    for (size_t t = 0; t < plc.triangles.size() && flat == plc.triangles.size(); ++t) {
      const auto& v = plc.triangles[t];
      if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2] || !CGAL::collinear(P(v[0]), P(v[1]), P(v[2]))) continue;
      for (int k = 0; k < 3; ++k)
        if (CGAL::collinear_are_strictly_ordered_along_line(P(v[(k + 1) % 3]), P(v[k]), P(v[(k + 2) % 3]))) {
          flat = t;
          mid = k;
        }
    }
    if (flat == plc.triangles.size()) return;
    const auto v = plc.triangles[flat];
    const Index m = v[mid], a = v[(mid + 1) % 3], b = v[(mid + 2) % 3];
    plc.triangles.erase(plc.triangles.begin() + static_cast<long>(flat));
    plc.markers.erase(plc.markers.begin() + static_cast<long>(flat));
    const size_t n = plc.triangles.size();
    for (size_t t = 0; t < n; ++t) {
      auto& w = plc.triangles[t];
      for (int k = 0; k < 3; ++k) {
        const Index x = w[k], y = w[(k + 1) % 3], z = w[(k + 2) % 3];
        if (!((x == a && y == b) || (x == b && y == a))) continue;
        w = {x, m, z};  // (x, y, z) becomes (x, m, z) and (m, y, z), in the same orientation
        plc.triangles.push_back({m, y, z});
        plc.markers.push_back(plc.markers[t]);
        break;
      }
    }
  }
}

// ---- the builder -----------------------------------------------------------------------

Plc build_plc(const BRep& model, const std::vector<CutPolygon>& cuts, double snap_tolerance) {
  const std::string src = model.source.empty() ? std::string("model") : model.source;
  if (model.points.empty() || model.polygons.empty()) throw Error(src + ": empty model");
  const double tol = plc_tolerance(model, snap_tolerance);
  check_model_polygons(model, src);
  // (1) the model's facets and the cuts' polygons.
  Points pts;
  std::set<Index> input_points;
  std::vector<Facet> facets = add_model_facets(model, src, pts, input_points);
  const std::vector<Facet> model_only(facets.begin(), facets.end());
  for (const CutLoop& c : cut_loops(model, cuts, src, model_only, tol, pts, input_points))
    add_polygon(facets, pts, c.loop, c.marker, c.name, c.inside);
  // (2) facet borders and pairwise intersections, (3) split where they meet, (4) each facet
  // triangulated with everything lying in it.
  const std::vector<Seg> subs = facet_segments(facets, pts);
  Plc plc = triangulate_facets(facets, subs, pts, input_points);
  split_flat_triangles(plc);
  // (5) TetGen must never see a bad PLC.
  std::vector<std::string> problems = validate_plc(plc, 1);
  if (!problems.empty()) throw Error(src + ": the PLC for TetGen is invalid: " + problems.front());
  return plc;
}

// ---- validation on the double coordinates (exact predicates) ----------------------------

namespace {

using E = CGAL::Exact_predicates_inexact_constructions_kernel;

/// validate_plc's problems, at most `max` of them, one line each.
struct Problems {
  size_t max = 0;
  std::vector<std::string> lines;
  void add(const std::string& s) {
    if (lines.size() < max) lines.push_back(s);
  }
  bool empty() const { return lines.empty(); }
  bool full() const { return lines.size() >= max; }
};

/// Two points with the same coordinates.
void check_coincident_points(const Plc& plc, Problems& out) {
  std::map<std::array<double, 3>, Index> seen;
  for (Index i = 0; i < static_cast<Index>(plc.points.size()); ++i) {
    auto [it, ok] = seen.emplace(std::array<double, 3>{plc.points[i].x, plc.points[i].y, plc.points[i].z}, i);
    if (!ok) {
      std::ostringstream s;
      s << "points " << it->second << " and " << i << " coincide, at (" << plc.points[i].x << ", " << plc.points[i].y
        << ", " << plc.points[i].z << ")";
      out.add(s.str());
    }
  }
}

/// Distinct points closer than 1e-9 of the box diagonal (the snapping tolerance): TetGen
/// merges them (its own tolerance is 1e-8) and leaves facets with a repeated corner, on which
/// 1.5.0 may crash. Sorted by x, each point is compared with those within d in x; the first
/// pair found is reported.
void check_close_points(const Plc& plc, Problems& out) {
  const double d = 1e-9 * bbox_diagonal(plc.points);
  std::vector<Index> order(plc.points.size());
  std::iota(order.begin(), order.end(), Index{0});
  std::sort(order.begin(), order.end(), [&](Index a, Index b) { return plc.points[a].x < plc.points[b].x; });
  for (size_t k = 0; k < order.size(); ++k)
    for (size_t j = k + 1; j < order.size() && plc.points[order[j]].x - plc.points[order[k]].x <= d; ++j)
      if (const double e = norm(plc.points[order[j]] - plc.points[order[k]]); e <= d) {
        std::ostringstream s;
        s << "points " << std::min(order[k], order[j]) << " and " << std::max(order[k], order[j]) << " are " << e
          << " apart, below 1e-9 of the box diagonal (TetGen would merge them), near (" << plc.points[order[k]].x
          << ", " << plc.points[order[k]].y << ", " << plc.points[order[k]].z << ")";
        out.add(s.str());
        return;
      }
}

/// Each triangle: its corners exist (false, at once, when one does not), are not on one line,
/// and no other triangle has the same three. Fills `tri` and `box` (per triangle).
bool check_triangles(const Plc& plc, const std::vector<E::Point_3>& p, std::vector<E::Triangle_3>& tri,
                     std::vector<CGAL::Bbox_3>& box, Problems& out) {
  const Index n = static_cast<Index>(plc.points.size());
  std::map<std::array<Index, 3>, size_t> sorted_tris;
  for (size_t t = 0; t < plc.triangles.size(); ++t) {
    auto v = plc.triangles[t];
    for (Index x : v)
      if (x < 0 || x >= n) {
        out.add("triangle " + std::to_string(t) + " refers to a missing point");
        return false;
      }
    tri.emplace_back(p[v[0]], p[v[1]], p[v[2]]);
    box.push_back(tri.back().bbox());
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2] || CGAL::collinear(p[v[0]], p[v[1]], p[v[2]])) {
      std::ostringstream s;
      s.precision(17);
      s << "triangle " << t << " (marker " << (t < plc.markers.size() ? plc.markers[t] : -1) << ") is degenerate: its corners";
      for (Index x : v) s << " (" << plc.points[x].x << ", " << plc.points[x].y << ", " << plc.points[x].z << ")";
      s << " are on one line";
      out.add(s.str());
    }
    std::array<Index, 3> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    auto [it, ok] = sorted_tris.emplace(sorted, t);
    if (!ok)
      out.add("triangles " + std::to_string(it->second) + " (marker " + std::to_string(plc.markers[it->second]) + ") and " +
              std::to_string(t) + " (marker " + std::to_string(plc.markers[t]) + ") are the same");
  }
  return true;
}

/// The model's boundary: closed, each edge in two model triangles, in opposite directions
/// (the first edge that is not is reported).
void check_model_boundary(const Plc& plc, Problems& out) {
  std::map<std::pair<Index, Index>, int> directed;
  for (size_t t = 0; t < plc.triangles.size(); ++t) {
    if (is_cut_label(plc.markers[t])) continue;
    for (int k = 0; k < 3; ++k) ++directed[{plc.triangles[t][k], plc.triangles[t][(k + 1) % 3]}];
  }
  if (directed.empty()) out.add("no model triangles");
  for (auto& [e, count] : directed) {
    auto it = directed.find({e.second, e.first});
    const int back = it == directed.end() ? 0 : it->second;
    if (count != 1 || back != 1) {
      std::ostringstream s;
      s << "model boundary not a closed oriented 2-manifold at edge (" << e.first << "," << e.second
        << "): " << count << " triangle(s) one way, " << back << " the other";
      out.add(s.str());
      return;
    }
  }
}

/// Cuts lie inside the solid: the winding number of the model's boundary around each cut
/// triangle's centroid (a sum of solid angles, Van Oosterom-Strackee) is 1, not 0 (the first
/// that is not is reported).
void check_cuts_inside(const Plc& plc, Problems& out) {
  const size_t T = plc.triangles.size();
  for (size_t t = 0; t < T; ++t) {
    if (!is_cut_label(plc.markers[t])) continue;
    const auto& v = plc.triangles[t];
    const Vec3 c = (plc.points[v[0]] + plc.points[v[1]] + plc.points[v[2]]) / 3.0;
    double omega = 0;
    for (size_t m = 0; m < T; ++m) {
      if (is_cut_label(plc.markers[m])) continue;
      const Vec3 a = plc.points[plc.triangles[m][0]] - c, b = plc.points[plc.triangles[m][1]] - c,
                 d = plc.points[plc.triangles[m][2]] - c;
      const double la = norm(a), lb = norm(b), ld = norm(d);
      omega += 2 * std::atan2(dot(a, cross(b, d)), la * lb * ld + dot(a, b) * ld + dot(a, d) * lb + dot(b, d) * la);
    }
    if (std::abs(omega) < 2 * M_PI) {
      std::ostringstream s;
      s << "cut triangle " << t << " (marker " << plc.markers[t] << ") lies outside the model (its centroid (" << c.x
        << ", " << c.y << ", " << c.z << "), winding number " << omega / (4 * M_PI) << ")";
      out.add(s.str());
      return;
    }
  }
}

/// Triangles meet only in shared vertices or shared edges.
void check_triangle_crossings(const Plc& plc, const std::vector<E::Point_3>& p, const std::vector<E::Triangle_3>& tri,
                              const std::vector<CGAL::Bbox_3>& box, Problems& out) {
  const size_t T = plc.triangles.size();
  for (size_t a = 0; a < T && !out.full(); ++a)
    for (size_t b = a + 1; b < T; ++b) {
      if (!CGAL::do_overlap(box[a], box[b])) continue;
      const auto &A = plc.triangles[a], &B = plc.triangles[b];
      std::vector<int> sa, sb;  // local indices of shared vertices
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          if (A[i] == B[j]) sa.push_back(i), sb.push_back(j);
      bool bad = false;
      if (sa.empty()) {
        bad = CGAL::do_intersect(tri[a], tri[b]);
      } else if (sa.size() == 1) {
        E::Segment_3 oa(p[A[(sa[0] + 1) % 3]], p[A[(sa[0] + 2) % 3]]);
        E::Segment_3 ob(p[B[(sb[0] + 1) % 3]], p[B[(sb[0] + 2) % 3]]);
        bad = CGAL::do_intersect(tri[a], ob) || CGAL::do_intersect(tri[b], oa);
      } else if (sa.size() == 2) {
        const Index u = A[sa[0]], v = A[sa[1]];
        const Index ra = A[3 - sa[0] - sa[1]], rb = B[3 - sb[0] - sb[1]];
        if (CGAL::coplanar(p[u], p[v], p[ra], p[rb]))
          bad = CGAL::coplanar_orientation(p[u], p[v], p[ra], p[rb]) != CGAL::NEGATIVE;
      }
      if (bad) {
        std::ostringstream s;
        const Vec3 c = (plc.points[A[0]] + plc.points[A[1]] + plc.points[A[2]]) / 3.0;
        s << "triangles " << a << " (marker " << plc.markers[a] << ") and " << b << " (marker " << plc.markers[b]
          << ") cross or overlap, the first about (" << c.x << ", " << c.y << ", " << c.z << ")";
        out.add(s.str());
        if (out.full()) break;
      }
    }
}

}  // namespace

std::vector<std::string> validate_plc(const Plc& plc, size_t max_problems) {
  Problems out{max_problems, {}};
  if (plc.markers.size() != plc.triangles.size()) out.add("markers and triangles differ in number");
  check_coincident_points(plc, out);
  if (out.empty()) check_close_points(plc, out);
  std::vector<E::Point_3> p;
  for (const Vec3& v : plc.points) p.emplace_back(v.x, v.y, v.z);
  std::vector<E::Triangle_3> tri;
  std::vector<CGAL::Bbox_3> box;
  if (!check_triangles(plc, p, tri, box, out) || !out.empty()) return out.lines;
  check_model_boundary(plc, out);
  if (out.empty()) check_cuts_inside(plc, out);
  check_triangle_crossings(plc, p, tri, box, out);
  return out.lines;
}

}  // namespace funsheet::generate
