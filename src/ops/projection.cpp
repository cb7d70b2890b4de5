// The one CGAL translation unit of smoothing: AABB trees of triangles and segments.
#include "ops/projection.hpp"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <map>
#include <string>

#include "mesh/reference_hex.hpp"
#include "model/brep.hpp"
#include "model/cad.hpp"

namespace funsheet {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Triangle = K::Triangle_3;
using Segment = K::Segment_3;
using TriIt = std::vector<Triangle>::const_iterator;
using SegIt = std::vector<Segment>::const_iterator;
using TriTree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, TriIt>>>;
using SegTree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_segment_primitive<K, SegIt>>>;

Point P(const Vec3& v) { return {v.x, v.y, v.z}; }
Vec3 V(const Point& p) { return {p.x(), p.y(), p.z()}; }
Vec3 V(const K::Vector_3& p) { return {p.x(), p.y(), p.z()}; }

struct TriangleSet {
  std::vector<Triangle> triangles;
  std::unique_ptr<TriTree> tree;
};
struct SegmentSet {
  std::vector<Segment> segments;
  std::unique_ptr<SegTree> tree;
};

std::array<int, 2> pair_key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

}  // namespace

struct Projector::Impl {
  std::map<int, TriangleSet> surfaces;
  std::map<std::array<int, 2>, SegmentSet> curves;
  /// A CAD part's exact surfaces and curves: the closest points are theirs (the facets still
  /// give the normal and tangent there, and say which labels exist).
  std::shared_ptr<const CadGeometry> cad;
  /// Per surface of a CAD part: how far a point of its faces may lie from its facets (their
  /// chord error, from facet centroids, with a margin); computed on first use.
  mutable std::map<int, double> trim_slack;

  double slack_of(int label) const {
    auto [it, fresh] = trim_slack.try_emplace(label, 0.0);
    if (!fresh) return it->second;
    const auto& tris = surfaces.at(label).triangles;
    double worst = 0, size = 0;
    const size_t stride = std::max<size_t>(1, tris.size() / 200);
    for (size_t i = 0; i < tris.size(); i += stride) {
      const Vec3 c = V(CGAL::centroid(tris[i]));
      worst = std::max(worst, norm(cad->closest_on_surface(label, c) - c));
      size = std::max(size, std::sqrt(CGAL::to_double(tris[i].squared_area())));
    }
    it->second = 3 * worst + 1e-6 * size;
    return it->second;
  }

  void build() {
    for (auto& [id, s] : surfaces) {
      s.tree = std::make_unique<TriTree>(s.triangles.cbegin(), s.triangles.cend());
      s.tree->accelerate_distance_queries();
    }
    for (auto& [id, c] : curves) {
      c.tree = std::make_unique<SegTree>(c.segments.cbegin(), c.segments.cend());
      c.tree->accelerate_distance_queries();
    }
  }
  void add_triangle(int label, const Vec3& a, const Vec3& b, const Vec3& c) {
    Triangle t(P(a), P(b), P(c));
    if (!t.is_degenerate()) surfaces[label].triangles.push_back(t);
  }
  void add_segment(std::array<int, 2> key, const Vec3& a, const Vec3& b) {
    Segment s(P(a), P(b));
    if (!s.is_degenerate()) curves[key].segments.push_back(s);
  }
};

Projector::Projector(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Projector::Projector(Projector&&) noexcept = default;
Projector& Projector::operator=(Projector&&) noexcept = default;
Projector::~Projector() = default;

Projector Projector::from_mesh(const HexMesh& mesh, const Topology& topo,
                               const FaceLabels& labels) {
  auto impl = std::make_unique<Impl>();
  std::vector<std::vector<int>> edge_labels(topo.edges.size());
  for (Index f : topo.boundary_faces) {
    auto [h, lf] = topo.face_hexes[f][0];
    int s = labels.empty() ? kNoLabel : labels[h][lf];
    if (s < 0 || s >= kCutLabelBase) continue;
    const auto& q = topo.faces[f];
    impl->add_triangle(s, mesh.nodes[q[0]], mesh.nodes[q[1]], mesh.nodes[q[2]]);
    impl->add_triangle(s, mesh.nodes[q[0]], mesh.nodes[q[2]], mesh.nodes[q[3]]);
    for (int e : ref::face_edges(lf)) edge_labels[topo.hex_edges[h][e]].push_back(s);
  }
  // A boundary edge between two differently labelled quads lies on their curve.
  for (Index e = 0; e < topo.num_edges(); ++e) {
    const auto& l = edge_labels[e];
    if (l.size() == 2 && l[0] != l[1])
      impl->add_segment(pair_key(l[0], l[1]), mesh.nodes[topo.edges[e][0]],
                        mesh.nodes[topo.edges[e][1]]);
  }
  impl->build();
  return Projector(std::move(impl));
}

Projector Projector::from_brep(const BRep& model) {
  auto impl = std::make_unique<Impl>();
  for (int s = 0; s < static_cast<int>(model.surfaces.size()); ++s)
    for (Index poly : model.surfaces[s].polygons) {
      std::vector<Vec3> pts;
      for (Index i : model.polygons.at(poly)) pts.push_back(model.points.at(i));
      for (auto [a, b, c] : triangulate_polygon(pts, model.surfaces[s].normal))
        impl->add_triangle(s, pts[a], pts[b], pts[c]);
    }
  for (const auto& c : model.curves) {
    if (c.surfaces[0] < 0 || c.surfaces[1] < 0) continue;
    for (size_t i = 0; i + 1 < c.points.size(); ++i)
      impl->add_segment(pair_key(c.surfaces[0], c.surfaces[1]), model.points.at(c.points[i]),
                        model.points.at(c.points[i + 1]));
  }
  impl->cad = model.cad;
  impl->build();
  return Projector(std::move(impl));
}

bool Projector::has_surface(int label) const {
  auto it = impl_->surfaces.find(label);
  return it != impl_->surfaces.end() && !it->second.triangles.empty();
}

bool Projector::has_curve(int a, int b) const {
  auto it = impl_->curves.find(pair_key(a, b));
  return it != impl_->curves.end() && !it->second.segments.empty();
}

Vec3 Projector::project_to_surface(int label, const Vec3& p, Vec3* normal) const {
  auto it = impl_->surfaces.find(label);
  if (it == impl_->surfaces.end() || it->second.triangles.empty())
    throw Error("projection: no surface with label " + std::to_string(label));
  if (impl_->cad) {
    Vec3 q = impl_->cad->closest_on_surface(label, p);
    // The point of the untrimmed surface may lie outside the surface's faces (a planar face's
    // plane inside its hole): it is then farther from the surface's facets than their chord
    // error, and the facets' closest point, projected, is the faces' point instead.
    const Point f = it->second.tree->closest_point(P(q));
    if (norm(V(f) - q) > impl_->slack_of(label)) q = impl_->cad->closest_on_surface(label, V(f));
    if (normal) {
      auto [f, tri] = it->second.tree->closest_point_and_primitive(P(q));
      *normal = normalized(V(tri->supporting_plane().orthogonal_vector()));
    }
    return q;
  }
  auto [q, tri] = it->second.tree->closest_point_and_primitive(P(p));
  if (normal) *normal = normalized(V(tri->supporting_plane().orthogonal_vector()));
  return V(q);
}

Vec3 Projector::project_to_curve(int a, int b, const Vec3& p, Vec3* tangent) const {
  auto it = impl_->curves.find(pair_key(a, b));
  if (it == impl_->curves.end() || it->second.segments.empty())
    throw Error("projection: no curve between surfaces " + std::to_string(a) + " and " +
                std::to_string(b));
  Vec3 exact;
  if (impl_->cad && impl_->cad->closest_on_curve(a, b, p, exact)) {
    if (tangent) {
      auto [f, seg] = it->second.tree->closest_point_and_primitive(P(exact));
      *tangent = normalized(V(seg->to_vector()));
    }
    return exact;
  }
  auto [q, seg] = it->second.tree->closest_point_and_primitive(P(p));
  if (tangent) *tangent = normalized(V(seg->to_vector()));
  return V(q);
}

std::vector<std::array<int, 3>> triangulate_polygon(const std::vector<Vec3>& poly,
                                                    const Vec3& normal_in) {
  const int n = static_cast<int>(poly.size());
  if (n < 3) throw Error("polygon with " + std::to_string(n) + " points cannot be triangulated");
  // Plane frame (u, v, normal); Newell's normal when none is given.
  Vec3 nrm = normal_in;
  if (!(norm(nrm) > 0))
    for (int i = 0; i < n; ++i) nrm += cross(poly[i], poly[(i + 1) % n]);
  nrm = normalized(nrm);
  Vec3 u = std::abs(nrm.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  u = normalized(u - nrm * dot(u, nrm));
  Vec3 v = cross(nrm, u);
  std::vector<std::array<double, 2>> q(n);
  for (int i = 0; i < n; ++i) q[i] = {dot(poly[i], u), dot(poly[i], v)};
  auto orient = [&](int a, int b, int c) {
    return (q[b][0] - q[a][0]) * (q[c][1] - q[a][1]) - (q[b][1] - q[a][1]) * (q[c][0] - q[a][0]);
  };
  // Simple polygons only: no two non-adjacent sides may touch or cross.
  auto side_hits = [&](int a, int b, int c, int d) {
    double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
    return ((o1 > 0) != (o2 > 0) || o1 == 0 || o2 == 0) &&
           ((o3 > 0) != (o4 > 0) || o3 == 0 || o4 == 0) &&
           std::min(q[a][0], q[b][0]) <= std::max(q[c][0], q[d][0]) &&
           std::min(q[c][0], q[d][0]) <= std::max(q[a][0], q[b][0]) &&
           std::min(q[a][1], q[b][1]) <= std::max(q[c][1], q[d][1]) &&
           std::min(q[c][1], q[d][1]) <= std::max(q[a][1], q[b][1]);
  };
  for (int i = 0; i < n; ++i)
    for (int j = i + 2; j < n; ++j)
      if (!(i == 0 && j == n - 1) && side_hits(i, (i + 1) % n, j, (j + 1) % n))
        throw Error("polygon is not simple: sides " + std::to_string(i) + " and " +
                    std::to_string(j) + " cross or touch");
  std::vector<int> ring(n);
  for (int i = 0; i < n; ++i) ring[i] = i;
  double area = 0;
  for (int i = 0; i < n; ++i)
    area += q[i][0] * q[(i + 1) % n][1] - q[(i + 1) % n][0] * q[i][1];
  if (area < 0) std::reverse(ring.begin(), ring.end());  // counter-clockwise in (u, v)
  double scale = std::abs(area) + 1e-300, eps = 1e-12 * scale;

  std::vector<std::array<int, 3>> out;
  while (ring.size() > 3) {
    const int m = static_cast<int>(ring.size());
    bool clipped = false;
    for (int k = 0; k < m && !clipped; ++k) {
      int a = ring[(k + m - 1) % m], b = ring[k], c = ring[(k + 1) % m];
      double o = orient(a, b, c);
      if (std::abs(o) <= eps) {  // collinear tip: drop it, no triangle needed
        ring.erase(ring.begin() + k);
        clipped = true;
        break;
      }
      if (o < 0) continue;  // reflex
      bool empty = true;
      for (int j : ring) {
        if (j == a || j == b || j == c) continue;
        if (orient(a, b, j) >= -eps && orient(b, c, j) >= -eps && orient(c, a, j) >= -eps) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.push_back(area < 0 ? std::array<int, 3>{a, c, b} : std::array<int, 3>{a, b, c});
      ring.erase(ring.begin() + k);
      clipped = true;
    }
    if (!clipped) throw Error("polygon is not simple: it cannot be triangulated");
  }
  if (std::abs(orient(ring[0], ring[1], ring[2])) > eps)
    out.push_back(area < 0 ? std::array<int, 3>{ring[0], ring[2], ring[1]}
                           : std::array<int, 3>{ring[0], ring[1], ring[2]});
  return out;
}

}  // namespace funsheet
