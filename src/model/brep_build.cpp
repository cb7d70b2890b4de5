// Building the BRep (paper Def. 7) of a closed polyhedral solid given as a polygon soup:
// combinatorial validation (closed, manifold, consistently oriented, one component),
// polygon geometry (degenerate, non-planar), surfaces (coplanar or feature-angle groups),
// curves (chains of edges between two surfaces, split at vertices), vertices (>= 3
// surfaces), cyclic order of curves around each vertex, genus. CGAL checks (self-
// intersection, volume) are in model_cgal.cpp.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "mesh/bbox.hpp"
#include "mesh/union_find.hpp"
#include "model/read_model.hpp"

namespace funsheet {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string str(Index i) { return std::to_string(i); }

std::uint64_t key(Index a, Index b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

// Newell's normal (length = twice the area) of a polygon.
Vec3 newell(const std::vector<Vec3>& pts, const std::vector<Index>& poly) {
  Vec3 n;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Vec3& p = pts[poly[k]];
    const Vec3& q = pts[poly[(k + 1) % poly.size()]];
    n.x += (p.y - q.y) * (p.z + q.z);
    n.y += (p.z - q.z) * (p.x + q.x);
    n.z += (p.x - q.x) * (p.y + q.y);
  }
  return n;
}

double angle_deg(const Vec3& a, const Vec3& b) {
  return std::atan2(norm(cross(a, b)), dot(a, b)) * 180 / kPi;
}

/// Throws Error "source: what".
struct Fail {
  const std::string& source;
  [[noreturn]] void operator()(const std::string& what) const { throw Error(source + ": " + what); }
};

/// Every polygon has 3 vertices or more, all of them points of the soup.
void check_polygon_indices(const std::vector<std::vector<Index>>& polygons, Index np, const Fail& fail) {
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    if (polygons[f].size() < 3)
      fail("degenerate face " + str(static_cast<Index>(f)) + " (" + str(static_cast<Index>(polygons[f].size())) +
           " vertices)");
    for (Index v : polygons[f])
      if (v < 0 || v >= np) fail("face refers to vertex " + str(v) + " (only " + str(np) + " vertices)");
  }
}

/// Welds coincident points (within weld_tol * bbox diagonal) onto the smallest index: keeps
/// file indices of distinct points, repairs STL soups and OpenMesh's duplicates.
void weld_points(const std::vector<Vec3>& points, std::vector<std::vector<Index>>& polygons, const ModelOptions& opt,
                 const Fail& fail) {
  const Index np = static_cast<Index>(points.size());
  for (const Vec3& p : points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) fail("a vertex is not finite");
  const double eps = opt.weld_tol * bbox_diagonal(points);
  std::vector<Index> order(np);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](Index a, Index c) { return points[a].x < points[c].x; });
  UnionFind weld(np);
  for (Index i = 0; i < np; ++i)
    for (Index j = i + 1; j < np && points[order[j]].x - points[order[i]].x <= eps; ++j)
      if (norm(points[order[j]] - points[order[i]]) <= eps) weld.join(order[i], order[j]);
  for (auto& poly : polygons)
    for (Index& v : poly) v = weld.find(v);
}

/// Per polygon: unit normal and area; the bbox diagonal of the polygons' vertices.
struct PolygonGeometry {
  std::vector<Vec3> normal;
  std::vector<double> area;
  double diag = 0;
};

/// Per polygon: size, repeated vertices, area, planarity.
PolygonGeometry polygon_geometry(const std::vector<Vec3>& points, const std::vector<std::vector<Index>>& polygons,
                                 const ModelOptions& opt, const Fail& fail) {
  const Index nf = static_cast<Index>(polygons.size());
  PolygonGeometry G;
  BBox box;
  for (const auto& poly : polygons)
    for (Index v : poly) box.add(points[v]);
  G.diag = box.diagonal();
  const double diag = G.diag;
  if (!(diag > 0)) fail("degenerate model (all vertices coincide)");
  G.normal.resize(nf);
  G.area.resize(nf);
  for (Index f = 0; f < nf; ++f) {
    const auto& poly = polygons[f];
    if (poly.size() < 3) fail("degenerate face " + str(f) + " (" + str(static_cast<Index>(poly.size())) + " vertices)");
    std::vector<Index> sorted = poly;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      fail("degenerate face " + str(f) + " (a vertex repeated)");
    Vec3 n = newell(points, poly);
    G.area[f] = norm(n) / 2;
    if (!(G.area[f] > 1e-12 * diag * diag)) fail("degenerate face " + str(f) + " (zero area)");
    G.normal[f] = n / (2 * G.area[f]);
    if (poly.size() > 3) {
      Vec3 c;
      for (Index v : poly) c += points[v];
      c = c / static_cast<double>(poly.size());
      for (Index v : poly)
        if (std::abs(dot(points[v] - c, G.normal[f])) > opt.planarity_tol * diag)
          fail("face " + str(f) + " is not planar (vertex " + str(v) + " is off its plane)");
    }
  }
  return G;
}

/// The polygons' half-edges: each undirected edge in exactly two polygons, once in each
/// direction; the polygons one connected component.
struct HalfEdges {
  const std::vector<std::vector<Index>>& polygons;
  std::unordered_map<std::uint64_t, Index> half;  // directed edge (a,b) -> polygon
  std::map<std::pair<Index, Index>, int> uses;    // undirected edge -> number of polygons

  Index poly_of(Index a, Index b) const { return half.at(key(a, b)); }
  Index prev_in(Index f, Index v) const {  // the vertex before v in polygon f
    const auto& poly = polygons[f];
    auto it = std::find(poly.begin(), poly.end(), v);
    return it == poly.begin() ? poly.back() : *(it - 1);
  }
  Index next_in(Index f, Index v) const {
    const auto& poly = polygons[f];
    auto it = std::find(poly.begin(), poly.end(), v);
    return it + 1 == poly.end() ? poly.front() : *(it + 1);
  }
};

HalfEdges closed_manifold(const std::vector<std::vector<Index>>& polygons, Index np, const Fail& fail) {
  HalfEdges H{polygons, {}, {}};
  const Index nf = static_cast<Index>(polygons.size());
  for (const auto& poly : polygons)
    for (std::size_t k = 0; k < poly.size(); ++k) {
      Index a = poly[k], b = poly[(k + 1) % poly.size()];
      ++H.uses[{std::min(a, b), std::max(a, b)}];
    }
  for (const auto& [e, n] : H.uses)
    if (n > 2)
      fail("non-manifold edge (" + str(e.first) + ", " + str(e.second) + ") shared by " + std::to_string(n) + " faces");
  int open = 0;
  std::pair<Index, Index> first{};
  for (const auto& [e, n] : H.uses)
    if (n == 1 && open++ == 0) first = e;
  if (open)
    fail("not closed: " + std::to_string(open) + " boundary edge(s), e.g. (" + str(first.first) + ", " +
         str(first.second) + ")");
  // One connected component (polygons connected through shared vertices: solids touching at
  // a vertex are one component with a non-manifold vertex, reported by vertex_umbrellas).
  UnionFind comp(np);
  std::vector<bool> used(np, false);
  for (const auto& poly : polygons)
    for (std::size_t k = 0; k < poly.size(); ++k) used[poly[k]] = true, comp.join(poly[k], poly[(k + 1) % poly.size()]);
  int n = 0;
  for (Index v = 0; v < np; ++v) n += used[v] && comp.find(v) == v;
  if (n > 1) fail(std::to_string(n) + " separate components (one connected solid is required)");
  for (Index f = 0; f < nf; ++f) {
    const auto& poly = polygons[f];
    for (std::size_t k = 0; k < poly.size(); ++k) {
      Index a = poly[k], b = poly[(k + 1) % poly.size()];
      auto [it, fresh] = H.half.emplace(key(a, b), f);
      if (!fresh)
        fail("inconsistently oriented faces " + str(it->second) + " and " + str(f) + " (both use edge " + str(a) +
             " -> " + str(b) + ")");
    }
  }
  return H;
}

/// Vertex umbrellas: the polygons around each point form one cycle, counter-clockwise around
/// the outward normal. Also returns, per point, its polygons in `incident`.
std::vector<std::vector<Index>> vertex_umbrellas(const HalfEdges& H, Index np, std::vector<std::vector<Index>>& incident,
                                                 const Fail& fail) {
  incident.assign(np, {});
  for (Index f = 0; f < static_cast<Index>(H.polygons.size()); ++f)
    for (Index v : H.polygons[f]) incident[v].push_back(f);
  std::vector<std::vector<Index>> umbrella(np);
  for (Index v = 0; v < np; ++v) {
    if (incident[v].empty()) continue;
    Index f = incident[v].front();
    do {
      umbrella[v].push_back(f);
      f = H.poly_of(v, H.prev_in(f, v));  // the polygon across the incoming edge
    } while (f != incident[v].front() && umbrella[v].size() <= incident[v].size());
    if (umbrella[v].size() != incident[v].size()) fail("non-manifold vertex " + str(v) + " (its faces form several fans)");
  }
  return umbrella;
}

/// Surfaces: edge-adjacent polygons with (nearly) parallel normals, or of one tag; tagged
/// regions that are planar and coplanar with an adjacent one are one surface (e.g. a tet mesh
/// whose feature edges split a plane into patches). Fills b's surfaces with their planes.
void segment_surfaces(const HalfEdges& H, const PolygonGeometry& G, const ModelOptions& opt, bool triangle_mesh,
                      const std::vector<int>& polygon_tags, BRep& b) {
  const auto& points = b.points;
  const auto& polygons = b.polygons;
  const auto& normal = G.normal;
  const auto& area = G.area;
  const Index nf = static_cast<Index>(polygons.size());
  bool by_feature = opt.segmentation == ModelOptions::Segmentation::feature_angle ||
                    (opt.segmentation == ModelOptions::Segmentation::automatic && triangle_mesh);
  double join_angle = by_feature ? std::max(opt.feature_angle_deg, opt.coplanar_angle_deg) : opt.coplanar_angle_deg;
  UnionFind surf(nf);
  for (const auto& [k, f] : H.half) {
    Index a = static_cast<Index>(k >> 32), bb = static_cast<Index>(k & 0xffffffffu);
    Index g = H.poly_of(bb, a);
    if (!polygon_tags.empty()) {  // tagged input: a surface is a connected region of one tag
      if (polygon_tags[f] == polygon_tags[g]) surf.join(f, g);
    } else if (angle_deg(normal[f], normal[g]) < join_angle) {
      surf.join(f, g);
    }
  }
  if (!polygon_tags.empty()) {
    std::vector<Vec3> rn(nf);
    std::vector<double> ra(nf, 0);
    std::vector<bool> planar(nf, true);
    for (Index f = 0; f < nf; ++f) rn[surf.find(f)] += normal[f] * area[f], ra[surf.find(f)] += area[f];
    for (Index f = 0; f < nf; ++f) {
      int r = surf.find(f);
      if (angle_deg(normal[f], rn[r]) > std::max(opt.coplanar_angle_deg, 1e-9)) planar[r] = false;
    }
    std::vector<double> off(nf, 0);
    for (Index f = 0; f < nf; ++f) {
      int r = surf.find(f);
      off[r] += dot(normalized(rn[r]), points[polygons[f][0]]) * area[f];
    }
    std::vector<std::pair<int, int>> merge;
    for (const auto& [k, f] : H.half) {
      Index a = static_cast<Index>(k >> 32), bb = static_cast<Index>(k & 0xffffffffu);
      int r = surf.find(f), q = surf.find(H.poly_of(bb, a));
      if (r == q || !planar[r] || !planar[q]) continue;
      if (angle_deg(rn[r], rn[q]) < opt.coplanar_angle_deg &&
          std::abs(off[r] / ra[r] - off[q] / ra[q]) <= opt.planarity_tol * G.diag)
        merge.push_back({r, q});
    }
    for (auto [r, q] : merge) surf.join(r, q);
  }
  b.polygon_surface.assign(nf, -1);
  for (Index f = 0; f < nf; ++f) {
    int r = surf.find(f);
    if (b.polygon_surface[r] < 0) {
      b.polygon_surface[r] = static_cast<int>(b.surfaces.size());
      b.surfaces.emplace_back();
    }
    b.polygon_surface[f] = b.polygon_surface[r];
    b.surfaces[b.polygon_surface[f]].polygons.push_back(f);
  }
  for (auto& s : b.surfaces) {
    Vec3 n, c;
    double a = 0;
    for (Index f : s.polygons) {
      n += normal[f] * area[f];
      Vec3 cf;
      for (Index v : polygons[f]) cf += points[v];
      c += cf / static_cast<double>(polygons[f].size()) * area[f];
      a += area[f];
    }
    s.normal = normalized(n);
    s.offset = dot(s.normal, c / a);
    for (Index f : s.polygons) {
      if (angle_deg(normal[f], s.normal) > std::max(opt.coplanar_angle_deg, 1e-9)) s.planar = false;
      for (Index v : polygons[f])
        if (std::abs(dot(points[v], s.normal) - s.offset) > opt.planarity_tol * G.diag) s.planar = false;
    }
  }
}

/// Feature edges (between two surfaces) at each point, counter-clockwise (the outgoing edge
/// of each umbrella polygon); vertices are the points with 3 or more.
std::vector<std::vector<Index>> feature_vertices(const HalfEdges& H, const std::vector<std::vector<Index>>& umbrella,
                                                 BRep& b) {
  const Index np = static_cast<Index>(b.points.size());
  auto is_feature = [&](Index a, Index c) {
    return b.polygon_surface[H.poly_of(a, c)] != b.polygon_surface[H.poly_of(c, a)];
  };
  std::vector<std::vector<Index>> feature_nbrs(np);
  for (Index v = 0; v < np; ++v)
    for (Index f : umbrella[v]) {
      Index w = H.next_in(f, v);
      if (is_feature(v, w)) feature_nbrs[v].push_back(w);
    }
  b.point_vertex.assign(np, -1);
  for (Index v = 0; v < np; ++v)
    if (feature_nbrs[v].size() >= 3) {
      b.point_vertex[v] = static_cast<int>(b.vertices.size());
      b.vertices.push_back({v, {}});
    }
  return feature_nbrs;
}

/// Curves: feature edges walked from each vertex through 2-valent points (then the closed
/// curves without a vertex), with their surfaces and mean dihedral angle; each vertex's
/// curves in cyclic order and each surface's curves.
void trace_curves(const HalfEdges& H, const PolygonGeometry& G, const std::vector<std::vector<Index>>& feature_nbrs,
                  BRep& b) {
  const auto& points = b.points;
  const Index np = static_cast<Index>(points.size());
  std::map<std::pair<Index, Index>, int> edge_curve;  // undirected feature edge -> curve
  auto ekey = [](Index a, Index c) { return std::make_pair(std::min(a, c), std::max(a, c)); };
  auto trace = [&](Index start, Index second) {
    BRep::Curve k;
    int id = static_cast<int>(b.curves.size());
    k.points = {start};
    Index prev = start, cur = second;
    while (true) {
      edge_curve[ekey(prev, cur)] = id;
      k.points.push_back(cur);
      if (b.point_vertex[cur] >= 0 || cur == start) break;
      const auto& nb = feature_nbrs[cur];  // exactly two
      Index nxt = nb[0] == prev ? nb[1] : nb[0];
      prev = cur, cur = nxt;
    }
    return k;
  };
  auto finish = [&](BRep::Curve k) {
    Index p0 = k.points[0], p1 = k.points[1];
    k.surfaces = {b.polygon_surface[H.poly_of(p0, p1)], b.polygon_surface[H.poly_of(p1, p0)]};
    double len = 0, sum = 0;
    for (std::size_t i = 0; i + 1 < k.points.size(); ++i) {
      Index p = k.points[i], q = k.points[i + 1];
      Vec3 e = points[q] - points[p];
      const Vec3& n0 = G.normal[H.poly_of(p, q)];  // left
      const Vec3& n1 = G.normal[H.poly_of(q, p)];  // right
      double l = norm(e);
      double phi = std::atan2(dot(cross(n0, n1), e / l), dot(n0, n1)) * 180 / kPi;
      sum += (180 - phi) * l;
      len += l;
    }
    k.dihedral_deg = sum / len;
    k.convex = k.dihedral_deg < 180;
    b.curves.push_back(std::move(k));
  };
  for (auto& vx : b.vertices)
    for (Index w : feature_nbrs[vx.point])
      if (!edge_curve.count(ekey(vx.point, w))) {
        BRep::Curve k = trace(vx.point, w);
        k.vertices = {b.point_vertex[k.points.front()], b.point_vertex[k.points.back()]};
        finish(std::move(k));
      }
  for (Index v = 0; v < np; ++v)  // closed curves without a vertex
    for (Index w : feature_nbrs[v])
      if (!edge_curve.count(ekey(v, w))) {
        BRep::Curve k = trace(v, w);
        k.vertices = {-1, -1};
        finish(std::move(k));
      }
  for (auto& vx : b.vertices) {
    for (Index w : feature_nbrs[vx.point]) vx.curves.push_back(edge_curve.at(ekey(vx.point, w)));
    std::rotate(vx.curves.begin(), std::min_element(vx.curves.begin(), vx.curves.end()), vx.curves.end());
  }
  for (std::size_t c = 0; c < b.curves.size(); ++c)
    for (int s : b.curves[c].surfaces) {
      auto& sc = b.surfaces[s].curves;
      if (sc.empty() || sc.back() != static_cast<int>(c)) sc.push_back(static_cast<int>(c));
    }
}

}  // namespace

BRep build_brep(std::vector<Vec3> points, std::vector<std::vector<Index>> polygons,
                const std::string& source, const ModelOptions& opt, bool triangle_mesh,
                const std::vector<int>& polygon_tags) {
  const Fail fail{source};
  if (opt.circle_sectors != 4 && opt.circle_sectors != 8)
    fail("circle sectors must be 4 or 8, not " + std::to_string(opt.circle_sectors));
  if (polygons.empty()) fail("empty model (no faces)");
  const Index np = static_cast<Index>(points.size());
  const Index nf = static_cast<Index>(polygons.size());
  check_polygon_indices(polygons, np, fail);
  weld_points(points, polygons, opt, fail);
  const PolygonGeometry G = polygon_geometry(points, polygons, opt, fail);
  const HalfEdges H = closed_manifold(polygons, np, fail);
  std::vector<std::vector<Index>> incident;
  const std::vector<std::vector<Index>> umbrella = vertex_umbrellas(H, np, incident, fail);

  // CGAL: self-intersection, volume (orientation).
  const double diag = G.diag;
  double volume = detail::cgal_check_solid(points, polygons, source, opt.check_self_intersection);
  if (volume < 0) fail("faces are oriented inward (negative volume " + std::to_string(volume) + ")");
  if (!(volume > 1e-12 * diag * diag * diag)) fail("zero volume");

  BRep b;
  b.source = source;
  b.circle_sectors = opt.circle_sectors;
  b.eight_sector_curves = opt.eight_sector_curves;
  b.points = points;
  b.polygons = polygons;
  segment_surfaces(H, G, opt, triangle_mesh, polygon_tags, b);
  trace_curves(H, G, feature_vertices(H, umbrella, b), b);

  // Genus from the Euler characteristic of the closed polygon surface.
  Index used = 0;
  for (Index v = 0; v < np; ++v) used += !incident[v].empty();
  long chi = static_cast<long>(used) - static_cast<long>(H.uses.size()) + nf;
  b.genus = static_cast<int>((2 - chi) / 2);
  return b;
}

/// The centroid of the region a closed planar polygon bounds (normal n), by a fan from c0.
static Vec3 area_centroid(const std::vector<Vec3>& p, const Vec3& n, const Vec3& c0) {
  Vec3 sum{0, 0, 0};
  double area = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 &a = p[i], &c = p[(i + 1) % p.size()];
    const double w = 0.5 * dot(cross(a - c0, c - c0), n);
    sum += (a + c + c0) * (w / 3);
    area += w;
  }
  return std::abs(area) > 0 ? sum / area : c0;
}

/// The unit direction (normal to axis) of the longest straight run of the closed polyline p
/// (consecutive segments within 10^-6 rad of one direction), when it is 5 % of p's length or
/// more; else zero. A rounded rectangle's long side: the planes through its centroid are then
/// parallel to its sides, and each of the 4 runs between them holds one rounded corner
/// (ops/bends.hpp places the block node in it). A rounded box's sides and fillets are one
/// surface, so no planar surface gives that direction; the first point's did, at random
/// (0.62 refined for a 4 x 3 x 2 box with 0.6 fillets, its rim's block nodes off the corners).
static Vec3 longest_straight_run(const std::vector<Vec3>& p, const Vec3& axis) {
  const std::size_t n = p.size();
  if (n < 3) return {0, 0, 0};
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) total += norm(p[(i + 1) % n] - p[i]);
  Vec3 best{0, 0, 0};
  double best_len = 0.05 * total;
  for (std::size_t i = 0; i < n; ++i) {  // a run starting at segment i (the one before turns)
    const Vec3 d = p[(i + 1) % n] - p[i], before = p[i] - p[(i + n - 1) % n];
    if (!(norm(d) > 0) || (norm(before) > 0 && norm(cross(normalized(before), normalized(d))) < 1e-6 &&
                           dot(before, d) > 0))
      continue;
    double len = 0;
    std::size_t k = i;
    do {
      len += norm(p[(k + 1) % n] - p[k]);
      k = (k + 1) % n;
    } while (k != i && norm(p[(k + 1) % n] - p[k]) > 0 &&
             norm(cross(normalized(d), normalized(p[(k + 1) % n] - p[k]))) < 1e-6 && dot(d, p[(k + 1) % n] - p[k]) > 0);
    if (len > best_len) best_len = len, best = d;
  }
  if (!(norm(best) > 0)) return best;
  return normalized(best - axis * dot(best, axis));
}

/// Whether the closed planar loop p (its region's centroid c) is a stadium, long along one
/// of u, v (unit, in its plane): two straight sides along it, a radius r apart from the centre
/// line, joined by semicircles of radius r (within 1e-3 of r), the straight part r long or
/// more. Then that direction and the two semicircles' centres.
///
/// A slot's rim. Planes through the centroid alone (as for an ellipse) leave a block face from
/// the tip of a round end to the middle of a side: with a long straight part, step 5 places the
/// block corners by the mean of that run, near the round end, and the nodes on the wall across
/// the middle plane; the blocks at the round end could fold (1 of 309 random slots at seeds
/// 1-6; -0.57 after the block smoothing). The planes normal to the length through the two
/// centres give each round end two quarter arcs, as a circle's axial planes do (docs/models.md).
static bool stadium(const std::vector<Vec3>& p, const Vec3& c, const Vec3& u, const Vec3& v, Vec3& along,
                    std::array<Vec3, 2>& centres) {
  for (int k = 0; k < 2; ++k) {
    const Vec3 d = k == 0 ? u : v, w = k == 0 ? v : u;
    double lo = 1e300, hi = -1e300, wlo = 1e300, whi = -1e300;
    for (const Vec3& q : p) {
      lo = std::min(lo, dot(q - c, d)), hi = std::max(hi, dot(q - c, d));
      wlo = std::min(wlo, dot(q - c, w)), whi = std::max(whi, dot(q - c, w));
    }
    const double r = (whi - wlo) / 2, mid = (whi + wlo) / 2;
    if (!(r > 0) || hi - lo - 2 * r < r) continue;
    const Vec3 A = c + d * (lo + r) + w * mid, B = c + d * (hi - r) + w * mid;
    bool ok = true;
    for (const Vec3& q : p) {
      const double s = dot(q - c, d);
      const double off = s < lo + r ? norm(q - A) - r : s > hi - r ? norm(q - B) - r : std::abs(dot(q - c, w) - mid) - r;
      ok = ok && std::abs(off) <= 1e-3 * r;
    }
    if (!ok) continue;
    along = d;
    centres = {A, B};
    return true;
  }
  return false;
}

/// Whether the open curve k is an arc of a circle (its points on the circle through its ends
/// and middle point, within 1e-3 of the radius, turning one way) that turns over kWideArcDeg:
/// then its circle's centre, unit axis (turning positively about it), radius, turning in
/// degrees, and the radial direction at half of it.
static bool wide_arc(const BRep& b, const BRep::Curve& k, Vec3& centre, Vec3& axis, double& radius, double& deg,
                     Vec3& middle) {
  // Along an arc between two vertices the fun sheets alone leave a block face over about half
  // of it: the arch's tunnel (206 degrees) had block faces over 103 and 117 degrees, along a
  // layer 0.6 thick, and its refined mesh min scaled Jacobian 0.15. With the plane through the
  // arc's middle its faces span 48-109 degrees of thicker blocks: 0.95 (docs/models.md).
  // A semicircle (180 degrees, the half cylinder's rims) is left as it is.
  constexpr double kWideArcDeg = 190;
  const Vec3 a = b.points[k.points.front()], m = b.points[k.points[k.points.size() / 2]], e = b.points[k.points.back()];
  const Vec3 u = m - a, v = e - a, n = cross(u, v);
  const double nn = dot(n, n);
  if (!(nn > 0)) return false;
  centre = a + (cross(n, u) * dot(v, v) + cross(v, n) * dot(u, u)) / (2 * nn);  // circumcentre
  axis = normalized(n);
  radius = norm(a - centre);
  double turn = 0;
  for (std::size_t i = 0; i < k.points.size(); ++i) {
    const Vec3 p = b.points[k.points[i]];
    if (std::abs(norm(p - centre) - radius) > 1e-3 * radius || std::abs(dot(p - centre, axis)) > 1e-3 * radius)
      return false;
    if (i == 0) continue;
    const Vec3 r0 = b.points[k.points[i - 1]] - centre, r1 = p - centre;
    const double step = std::atan2(dot(cross(r0, r1), axis), dot(r0, r1));
    if (!(step > 0)) return false;  // turning back, or a repeated point
    turn += step;
  }
  deg = turn * 180 / std::numbers::pi;
  if (deg <= kWideArcDeg) return false;
  // The radial direction at half the turning: a rotated about the axis by turn/2.
  const Vec3 r = normalized(a - centre), s = cross(axis, r);
  middle = normalized(r * std::cos(turn / 2) + s * std::sin(turn / 2));
  return true;
}

/// Whether a plane through p with unit normal n is one of `planes` (within 1e-9 of scale).
static bool on_plane(const std::vector<BRep::AxialPlane>& planes, const Vec3& p, const Vec3& n, double scale) {
  for (const BRep::AxialPlane& o : planes)
    if (std::abs(std::abs(dot(o.normal, n)) - 1) < 1e-9 && std::abs(dot(o.normal, p - o.through[0])) < 1e-9 * scale)
      return true;
  return false;
}

/// Whether the open concave curve k is planar (within 1e-3 of its length) and its tangent
/// turns one way about the plane's normal, over kHalfTurnDeg in all (a semicircle, a half
/// ellipse): then that normal, the turning in degrees, and the point where half of it is
/// reached with the curve's unit direction there.
///
/// Along such a curve the surface's extension (Type 3, Sect. 3.2) bounds a region whose
/// section has two corners only, where the curve's ends meet the wall they stand on (gmds'
/// B45: a half-elliptic boss against a side face). A hex block needs four: step 5 left
/// interior edges in two blocks there (3 defects, 44 sheets kept). The plane normal to the
/// curve at its middle gives each half the corners (docs/classification.md).
static bool concave_half_turn(const BRep& b, const BRep::Curve& k, Vec3& axis, double& deg, Vec3& middle,
                              Vec3& direction) {
  constexpr double kHalfTurnDeg = 170;
  if (k.convex || k.vertices[0] < 0 || k.points.size() < 3) return false;
  std::vector<Vec3> p;
  for (Index i : k.points) p.push_back(b.points[i]);
  Vec3 n{0, 0, 0};  // Newell's normal of the curve closed by its chord
  double length = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    n += cross(p[i], p[(i + 1) % p.size()]);
    if (i + 1 < p.size()) length += norm(p[i + 1] - p[i]);
  }
  if (!(norm(n) > 0) || !(length > 0)) return false;
  axis = normalized(n);
  for (const Vec3& q : p)
    if (std::abs(dot(q - p[0], axis)) > 1e-3 * length) return false;
  std::vector<double> turned{0};  // the turning up to each segment
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const Vec3 d0 = p[i] - p[i - 1], d1 = p[i + 1] - p[i];
    const double step = std::atan2(dot(cross(d0, d1), axis), dot(d0, d1));
    if (!(step > 0)) return false;  // turning back, a straight part, or a repeated point
    turned.push_back(turned.back() + step);
  }
  // The chords turn a segment's angle less than the curve's tangents: half a step at each end.
  const double ends = 0.5 * (turned[1] + (turned.back() - turned[turned.size() - 2]));
  deg = (turned.back() + ends) * 180 / std::numbers::pi;
  if (deg <= kHalfTurnDeg) return false;
  // Where the chords' direction has turned half of their turning: a chord's midpoint (an odd
  // number of chords, symmetric), or the point between two chords, the direction turned there
  // by what is left of the half.
  const double half = turned.back() / 2, tiny = 1e-9 * turned.back();
  std::size_t j = 0;
  while (j + 1 < turned.size() && turned[j + 1] <= half + tiny) ++j;
  const Vec3 d = normalized(p[j + 1] - p[j]);
  if (half - turned[j] <= tiny) {
    middle = (p[j] + p[j + 1]) * 0.5;
    direction = d;
  } else {
    const double a = half - turned[j];
    middle = p[j + 1];
    direction = normalized(d * std::cos(a) + cross(axis, d) * std::sin(a));
  }
  return true;
}

std::vector<BRep::AxialPlane> find_axial_planes(const BRep& b) {
  std::vector<BRep::AxialPlane> out;
  if (b.points.empty()) return out;
  const double scale = bbox_diagonal(b.points);
  struct Axis {
    Vec3 centre, dir;
    double radius = 0;
    Vec3 first;  // a point of the first circle
    std::vector<Vec3> loop;  // the first curve's points (of a loop that is not a circle)
    std::vector<int> curves;
    double arc_deg = 0;  // of arcs: the first one's turning (its circle's radial direction
    Vec3 middle{};       // at half of it is `middle`); of circles 0
    bool round = true;   // a circle (not a slot's stadium or an ellipse)
  };
  std::vector<Axis> axes;
  for (std::size_t c = 0; c < b.curves.size(); ++c) {
    const BRep::Curve& k = b.curves[c];
    if (k.points.size() < 4) continue;
    if (k.vertices[0] >= 0) {  // an open curve: a wide arc?
      Axis a;
      if (!wide_arc(b, k, a.centre, a.dir, a.radius, a.arc_deg, a.middle)) {
        Vec3 axis, middle, direction;
        double deg = 0;
        if (concave_half_turn(b, k, axis, deg, middle, direction) && !on_plane(out, middle, direction, scale)) {
          const Vec3 inward = normalized(cross(axis, direction));
          const double len = norm(b.points[k.points.back()] - b.points[k.points.front()]);
          out.push_back({{middle, middle + axis * len, middle + inward * len}, direction, {static_cast<int>(c)}, {}, deg, true});
        }
        continue;
      }
      bool joined = false;
      for (Axis& o : axes)
        if (o.arc_deg > 0 && norm(cross(o.dir, a.dir)) < 1e-6 &&
            norm((a.centre - o.centre) - o.dir * dot(a.centre - o.centre, o.dir)) < 1e-6 * scale &&
            norm(cross(o.middle, a.middle)) < 1e-3) {
          o.curves.push_back(static_cast<int>(c));
          joined = true;
          break;
        }
      if (!joined) a.curves = {static_cast<int>(c)}, axes.push_back(a);
      continue;
    }
    // Centre, plane normal (Newell) and radii of the polyline: a circle when the points are
    // on one plane and at one distance from their centre, within 1e-3 of the radius.
    std::vector<Vec3> p;
    for (Index i : k.points) p.push_back(b.points[i]);
    if (norm(p.front() - p.back()) == 0) p.pop_back();
    Vec3 centre{0, 0, 0}, n{0, 0, 0};
    for (std::size_t i = 0; i < p.size(); ++i) {
      centre += p[i] / static_cast<double>(p.size());
      n += cross(p[i], p[(i + 1) % p.size()]);
    }
    if (!(norm(n) > 0)) continue;
    n = normalized(n);
    double rmin = 1e300, rmax = 0, off = 0;
    for (const Vec3& q : p) {
      const double r = norm(q - centre);
      rmin = std::min(rmin, r), rmax = std::max(rmax, r);
      off = std::max(off, std::abs(dot(q - centre, n)));
    }
    if (!(rmax > 0) || off > 1e-3 * rmax) continue;
    // Not a circle but planar (a slot's stadium, an ellipse): its axis runs through the
    // centroid of the region it bounds (the points' mean leans towards where they are dense).
    const bool round = rmax - rmin <= 1e-3 * rmax;
    if (!round) centre = area_centroid(p, n, centre);
    bool joined = false;  // coaxial with an earlier circle: one axis
    for (Axis& a : axes) {
      if (a.arc_deg > 0) continue;
      const Vec3 w = centre - a.centre;
      if (norm(cross(a.dir, n)) < 1e-6 && norm(w - a.dir * dot(w, a.dir)) < 1e-6 * scale) {
        a.curves.push_back(static_cast<int>(c));
        a.round = a.round && round;
        joined = true;
        break;
      }
    }
    if (!joined) axes.push_back({centre, n, rmax, p.front(), round ? std::vector<Vec3>{} : p, {static_cast<int>(c)}, 0, {}, round});
  }
  for (const Axis& a : axes) {
    if (a.arc_deg > 0) {  // an arc: one plane, through its middle
      const Vec3 normal = normalized(cross(a.dir, a.middle));
      out.push_back({{a.centre, a.centre + a.dir * a.radius, a.centre + a.middle * a.radius}, normal, a.curves, {},
                     a.arc_deg});
      continue;
    }
    Vec3 u{0, 0, 0};
    for (const auto& S : b.surfaces)
      if (S.planar && std::abs(dot(S.normal, a.dir)) < 1e-6) {
        u = normalized(S.normal - a.dir * dot(S.normal, a.dir));
        break;
      }
    if (!(norm(u) > 0) && !a.round) u = longest_straight_run(a.loop, a.dir);
    if (!(norm(u) > 0)) u = normalized((a.first - a.centre) - a.dir * dot(a.first - a.centre, a.dir));
    const Vec3 v = normalized(cross(a.dir, u));
    // Two planes, or four about a circle's axis (BRep::circle_sectors, docs/models.md): a block
    // face along the circle then turns 45 degrees, its sagitta 8 % of the radius, not 29 %.
    // Four with 8 sectors, or where one of the axis' circles is listed (BRep::eight_sector_curves).
    std::vector<Vec3> normals{u, v};
    const bool listed = std::any_of(a.curves.begin(), a.curves.end(), [&](int c) {
      return std::find(b.eight_sector_curves.begin(), b.eight_sector_curves.end(), c) != b.eight_sector_curves.end();
    });
    if ((b.circle_sectors == 8 || listed) && a.round) normals.push_back(normalized(u + v)), normals.push_back(normalized(u - v));
    Vec3 along;
    std::array<Vec3, 2> ends;
    if (!a.round && stadium(a.loop, a.centre, u, v, along, ends)) {  // a slot: the plane along it, one across each end
      const Vec3 across = normalized(cross(a.dir, along));
      out.push_back({{a.centre, a.centre + a.dir * a.radius, a.centre + along * a.radius}, across, a.curves, {}});
      for (const Vec3& e : ends)
        out.push_back({{e, e + a.dir * a.radius, e + across * a.radius}, along, a.curves, {}});
      continue;
    }
    for (const Vec3& normal : normals) {
      const Vec3 inplane = normalized(cross(normal, a.dir));
      out.push_back({{a.centre, a.centre + a.dir * a.radius, a.centre + inplane * a.radius}, normal, a.curves, {}});
    }
  }
  return out;
}

}  // namespace funsheet
