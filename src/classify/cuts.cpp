// Exact planar sections of the solid (CGAL, exact predicates and constructions): the cut
// polygons of Sect. 3.2/3.3 step 4. All CGAL code of src/classify is in this file.
//
// A plane P is given by three points. Every boundary polygon is triangulated; each triangle
// meets P in nothing, a point, a segment or (coplanar) the whole triangle, whose edges are
// then kept. Those segments, projected to 2D along P's dominant normal axis (a bijection on
// P), are the constraints of a constrained triangulation with exact intersections; each of
// its triangles lies inside the solid, outside, or on its boundary, decided at its centroid
// (lifted back to P exactly) by Side_of_triangle_mesh. The inside triangles are the section
// of the interior; the parts asked for are selected from them and returned as boundary loops.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <set>

#include "classify/cycles.hpp"
#include "mesh/bbox.hpp"
#include "model/exact_planar.hpp"

namespace funsheet::classify::detail {
namespace {

using K = CGAL::Exact_predicates_exact_constructions_kernel;
using P3 = K::Point_3;
using P2 = K::Point_2;
using Mesh = CGAL::Surface_mesh<P3>;
using Fb0 = CGAL::Triangulation_face_base_with_info_2<int, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fb0>;
using Vb = CGAL::Triangulation_vertex_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_intersections_tag>;

P3 p3(const Vec3& v) { return {v.x, v.y, v.z}; }
Vec3 vec(const P3& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

// Ear-clipping triangulation of a planar polygon (indices into pts), in its own plane.
std::vector<std::array<Index, 3>> triangulate(const std::vector<Vec3>& pts, const std::vector<Index>& poly) {
  std::vector<std::array<Index, 3>> out;
  Vec3 n;
  for (std::size_t k = 0; k < poly.size(); ++k) n += cross(pts[poly[k]], pts[poly[(k + 1) % poly.size()]]);
  int ax = std::abs(n.x) > std::abs(n.y) ? (std::abs(n.x) > std::abs(n.z) ? 0 : 2) : (std::abs(n.y) > std::abs(n.z) ? 1 : 2);
  const double sgn = n[ax] >= 0 ? 1 : -1;
  auto xy = [&](Index i) {
    const Vec3& p = pts[i];
    return ax == 0 ? K::Point_2(p.y, p.z) : ax == 1 ? K::Point_2(p.z, p.x) : K::Point_2(p.x, p.y);
  };
  std::vector<Index> r = poly;
  while (r.size() > 3) {
    bool cut = false;
    for (std::size_t i = 0; i < r.size() && !cut; ++i) {
      Index a = r[(i + r.size() - 1) % r.size()], b = r[i], c = r[(i + 1) % r.size()];
      auto o = CGAL::orientation(xy(a), xy(b), xy(c));
      if ((sgn > 0 && o != CGAL::LEFT_TURN) || (sgn < 0 && o != CGAL::RIGHT_TURN)) continue;
      K::Triangle_2 tri(xy(a), xy(b), xy(c));
      bool empty = true;
      for (Index q : r)
        if (q != a && q != b && q != c && !tri.has_on_unbounded_side(xy(q)) &&
            !(xy(q) == xy(a) || xy(q) == xy(b) || xy(q) == xy(c)))
          empty = false;
      if (!empty) continue;
      out.push_back({a, b, c});
      r.erase(r.begin() + static_cast<long>(i));
      cut = true;
    }
    if (!cut) break;  // degenerate: fall back to a fan for the rest
  }
  for (std::size_t i = 1; i + 1 < r.size(); ++i) out.push_back({r[0], r[i], r[i + 1]});
  return out;
}

}  // namespace

/// The solid, made exactly planar (model/exact_planar.hpp), triangulated, with its inside
/// test (whose AABB tree is built once, on the first query).
struct Solid::Impl {
  const BRep& brep;
  ExactPlanarModel model;
  std::vector<std::array<P3, 3>> triangles;
  Mesh mesh;
  std::unique_ptr<CGAL::Side_of_triangle_mesh<Mesh, K>> side;
  /// Rounding tolerance, 1e-9 of the bounding box diagonal (for the inputs given in doubles
  /// that stand for model points: see at()).
  double eps = 0;
  std::vector<Vec3> input;  // the model's points as given
  explicit Impl(const BRep& b) : brep(b) {}
  /// The exact model point a double point stands for (an input point, or its planar
  /// position, within eps), or the point itself.
  P3 at(const Vec3& v) const {
    for (std::size_t i = 0; i < input.size(); ++i)
      if (norm(input[i] - v) <= eps || norm(model.approx[i] - v) <= eps) return model.points[i];
    return p3(v);
  }
};

Solid::Solid(const BRep& b) : impl_(std::make_unique<Impl>(b)) {
  Impl& s = *impl_;
  s.model = exact_planar(b);
  s.input = b.points;
  std::vector<Mesh::Vertex_index> vi;
  for (const P3& p : s.model.points) vi.push_back(s.mesh.add_vertex(p));
  for (const auto& poly : b.polygons)
    for (const auto& t : triangulate(s.model.approx, poly)) {
      s.triangles.push_back({s.model.points[t[0]], s.model.points[t[1]], s.model.points[t[2]]});
      s.mesh.add_face(vi[t[0]], vi[t[1]], vi[t[2]]);
    }
  s.side = std::make_unique<CGAL::Side_of_triangle_mesh<Mesh, K>>(s.mesh);
  s.eps = 1e-9 * bbox_diagonal(b.points);
}

Solid::~Solid() = default;

const std::vector<Vec3>& Solid::planar_points() const { return impl_->model.approx; }

namespace {

/// The height of triangle (a, b, c) over its longest edge (its width, for a sliver).
double width(const P2& a, const P2& b, const P2& c) {
  const double l = std::sqrt(std::max({CGAL::to_double(CGAL::squared_distance(a, b)),
                                       CGAL::to_double(CGAL::squared_distance(b, c)),
                                       CGAL::to_double(CGAL::squared_distance(c, a))}));
  return l > 0 ? 2 * std::abs(CGAL::to_double(CGAL::area(a, b, c))) / l : 0;
}

struct Sectioned {
  K::Plane_3 plane;
  int axis = 2;  // dropped coordinate
  CDT cdt;
  std::vector<CDT::Face_handle> inside;  // finite faces inside the solid
};

P2 drop(const P3& p, int ax) {
  return ax == 0 ? P2(p.y(), p.z()) : ax == 1 ? P2(p.z(), p.x()) : P2(p.x(), p.y());
}
P3 lift(const K::Plane_3& pl, const P2& q, int ax) {
  // a x + b y + c z + d = 0, solved for the dropped coordinate.
  const auto a = pl.a(), b = pl.b(), c = pl.c(), d = pl.d();
  if (ax == 0) return {-(b * q.x() + c * q.y() + d) / a, q.x(), q.y()};
  if (ax == 1) return {q.y(), -(a * q.y() + c * q.x() + d) / b, q.x()};
  return {q.x(), q.y(), -(a * q.x() + b * q.y() + d) / c};
}

/// The plane through pts: through the model points they stand for (Impl::at), or, `exact`,
/// through the points themselves.
Sectioned section(const Solid::Impl& solid, const std::array<Vec3, 3>& pts,
                    const std::vector<std::array<Vec3, 3>>& blockers = {}, bool exact = false) {
  const BRep& b = solid.brep;
  Sectioned s;
  s.plane = exact ? K::Plane_3(p3(pts[0]), p3(pts[1]), p3(pts[2]))
                  : K::Plane_3(solid.at(pts[0]), solid.at(pts[1]), solid.at(pts[2]));
  const auto n = s.plane.orthogonal_vector();
  const double nx = std::abs(CGAL::to_double(n.x())), ny = std::abs(CGAL::to_double(n.y())),
               nz = std::abs(CGAL::to_double(n.z()));
  s.axis = nx >= ny && nx >= nz ? 0 : (ny >= nz ? 1 : 2);
  auto add = [&](const P3& p, const P3& q) {
    P2 a = drop(p, s.axis), c = drop(q, s.axis);
    if (a != c) s.cdt.insert_constraint(a, c);
  };
  // Boundary triangles on the plane only up to rounding (two coplanar faces of the model,
  // each made exactly planar on its own): their edges bound the section as an exactly
  // coplanar triangle's do, and no part of the section lies on them (the solid is on one
  // side there only).
  const double eps2 = solid.eps * solid.eps;
  auto near_plane = [&](const P3& p) { return CGAL::to_double(CGAL::squared_distance(s.plane, p)) <= eps2; };
  std::vector<K::Triangle_2> on_plane;
  for (const auto& t : solid.triangles) {
    auto o0 = s.plane.oriented_side(t[0]), o1 = s.plane.oriented_side(t[1]), o2 = s.plane.oriented_side(t[2]);
    if (o0 == CGAL::ON_ORIENTED_BOUNDARY && o1 == CGAL::ON_ORIENTED_BOUNDARY && o2 == CGAL::ON_ORIENTED_BOUNDARY) {
      add(t[0], t[1]), add(t[1], t[2]), add(t[2], t[0]);
      continue;
    }
    if (near_plane(t[0]) && near_plane(t[1]) && near_plane(t[2])) {
      add(t[0], t[1]), add(t[1], t[2]), add(t[2], t[0]);
      on_plane.emplace_back(drop(t[0], s.axis), drop(t[1], s.axis), drop(t[2], s.axis));
      continue;
    }
    if (o0 == o1 && o1 == o2) continue;
    auto r = CGAL::intersection(K::Triangle_3(t[0], t[1], t[2]), s.plane);
    if (!r) continue;
    if (const K::Segment_3* seg = boost::get<K::Segment_3>(&*r)) add(seg->source(), seg->target());
  }
  // Blocking planes: their lines in P, long enough to cross the whole solid.
  if (!blockers.empty()) {
    CGAL::Bbox_3 box;
    for (const Vec3& p : b.points) box += CGAL::Bbox_3(p.x, p.y, p.z, p.x, p.y, p.z);
    const double diag = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                  CGAL::square(box.zmax() - box.zmin()));
    for (const auto& q : blockers) {
      K::Plane_3 other(solid.at(q[0]), solid.at(q[1]), solid.at(q[2]));
      auto r = CGAL::intersection(s.plane, other);
      if (!r) continue;
      const K::Line_3* line = boost::get<K::Line_3>(&*r);
      if (!line) continue;  // the same plane
      K::Vector_3 d = line->to_vector();
      const double len = std::sqrt(CGAL::to_double(d.squared_length()));
      if (len == 0) continue;
      const double t = 4 * diag / len;
      const P3 centre = p3(Vec3{box.xmin() + box.xmax(), box.ymin() + box.ymax(), box.zmin() + box.zmax()} * 0.5);
      const P3 o = line->projection(centre);  // the line's point nearest the solid's centre
      add(o - d * t, o + d * t);
    }
  }
  for (auto f = s.cdt.finite_faces_begin(); f != s.cdt.finite_faces_end(); ++f) {
    P2 c = CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
    f->info() = (*solid.side)(lift(s.plane, c, s.axis)) == CGAL::ON_BOUNDED_SIDE ? 1 : 0;
    for (const auto& t : on_plane)
      if (f->info() && !t.is_degenerate() && !t.has_on_unbounded_side(c)) f->info() = 0;
    if (f->info()) s.inside.push_back(f);
  }
  return s;
}

// Boundary loops of a set of faces (counter-clockwise in the projection), lifted to 3D,
// with collinear points dropped.
std::vector<std::vector<Vec3>> boundary_loops(const Sectioned& s, const std::set<CDT::Face_handle>& faces);

/// Polygons in the order of their corners, compared by (x, y, z) one after the other: the
/// sections' parts come out of sets of face handles (memory order), and two triangles with
/// the same first corners (a ring's triangles round one point) must not change places from
/// one run to the next.
bool corners_before(const std::vector<Vec3>& a, const std::vector<Vec3>& c) {
  return std::lexicographical_compare(a.begin(), a.end(), c.begin(), c.end(), [](const Vec3& p, const Vec3& q) {
    return std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z);
  });
}

// The polygons of a set of section faces: per connected part, its outer boundary; a part
// with a hole (e.g. the plane of a pocket's floor continued around the pocket: a ring) is
// given as its triangles instead, since one polygon cannot describe it and the PLC's
// facets are simple polygons.
std::vector<std::vector<Vec3>> loops(const Sectioned& s, const std::set<CDT::Face_handle>& faces) {
  std::vector<std::vector<Vec3>> out;
  std::set<CDT::Face_handle> seen;
  for (auto f0 : faces) {
    if (seen.count(f0)) continue;
    std::set<CDT::Face_handle> part{f0};
    std::vector<CDT::Face_handle> stack{f0};
    seen.insert(f0);
    while (!stack.empty()) {
      auto f = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i) {
        auto g = f->neighbor(i);
        if (!faces.count(g) || seen.count(g)) continue;
        seen.insert(g);
        part.insert(g);
        stack.push_back(g);
      }
    }
    std::vector<std::vector<Vec3>> outer = boundary_loops(s, part);
    // Euler characteristic of the part: V - E + F = 1 for a disc, < 1 with holes.
    std::set<P2> vs;
    std::set<std::pair<P2, P2>> es;
    for (auto f : part)
      for (int i = 0; i < 3; ++i) {
        P2 a = f->vertex(i)->point(), c = f->vertex(CDT::ccw(i))->point();
        vs.insert(a);
        es.insert(a < c ? std::make_pair(a, c) : std::make_pair(c, a));
      }
    const long chi = static_cast<long>(vs.size()) - static_cast<long>(es.size()) + static_cast<long>(part.size());
    if (chi == 1 && outer.size() == 1) {
      out.push_back(std::move(outer.front()));
      continue;
    }
    for (auto f : part) {
      std::vector<Vec3> t;
      for (int i = 0; i < 3; ++i) t.push_back(vec(lift(s.plane, f->vertex(i)->point(), s.axis)));
      auto it = std::min_element(t.begin(), t.end(), [](const Vec3& a, const Vec3& c) {
        return std::tie(a.x, a.y, a.z) < std::tie(c.x, c.y, c.z);
      });
      std::rotate(t.begin(), it, t.end());
      out.push_back(std::move(t));
    }
  }
  std::sort(out.begin(), out.end(), corners_before);
  return out;
}

std::vector<std::vector<Vec3>> boundary_loops(const Sectioned& s, const std::set<CDT::Face_handle>& faces) {
  std::map<P2, P2> next;  // directed boundary edge: start -> end
  for (auto f : faces)
    for (int i = 0; i < 3; ++i) {
      auto g = f->neighbor(i);
      if (faces.count(g)) continue;
      next[f->vertex(CDT::ccw(i))->point()] = f->vertex(CDT::cw(i))->point();
    }
  std::vector<std::vector<Vec3>> out;
  std::set<P2> done;
  for (const auto& [start, e] : next) {
    if (done.count(start)) continue;
    std::vector<P2> loop;
    P2 p = start;
    while (!done.count(p) && next.count(p)) {
      done.insert(p);
      loop.push_back(p);
      p = next[p];
    }
    std::vector<P2> simple;
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const P2& a = loop[(k + loop.size() - 1) % loop.size()];
      const P2& c = loop[(k + 1) % loop.size()];
      if (!CGAL::collinear(a, loop[k], c)) simple.push_back(loop[k]);
    }
    if (simple.size() < 3) continue;
    // Keep outer boundaries only (counter-clockwise in the projection).
    CGAL::Polygon_2<K> pg(simple.begin(), simple.end());
    if (pg.orientation() != CGAL::COUNTERCLOCKWISE) continue;
    std::vector<Vec3> l3;
    for (const P2& q : simple) {
      Vec3 x = vec(lift(s.plane, q, s.axis));
      if (l3.empty() || !(l3.back() == x)) l3.push_back(x);
    }
    while (l3.size() > 1 && l3.front() == l3.back()) l3.pop_back();
    if (l3.size() < 3) continue;
    // Start at the smallest point, for a stable output.
    auto it = std::min_element(l3.begin(), l3.end(), [](const Vec3& a, const Vec3& c) {
      return std::tie(a.x, a.y, a.z) < std::tie(c.x, c.y, c.z);
    });
    std::rotate(l3.begin(), it, l3.end());
    out.push_back(std::move(l3));
  }
  std::sort(out.begin(), out.end(), corners_before);
  return out;
}

}  // namespace

Section section_inside_polygon(const Solid& context, const std::array<Vec3, 3>& plane,
                               const std::vector<Vec3>& boundary) {
  Section out;
  const Solid::Impl& solid = context.impl();
  Sectioned s = section(solid, plane);
  // The polygon, projected (its points lie on the plane up to rounding).
  std::vector<P2> q;
  for (const Vec3& v : boundary) q.push_back(drop(solid.at(v), s.axis));
  CGAL::Polygon_2<K> pg(q.begin(), q.end());
  if (!pg.is_simple()) {
    out.problem = "the cycle is not a simple polygon in its plane";
    return out;
  }
  std::set<CDT::Face_handle> faces;
  bool outside = false;
  for (auto f = s.cdt.finite_faces_begin(); f != s.cdt.finite_faces_end(); ++f) {
    P2 c = CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
    if (pg.bounded_side(c) != CGAL::ON_BOUNDED_SIDE) continue;
    if (f->info()) faces.insert(f);
    else if (width(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()) > solid.eps)
      outside = true;  // (a sliver between the polygon's edge and the section, from a cycle
                       // whose corners are coplanar only up to rounding, does not count)
  }
  if (outside) out.problem = "the polygon bounded by the cycle leaves the solid";
  out.polygons = loops(s, faces);
  return out;
}

Section section_at_segments(const Solid& context, const std::array<Vec3, 3>& plane,
                            const std::vector<std::array<Vec3, 2>>& seeds,
                            const std::vector<std::array<Vec3, 3>>& blockers, const std::array<Vec3, 2>* side) {
  Section out;
  const Solid::Impl& solid = context.impl();
  Sectioned s = section(solid, plane, blockers);
  std::vector<K::Segment_2> sg;
  for (const auto& e : seeds) sg.emplace_back(drop(solid.at(e[0]), s.axis), drop(solid.at(e[1]), s.axis));
  // On a seed: exactly, or within the rounding tolerance (a seed point off the plane by
  // rounding, e.g. the far end of a cycle not exactly in the plane of its first three).
  const double eps2 = solid.eps * solid.eps;
  auto near = [&](const K::Segment_2& g, const P2& p) {
    return g.has_on(p) || CGAL::to_double(CGAL::squared_distance(g, p)) <= eps2;
  };
  auto on_seed = [&](const P2& a, const P2& c) {
    for (const auto& g : sg)
      if (a != c && near(g, a) && near(g, c)) return true;
    return false;
  };
  // Connected inside regions (across unconstrained edges), and those touching a seed.
  std::set<CDT::Face_handle> chosen;
  std::set<CDT::Face_handle> visited;
  for (auto f0 : s.inside) {
    if (visited.count(f0)) continue;
    std::vector<CDT::Face_handle> region, stack{f0};
    visited.insert(f0);
    bool touches = false;
    while (!stack.empty()) {
      auto f = stack.back();
      stack.pop_back();
      region.push_back(f);
      for (int i = 0; i < 3; ++i) {
        const P2& a = f->vertex(CDT::ccw(i))->point();
        const P2& c = f->vertex(CDT::cw(i))->point();
        if (f->is_constrained(i) && on_seed(a, c)) touches = true;
        auto g = f->neighbor(i);
        if (f->is_constrained(i) || s.cdt.is_infinite(g) || !g->info() || visited.count(g)) continue;
        visited.insert(g);
        stack.push_back(g);
      }
    }
    if (side) {  // the region on the side's half-plane only (it is on one side of each blocker)
      const auto& f = region.front();
      const Vec3 c = vec(lift(s.plane, CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()), s.axis));
      if (dot(c - (*side)[0], (*side)[1]) <= 0) touches = false;
    }
    if (touches) chosen.insert(region.begin(), region.end());
  }
  out.polygons = loops(s, chosen);
  return out;
}

bool inside(const Solid& solid, const Vec3& p) { return (*solid.impl().side)(p3(p)) == CGAL::ON_BOUNDED_SIDE; }

Section section_all(const Solid& context, const std::array<Vec3, 3>& plane, bool exact) {
  Section out;
  Sectioned s = section(context.impl(), plane, {}, exact);
  std::set<CDT::Face_handle> all(s.inside.begin(), s.inside.end());
  out.polygons = loops(s, all);
  if (out.polygons.empty()) out.problem = "empty section";
  return out;
}

bool segment_on_surface(const BRep& b, int s, const Vec3& a, const Vec3& c) {
  const auto& S = b.surfaces[s];
  const Vec3 n = S.normal;
  const int ax = std::abs(n.x) >= std::abs(n.y) && std::abs(n.x) >= std::abs(n.z) ? 0 : (std::abs(n.y) >= std::abs(n.z) ? 1 : 2);
  const P2 A = drop(p3(a), ax), C = drop(p3(c), ax);
  if (A == C) return false;
  // Boundary edges of the surface: polygon edges not shared by two of its polygons.
  std::map<std::pair<Index, Index>, int> uses;
  for (Index p : S.polygons) {
    const auto& poly = b.polygons[p];
    for (std::size_t k = 0; k < poly.size(); ++k) {
      Index u = poly[k], w = poly[(k + 1) % poly.size()];
      ++uses[{std::min(u, w), std::max(u, w)}];
    }
  }
  K::Segment_2 ac(A, C);
  for (const auto& [e, k] : uses) {
    if (k != 1) continue;
    K::Segment_2 g(drop(p3(b.points[e.first]), ax), drop(p3(b.points[e.second]), ax));
    auto r = CGAL::intersection(ac, g);
    if (!r) continue;
    if (const P2* p = boost::get<P2>(&*r)) {
      if (*p == A || *p == C) continue;
    }
    return false;  // crosses, or runs along, the surface's boundary
  }
  // The midpoint in one of its polygons.
  const P2 m = CGAL::midpoint(A, C);
  for (Index p : S.polygons) {
    std::vector<P2> q;
    for (Index v : b.polygons[p]) q.push_back(drop(p3(b.points[v]), ax));
    CGAL::Polygon_2<K> pg(q.begin(), q.end());
    if (pg.is_simple() && pg.bounded_side(m) != CGAL::ON_UNBOUNDED_SIDE) return true;
  }
  return false;
}

namespace {

/// A basis of the plane normal to n (e1 x e2 = n, n unit).
std::array<Vec3, 2> plane_basis(const Vec3& n) {
  const Vec3 a = std::abs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 e1 = normalized(cross(a, n));
  return {e1, cross(n, e1)};
}

double distance_to_segment_2d(double px, double py, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay, L2 = dx * dx + dy * dy;
  const double t = L2 > 0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / L2, 0.0, 1.0) : 0;
  return std::hypot(px - ax - t * dx, py - ay - t * dy);
}

/// Where a triangle inside the solid, shrunk by a millionth towards its centroid (its edges on
/// the cycle then touch nothing), meets the boundary: the first boundary triangle it crosses.
bool meets_boundary(const Solid::Impl& s, const std::vector<CGAL::Bbox_3>& boxes, const std::array<Vec3, 3>& t) {
  const Vec3 c = (t[0] + t[1] + t[2]) * (1.0 / 3);
  std::array<P3, 3> q;
  for (int i = 0; i < 3; ++i) q[i] = p3(t[i] + (c - t[i]) * 1e-6);
  const K::Triangle_3 tri(q[0], q[1], q[2]);
  const CGAL::Bbox_3 bb = tri.bbox();
  for (std::size_t k = 0; k < s.triangles.size(); ++k)
    if (CGAL::do_overlap(bb, boxes[k]) &&
        CGAL::do_intersect(tri, K::Triangle_3(s.triangles[k][0], s.triangles[k][1], s.triangles[k][2])))
      return true;
  return false;
}

}  // namespace

SpanningSurface spanning_surface(const Solid& context, const std::vector<Vec3>& boundary,
                                 const std::function<Vec3(const Vec3&)>& place) {
  const Solid::Impl& solid = context.impl();
  SpanningSurface out;
  const std::size_t n = boundary.size();
  Vec3 newell, centre;
  for (std::size_t k = 0; k < n; ++k) {
    newell += cross(boundary[k], boundary[(k + 1) % n]);
    centre += boundary[k];
  }
  centre = centre * (1.0 / static_cast<double>(n));
  if (n < 3 || !(norm(newell) > 0)) {
    out.problem = "it encloses no area";
    return out;
  }
  out.normal = normalized(newell);
  const auto [e1, e2] = plane_basis(out.normal);
  // The cycle projected onto its mean plane (Newell's normal): a simple polygon, else no cut.
  std::vector<P2> q;
  for (const Vec3& p : boundary) q.push_back(P2(dot(p - centre, e1), dot(p - centre, e2)));
  const CGAL::Polygon_2<K> pg(q.begin(), q.end());
  if (!pg.is_simple()) {
    out.problem = "its projection onto its mean plane crosses itself";
    return out;
  }
  // A constrained Delaunay triangulation of it with a grid of interior points about 30 to the
  // area, away from the border by half a step.
  CDT cdt;
  std::map<P2, int> corner;
  for (std::size_t k = 0; k < n; ++k) corner.emplace(q[k], static_cast<int>(k));
  for (std::size_t k = 0; k < n; ++k) cdt.insert_constraint(q[k], q[(k + 1) % n]);
  const double h = std::sqrt(std::abs(CGAL::to_double(pg.area())) / 30);
  std::vector<std::array<double, 2>> qd;
  for (const P2& x : q) qd.push_back({CGAL::to_double(x.x()), CGAL::to_double(x.y())});
  const CGAL::Bbox_2 box = pg.bbox();
  for (double u = box.xmin() + h / 2; u < box.xmax(); u += h)
    for (double v = box.ymin() + h / 2; v < box.ymax(); v += h) {
      const P2 g(u, v);
      if (pg.bounded_side(g) != CGAL::ON_BOUNDED_SIDE) continue;
      double dmin = HUGE_VAL;
      for (std::size_t k = 0; k < n; ++k)
        dmin = std::min(dmin, distance_to_segment_2d(u, v, qd[k][0], qd[k][1], qd[(k + 1) % n][0], qd[(k + 1) % n][1]));
      if (dmin > h / 2) cdt.insert(g);
    }
  // Lifted: the corners where the cycle has them, the grid points by a discrete harmonic
  // extension of them (uniform weights, Gauss-Seidel), so the surface is about minimal.
  std::map<CDT::Vertex_handle, int> id;
  std::vector<Vec3> pos;
  std::vector<char> fixed;
  std::vector<std::array<int, 3>> tris;
  for (auto f : cdt.finite_face_handles()) {
    const P2 c = CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
    if (pg.bounded_side(c) != CGAL::ON_BOUNDED_SIDE) continue;
    std::array<int, 3> t;
    for (int i = 0; i < 3; ++i) {
      auto v = f->vertex(i);
      auto [it, fresh] = id.emplace(v, static_cast<int>(pos.size()));
      if (fresh) {
        auto cn = corner.find(v->point());
        const bool on_cycle = cn != corner.end();
        const double u = CGAL::to_double(v->point().x()), w = CGAL::to_double(v->point().y());
        pos.push_back(on_cycle ? boundary[cn->second] : centre + e1 * u + e2 * w);
        fixed.push_back(on_cycle);
      }
      t[i] = it->second;
    }
    tris.push_back(t);
  }
  std::vector<std::vector<int>> nb(pos.size());
  for (const auto& t : tris)
    for (int i = 0; i < 3; ++i) nb[t[i]].push_back(t[(i + 1) % 3]), nb[t[(i + 1) % 3]].push_back(t[i]);
  for (int it = 0; it < 200; ++it)
    for (std::size_t v = 0; v < pos.size(); ++v) {
      if (fixed[v] || nb[v].empty()) continue;
      Vec3 m;
      for (int w : nb[v]) m += pos[w];
      pos[v] = m * (1.0 / static_cast<double>(nb[v].size()));
    }
  if (place)
    for (std::size_t v = 0; v < pos.size(); ++v)
      if (!fixed[v]) pos[v] = place(pos[v]);
  // Inside the solid, meeting its boundary only along the cycle.
  std::vector<CGAL::Bbox_3> boxes;
  for (const auto& t : solid.triangles) boxes.push_back(t[0].bbox() + t[1].bbox() + t[2].bbox());
  for (const auto& t : tris) {
    const std::array<Vec3, 3> x{pos[t[0]], pos[t[1]], pos[t[2]]};
    const Vec3 c = (x[0] + x[1] + x[2]) * (1.0 / 3);
    const std::string at = " near (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ", " + std::to_string(c.z) + ")";
    if ((*solid.side)(p3(c)) != CGAL::ON_BOUNDED_SIDE) {
      out = {};
      out.problem = "the surface spanning it leaves the solid" + at;
      return out;
    }
    if (meets_boundary(solid, boxes, x)) {
      out = {};
      out.problem = "the surface spanning it meets the boundary away from the cycle" + at;
      return out;
    }
    out.triangles.push_back({x[0], x[1], x[2]});
    out.normals.push_back(normalized(cross(x[1] - x[0], x[2] - x[0])));
  }
  if (out.triangles.empty()) out.problem = "empty triangulation";
  return out;
}

}  // namespace funsheet::classify::detail
