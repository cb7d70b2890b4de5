// Geometric association (paper Def. 8): inferred from the boundary by a feature angle, taken
// from face labels, or computed by distance to a polyhedral BRep (Def. 7).
#include "fundamental/association.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "mesh/bbox.hpp"
#include "mesh/reference_hex.hpp"
#include "mesh/union_find.hpp"
#include "model/brep.hpp"
#include "model/cad.hpp"

namespace funsheet {

namespace {


/// The 4 edge ids of face f (through the first hex that has it).
std::array<Index, 4> face_edge_ids(const Topology& t, Index f) {
  const HexFace& hf = t.face_hexes[f][0];
  auto le = ref::face_edges(hf.local);
  return {t.hex_edges[hf.hex][le[0]], t.hex_edges[hf.hex][le[1]], t.hex_edges[hf.hex][le[2]],
          t.hex_edges[hf.hex][le[3]]};
}

/// The boundary edges (those of boundary faces) with, per edge, its boundary faces. Indexed
/// locally: local edge i is global edge `edges[i]` (ascending, so local order is global
/// order), its faces are `faces[i]`, as positions in topo.boundary_faces (ascending). Sized
/// by the boundary, not by the mesh.
struct BoundaryEdges {
  std::vector<Index> edges;
  Csr faces;
  Index size() const { return static_cast<Index>(edges.size()); }
  /// Local index of global edge e (which must be a boundary edge).
  Index local(Index e) const {
    return static_cast<Index>(std::lower_bound(edges.begin(), edges.end(), e) - edges.begin());
  }
};

BoundaryEdges boundary_edges(const Topology& t) {
  BoundaryEdges b;
  b.edges.reserve(4 * t.boundary_faces.size());
  for (Index f : t.boundary_faces)
    for (Index e : face_edge_ids(t, f))
      if (e != kNone) b.edges.push_back(e);  // kNone: a collapsed edge of a degenerate hex
  std::sort(b.edges.begin(), b.edges.end());
  b.edges.erase(std::unique(b.edges.begin(), b.edges.end()), b.edges.end());
  const Index nb = static_cast<Index>(t.boundary_faces.size());
  std::vector<std::array<Index, 4>> local(nb);
  for (Index i = 0; i < nb; ++i) {
    auto ids = face_edge_ids(t, t.boundary_faces[i]);
    for (int k = 0; k < 4; ++k) local[i][k] = ids[k] == kNone ? kNone : b.local(ids[k]);
  }
  Csr& c = b.faces;
  c.offsets.assign(b.edges.size() + 1, 0);
  for (const auto& l : local)
    for (Index e : l)
      if (e != kNone) ++c.offsets[e + 1];
  for (size_t i = 1; i < c.offsets.size(); ++i) c.offsets[i] += c.offsets[i - 1];
  c.items.resize(c.offsets.back());
  std::vector<Index> fill(c.offsets.begin(), c.offsets.end() - 1);
  for (Index i = 0; i < nb; ++i)
    for (Index e : local[i])
      if (e != kNone) c.items[fill[e]++] = i;
  return b;
}

/// The sorted distinct values of v (a handful).
template <class T>
void sort_unique(std::vector<T>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

Vec3 face_normal(const HexMesh& m, const Topology& t, Index f) {
  const auto& q = t.faces[f];
  Vec3 d1 = m.nodes[q[2]] - m.nodes[q[0]], d2 = m.nodes[q[3]] - m.nodes[q[1]];
  return normalized(cross(d1, d2));
}

Association derive_curves_and_vertices(const HexMesh& m, const Topology& t,
                                       std::vector<int> face_surface, int num_surfaces) {
  Association a;
  a.num_surfaces = num_surfaces;
  a.face_surface = std::move(face_surface);
  const Index ne = t.num_edges(), nn = m.num_nodes();
  // Only boundary edges and nodes can be on a curve or a vertex: the work below is indexed by
  // the boundary (local ids, in the order of the global ones), not by the mesh.
  const BoundaryEdges be = boundary_edges(t);
  const Index nbe = be.size();

  // Curve edges: boundary edges whose boundary quads lie on >= 2 different surfaces. The key
  // is the sorted surface pair (for a non-manifold edge, its two smallest surfaces).
  std::vector<std::array<int, 2>> edge_pair(nbe, {-1, -1});
  std::vector<char> is_curve_edge(nbe, 0);
  std::vector<int> s;
  for (Index i = 0; i < nbe; ++i) {
    s.clear();
    for (Index p : be.faces[i]) {
      int x = a.face_surface[t.boundary_faces[p]];
      if (x >= 0) s.push_back(x);
    }
    sort_unique(s);
    if (s.size() >= 2) {
      is_curve_edge[i] = 1;
      edge_pair[i] = {s[0], s[1]};
    }
  }

  // Boundary nodes (ascending), and per boundary node its surfaces and its curve edges.
  std::vector<Index> bnodes;
  bnodes.reserve(4 * t.boundary_faces.size());
  for (Index f : t.boundary_faces)
    for (Index n : t.faces[f]) bnodes.push_back(n);
  sort_unique(bnodes);
  const Index nbn = static_cast<Index>(bnodes.size());
  auto node_local = [&](Index n) {
    return static_cast<Index>(std::lower_bound(bnodes.begin(), bnodes.end(), n) - bnodes.begin());
  };
  Csr node_surfaces;  // surface ids (repeats included) per boundary node
  {
    std::vector<std::pair<Index, int>> ns;
    ns.reserve(4 * t.boundary_faces.size());
    for (Index f : t.boundary_faces)
      if (a.face_surface[f] >= 0)
        for (Index n : t.faces[f]) ns.emplace_back(node_local(n), a.face_surface[f]);
    node_surfaces.offsets.assign(nbn + 1, 0);
    for (const auto& x : ns) ++node_surfaces.offsets[x.first + 1];
    for (Index i = 1; i <= nbn; ++i) node_surfaces.offsets[i] += node_surfaces.offsets[i - 1];
    node_surfaces.items.resize(ns.size());
    std::vector<Index> fill(node_surfaces.offsets.begin(), node_surfaces.offsets.end() - 1);
    for (const auto& x : ns) node_surfaces.items[fill[x.first]++] = x.second;
  }
  // Per boundary node, its curve edges (local ids, ascending), at most 2 kept plus a count.
  std::vector<std::array<Index, 2>> node_ce(nbn, {kNone, kNone});
  std::vector<Index> node_ce_count(nbn, 0);
  for (Index i = 0; i < nbe; ++i)
    if (is_curve_edge[i])
      for (Index n : t.edges[be.edges[i]]) {
        Index l = node_local(n);
        if (node_ce_count[l] < 2) node_ce[l][node_ce_count[l]] = i;
        ++node_ce_count[l];
      }

  // Vertices: >= 3 surfaces at the node, or curve edges ending/branching there, or two curve
  // edges of different surface pairs meeting there.
  a.node_vertex.assign(nn, -1);
  std::vector<char> is_vertex(nbn, 0);
  std::vector<int> row;
  for (Index l = 0; l < nbn; ++l) {
    auto r = node_surfaces[l];
    row.assign(r.begin(), r.end());
    sort_unique(row);
    const Index ce = node_ce_count[l];
    bool vertex = row.size() >= 3 || (ce != 0 && ce != 2) ||
                  (ce == 2 && edge_pair[node_ce[l][0]] != edge_pair[node_ce[l][1]]);
    if (vertex) {
      a.node_vertex[bnodes[l]] = a.num_vertices++;
      is_vertex[l] = 1;
    }
  }

  // Curves: curve edges joined through non-vertex nodes (exactly two curve edges there).
  UnionFind uf(nbe);
  for (Index l = 0; l < nbn; ++l)
    if (!is_vertex[l] && node_ce_count[l] == 2) uf.join(node_ce[l][0], node_ce[l][1]);
  a.edge_curve.assign(ne, -1);
  std::vector<int> root_curve(nbe, -1);
  for (Index i = 0; i < nbe; ++i) {
    if (!is_curve_edge[i]) continue;
    Index r = uf.find(i);
    if (root_curve[r] < 0) {
      root_curve[r] = a.num_curves();
      a.curve_surfaces.push_back(edge_pair[i]);
    }
    a.edge_curve[be.edges[i]] = root_curve[r];
  }
  return a;
}

Association infer_association(const HexMesh& m, const Topology& t, double feature_angle_deg) {
  if (!(feature_angle_deg > 0 && feature_angle_deg <= 180))
    throw Error("feature angle " + std::to_string(feature_angle_deg) +
                " is out of range: it must be in (0, 180] degrees");
  const double cos_limit = std::cos(feature_angle_deg * M_PI / 180.0);
  const Index nf = t.num_faces(), nb = static_cast<Index>(t.boundary_faces.size());
  // Indexed by position in boundary_faces (ascending face ids).
  std::vector<Vec3> normal(nb);
  for (Index i = 0; i < nb; ++i) normal[i] = face_normal(m, t, t.boundary_faces[i]);
  const BoundaryEdges be = boundary_edges(t);
  UnionFind uf(nb);
  for (Index i = 0; i < be.size(); ++i) {
    auto fs = be.faces[i];
    // Join across a manifold boundary edge when the normals differ by less than the angle
    // (strictly: a 90-degree box edge with feature angle 90 stays a curve).
    if (fs.size() == 2 && dot(normal[fs[0]], normal[fs[1]]) > cos_limit) uf.join(fs[0], fs[1]);
  }
  std::vector<int> face_surface(nf, -1), root_id(nb, -1);
  int ns = 0;
  for (Index i = 0; i < nb; ++i) {  // boundary_faces ascending: ids by smallest face
    Index r = uf.find(i);
    if (root_id[r] < 0) root_id[r] = ns++;
    face_surface[t.boundary_faces[i]] = root_id[r];
  }
  return derive_curves_and_vertices(m, t, std::move(face_surface), ns);
}

Association association_from_labels(const HexMesh& m, const Topology& t, const FaceLabels& labels) {
  if (labels.size() != m.hexes.size())
    throw Error("face labels: " + std::to_string(labels.size()) + " rows for " +
                std::to_string(m.hexes.size()) + " hexes");
  std::vector<int> face_surface(t.num_faces(), -1);
  int ns = 0;
  std::vector<Index> unlabelled;
  for (Index f : t.boundary_faces) {
    const HexFace& hf = t.face_hexes[f][0];
    int l = labels[hf.hex][hf.local];
    // Cut labels (>= kCutLabelBase) mark interior cut surfaces; on the boundary they are not
    // model surfaces, so they do not take part in the association.
    if (l >= 0 && l < kCutLabelBase) {
      face_surface[f] = l;
      ns = std::max(ns, l + 1);
    } else {
      unlabelled.push_back(f);
    }
  }
  Association a = derive_curves_and_vertices(m, t, std::move(face_surface), ns);
  a.unassociated_faces = std::move(unlabelled);
  if (!a.unassociated_faces.empty())
    a.warnings.push_back(std::to_string(a.unassociated_faces.size()) +
                         " boundary faces carry no surface label (first: face " +
                         std::to_string(a.unassociated_faces[0]) + ")");
  return a;
}

// ---- (b) association by distance to a polyhedral model ----

namespace {

struct Polygon3 {
  std::vector<Vec3> p;
  Vec3 n;        // unit normal (Newell)
  Vec3 lo, hi;   // bounding box
};

Polygon3 make_polygon(const BRep& g, const std::vector<Index>& ids) {
  Polygon3 q;
  for (Index i : ids) q.p.push_back(g.points[i]);
  Vec3 n{0, 0, 0};
  for (size_t i = 0; i < q.p.size(); ++i) n += cross(q.p[i], q.p[(i + 1) % q.p.size()]);
  q.n = normalized(n);
  q.lo = q.hi = q.p[0];
  for (const Vec3& x : q.p) {
    q.lo = {std::min(q.lo.x, x.x), std::min(q.lo.y, x.y), std::min(q.lo.z, x.z)};
    q.hi = {std::max(q.hi.x, x.x), std::max(q.hi.y, x.y), std::max(q.hi.z, x.z)};
  }
  return q;
}

double segment_distance(const Vec3& x, const Vec3& a, const Vec3& b) {
  Vec3 d = b - a;
  double l2 = dot(d, d);
  double s = l2 > 0 ? std::clamp(dot(x - a, d) / l2, 0.0, 1.0) : 0.0;
  return norm(x - (a + d * s));
}

/// Distance from x to a planar polygon: to its plane when the projection falls inside
/// (even-odd rule in the plane), else to its border.
double polygon_distance(const Vec3& x, const Polygon3& q) {
  double border = 1e300;
  for (size_t i = 0; i < q.p.size(); ++i)
    border = std::min(border, segment_distance(x, q.p[i], q.p[(i + 1) % q.p.size()]));
  // 2D projection dropping the dominant normal axis.
  int ax = 0;
  double best = std::abs(q.n.x);
  if (std::abs(q.n.y) > best) { ax = 1; best = std::abs(q.n.y); }
  if (std::abs(q.n.z) > best) ax = 2;
  auto uv = [&](const Vec3& v) {
    return ax == 0 ? std::array{v.y, v.z} : ax == 1 ? std::array{v.z, v.x} : std::array{v.x, v.y};
  };
  auto X = uv(x);
  bool inside = false;
  for (size_t i = 0, j = q.p.size() - 1; i < q.p.size(); j = i++) {
    auto A = uv(q.p[i]), B = uv(q.p[j]);
    if ((A[1] > X[1]) != (B[1] > X[1]) &&
        X[0] < (B[0] - A[0]) * (X[1] - A[1]) / (B[1] - A[1]) + A[0])
      inside = !inside;
  }
  if (inside) return std::min(border, std::abs(dot(x - q.p[0], q.n)));
  return border;
}

bool near_box(const Vec3& x, const Polygon3& q, double tol) {
  return x.x >= q.lo.x - tol && x.x <= q.hi.x + tol && x.y >= q.lo.y - tol &&
         x.y <= q.hi.y + tol && x.z >= q.lo.z - tol && x.z <= q.hi.z + tol;
}

}  // namespace

namespace {

// The chord allowance: a face (edge) is on a surface (curve) when its centroid (midpoint) is
// within max(tol, kChord x the face's longer diagonal (the edge's length)). On a plane the
// centroid of a face whose nodes lie on it is on it too; on a curved surface a face is a chord,
// and its centroid is off the surface by up to r (1 - cos(a/2)) for an arc a of radius r (a
// coarse block face spans 90 degrees of a cylinder: 0.29 r, 0.21 of its diagonal r sqrt 2).
// kChord = 0.3 admits arcs up to about 120 degrees, and rejects a face whose nodes lie on a
// surface but which cuts across it (its centroid off by about half its size).
constexpr double kChord = 0.3;

/// Distances from points to the model's surfaces and curves. A CAD model's polygons are Gmsh's
/// facets of its curved faces, off the exact surface by their sagitta (model/cad.hpp: 16 per
/// full turn, 2 % of a radius), while a mesh's nodes lie on the exact surface (projected
/// there): distances are the exact ones (Gmsh's closest points), the facets only preselecting
/// within a slack of 5 % of the diagonal.
struct ModelDistance {
  const BRep& g;
  std::vector<Polygon3> poly;
  const CadGeometry* cad;
  double slack;
  ModelDistance(const BRep& model, double diagonal) : g(model), cad(model.cad.get()), slack(cad ? 0.05 * diagonal : 0) {
    for (const auto& ids : g.polygons) poly.push_back(make_polygon(g, ids));
  }
  /// The distance from x to surface s, when it is at most `within` (else 1e300 or more).
  double to_surface(const Vec3& x, int s, double within) const {
    double d = 1e300;
    for (Index p : g.surfaces[s].polygons)
      if (near_box(x, poly[p], within + slack)) d = std::min(d, polygon_distance(x, poly[p]));
    if (cad && d <= within + slack) d = norm(x - cad->closest_on_surface(s, x));
    return d;
  }
  /// Whether x is within `within` of curve c (its polyline, or the exact CAD edge).
  bool on_curve(const Vec3& x, std::size_t c, double within) const {
    const auto& k = g.curves[c];
    double d = 1e300;
    for (size_t i = 0; i + 1 < k.points.size(); ++i)
      d = std::min(d, segment_distance(x, g.points[k.points[i]], g.points[k.points[i + 1]]));
    Vec3 o;
    if (cad && d <= within + slack && cad->closest_on_curve(k.surfaces[0], k.surfaces[1], x, o)) d = norm(x - o);
    return d <= within;
  }
};

/// Faces: the surface nearest to the face's centroid among those within tol of all four nodes
/// and within the chord allowance of the centroid. Fills a.face_surface and
/// a.unassociated_faces; `used` marks the surfaces that got a face.
void faces_on_surfaces(const HexMesh& m, const Topology& t, const ModelDistance& md, double tol, Association& a,
                       std::vector<char>& used) {
  const int ns = static_cast<int>(md.g.surfaces.size());
  a.face_surface.assign(t.num_faces(), -1);
  for (Index f : t.boundary_faces) {
    const auto& q = t.faces[f];
    const Vec3 c = (m.nodes[q[0]] + m.nodes[q[1]] + m.nodes[q[2]] + m.nodes[q[3]]) / 4.0;
    const double chord = std::max(tol, kChord * std::max(norm(m.nodes[q[2]] - m.nodes[q[0]]), norm(m.nodes[q[3]] - m.nodes[q[1]])));
    int best = -1;
    double best_d = 1e300;
    for (int s = 0; s < ns; ++s) {
      const double d = md.to_surface(c, s, chord);
      if (d > chord || d >= best_d) continue;
      bool all = true;
      for (Index n : q) all = all && md.to_surface(m.nodes[n], s, tol) <= tol;
      if (all) best = s, best_d = d;
    }
    a.face_surface[f] = best;
    if (best < 0) a.unassociated_faces.push_back(f);
    else used[best] = 1;
  }
}

/// Edges: a boundary edge between faces of the curve's two surfaces, lying on the curve within
/// tol (its two nodes) and within the chord allowance (its midpoint). Fills a.edge_curve;
/// `used` marks the curves that got an edge.
void edges_on_curves(const HexMesh& m, const Topology& t, const ModelDistance& md, double tol, Association& a,
                     std::vector<char>& used) {
  const BoundaryEdges be = boundary_edges(t);
  a.edge_curve.assign(t.num_edges(), -1);
  for (Index i = 0; i < be.size(); ++i) {
    const Index e = be.edges[i];
    std::vector<int> s;
    for (Index p : be.faces[i]) s.push_back(a.face_surface[t.boundary_faces[p]]);
    const Vec3 &p = m.nodes[t.edges[e][0]], &q = m.nodes[t.edges[e][1]];
    const Vec3 mid = (p + q) / 2.0;
    const double chord = std::max(tol, kChord * norm(q - p));  // as for faces: an edge is a chord of a curved curve
    for (size_t c = 0; c < md.g.curves.size(); ++c) {
      const auto& k = md.g.curves[c];
      const bool sides = std::find(s.begin(), s.end(), k.surfaces[0]) != s.end() &&
                         std::find(s.begin(), s.end(), k.surfaces[1]) != s.end();
      if (sides && md.on_curve(p, c, tol) && md.on_curve(q, c, tol) && md.on_curve(mid, c, chord)) {
        a.edge_curve[e] = static_cast<int>(c);
        used[c] = 1;
        break;
      }
    }
  }
}

/// Nodes: a boundary node within tol of a model vertex (a vertex matched twice is warned
/// about). Fills a.node_vertex; `used` marks the vertices that got a node.
void nodes_on_vertices(const HexMesh& m, const Topology& t, const BRep& g, double tol, const std::string& src,
                       Association& a, std::vector<char>& used) {
  a.node_vertex.assign(m.num_nodes(), -1);
  for (Index n = 0; n < m.num_nodes(); ++n) {
    if (!t.is_boundary_node[n]) continue;
    for (size_t v = 0; v < g.vertices.size(); ++v)
      if (norm(m.nodes[n] - g.points[g.vertices[v].point]) <= tol) {
        if (used[v])
          a.warnings.push_back(src + ": vertex " + std::to_string(v) + " is matched by more than one mesh node (also node " +
                               std::to_string(n) + ")");
        a.node_vertex[n] = static_cast<int>(v);
        used[v] = 1;
        break;
      }
  }
}

/// The warnings for what has no mesh entity: unassociated faces, and each surface, curve and
/// vertex with no face, edge or node on it.
void warn_unmatched(const std::string& src, double tol, const std::vector<char>& surfaces, const std::vector<char>& curves,
                    const std::vector<char>& vertices, Association& a) {
  if (!a.unassociated_faces.empty())
    a.warnings.push_back(src + ": " + std::to_string(a.unassociated_faces.size()) +
                         " boundary faces lie on no model surface within " + std::to_string(tol) + " (first: face " +
                         std::to_string(a.unassociated_faces[0]) + ")");
  for (size_t s = 0; s < surfaces.size(); ++s)
    if (!surfaces[s]) a.warnings.push_back(src + ": surface " + std::to_string(s) + " has no mesh face on it");
  for (size_t c = 0; c < curves.size(); ++c)
    if (!curves[c]) a.warnings.push_back(src + ": curve " + std::to_string(c) + " has no mesh edge on it");
  for (size_t v = 0; v < vertices.size(); ++v)
    if (!vertices[v]) a.warnings.push_back(src + ": vertex " + std::to_string(v) + " has no mesh node on it");
}

}  // namespace

Association associate_with_model(const HexMesh& m, const Topology& t, const BRep& g, double tol) {
  const std::string src = g.source.empty() ? "model" : g.source;
  if (g.surfaces.empty()) throw Error(src + ": the model has no surfaces");
  const double diagonal = bbox_diagonal(g.points);
  if (tol <= 0) tol = 1e-3 * diagonal;
  const ModelDistance md(g, diagonal);
  Association a;
  a.num_surfaces = static_cast<int>(g.surfaces.size());
  for (const auto& c : g.curves) a.curve_surfaces.push_back(c.surfaces);
  a.num_vertices = static_cast<int>(g.vertices.size());
  std::vector<char> surface_used(g.surfaces.size(), 0), curve_used(g.curves.size(), 0), vertex_used(g.vertices.size(), 0);
  faces_on_surfaces(m, t, md, tol, a, surface_used);
  edges_on_curves(m, t, md, tol, a, curve_used);
  nodes_on_vertices(m, t, g, tol, src, a, vertex_used);
  warn_unmatched(src, tol, surface_used, curve_used, vertex_used, a);
  return a;
}

std::vector<NodeEntity> node_entities(const HexMesh& m, const Topology& t, const Association& a) {
  std::vector<NodeEntity> out(m.num_nodes());
  for (Index f : t.boundary_faces)
    if (a.face_surface[f] >= 0)
      for (Index n : t.faces[f]) out[n] = {2, a.face_surface[f]};
  for (Index e = 0; e < t.num_edges(); ++e)
    if (a.edge_curve[e] >= 0)
      for (Index n : t.edges[e]) out[n] = {1, a.edge_curve[e]};
  for (Index n = 0; n < m.num_nodes(); ++n)
    if (a.node_vertex[n] >= 0) out[n] = {0, a.node_vertex[n]};
  return out;
}

}  // namespace funsheet
