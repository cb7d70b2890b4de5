// Defs. 5-6 (mesh surfaces and lines), 7-8 (geometric model and association): the
// association inferred from the boundary, from labels and from a polyhedral model.
#include <gtest/gtest.h>

#include "figures.hpp"
#include "fundamental/mesh_entities.hpp"
#include "model/brep.hpp"

using namespace funsheet;
using namespace funsheet::test;

namespace {
// A 2x2x1 grid whose top centre node is raised to z = 2: the 4 top quads tilt away from
// each other (normals (-+1, -+1, 2)/sqrt(6), 48 degrees apart; 66 degrees to the sides).
HexMesh raised_centre() {
  HexMesh m = box_grid(2, 2, 1, {2, 2, 1});
  GridIds id{2, 2, 1};
  m.nodes[id.node(1, 1, 1)].z = 2;
  return m;
}
std::vector<Index> top_faces(const HexMesh& m, const Topology& t, double z) {
  std::vector<Index> out;
  for (Index f : t.boundary_faces) {
    bool on = true;
    for (Index n : t.faces[f]) on = on && m.nodes[n].z == z;
    if (on) out.push_back(f);
  }
  return out;
}
Index face_with_centroid(const HexMesh& m, const Topology& t, Vec3 c) {
  for (Index f = 0; f < t.num_faces(); ++f) {
    Vec3 s{0, 0, 0};
    for (Index n : t.faces[f]) s += m.nodes[n];
    if (norm(s / 4.0 - c) < 1e-9) return f;
  }
  return kNone;
}
}  // namespace

// Box grid: 6 surfaces (faces of one side share a normal, sides are 90 degrees apart),
// 12 curves (4 along each axis, with nx, ny or nz edges), 8 vertices (3 surfaces meet).
// Every surface is a mesh surface (Def. 5), every curve a mesh line (Def. 6).
TEST(Def5_8_Association, BoxGridInferred) {
  auto c = check_inferred(box_grid(2, 3, 4));
  const Association& a = c->assoc;
  EXPECT_EQ(a.num_surfaces, 6);
  EXPECT_EQ(a.num_curves(), 12);
  EXPECT_EQ(a.num_vertices, 8);
  std::multiset<size_t> curve_lengths, surface_sizes;
  for (int s = 0; s < 6; ++s) {
    auto f = surface_faces(a, s);
    surface_sizes.insert(f.size());
    EXPECT_TRUE(check_mesh_surface(c->topo, f).ok) << check_mesh_surface(c->topo, f).reason;
  }
  for (int k = 0; k < 12; ++k) {
    auto e = curve_edges(a, k);
    curve_lengths.insert(e.size());
    EXPECT_TRUE(check_mesh_line(c->topo, e).ok);
    EXPECT_NE(a.curve_surfaces[k][0], a.curve_surfaces[k][1]);
  }
  EXPECT_EQ(surface_sizes, (std::multiset<size_t>{6, 6, 8, 8, 12, 12}));  // 2x3, 2x4, 3x4
  EXPECT_EQ(curve_lengths, (std::multiset<size_t>{2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4}));
  GridIds id{2, 3, 4};
  for (int i : {0, 2})
    for (int j : {0, 3})
      for (int k : {0, 4}) EXPECT_GE(a.node_vertex[id.node(i, j, k)], 0);
  // Node entities: a corner is a vertex, an edge midpoint on a curve, a face centre on a
  // surface, an inside node in the volume.
  auto ent = node_entities(c->mesh, c->topo, a);
  EXPECT_EQ(ent[id.node(0, 0, 0)].dim, 0);
  EXPECT_EQ(ent[id.node(1, 0, 0)].dim, 1);
  EXPECT_EQ(ent[id.node(1, 1, 0)].dim, 2);
  EXPECT_EQ(ent[id.node(1, 1, 1)].dim, 3);
}

// Extruded L (cells (0,0), (1,0), (0,1)): 8 surfaces (bottom, top, 6 sides of the L),
// 6 + 6 curves around bottom and top plus 6 vertical ones = 18, 12 vertices
// (V - E + F = 12 - 18 + 8 = 2).
TEST(Def5_8_Association, LShapeInferred) {
  auto c = check_inferred(l_shape(1));
  EXPECT_EQ(c->assoc.num_surfaces, 8);
  EXPECT_EQ(c->assoc.num_curves(), 18);
  EXPECT_EQ(c->assoc.num_vertices, 12);
}

// The feature angle decides: the raised-centre grid's 4 top quads are 48 degrees apart.
// At 30 degrees they are 4 surfaces meeting at a 4-valent vertex (4 + 4 sides + bottom = 9
// surfaces); at 60 degrees they form one surface (6 surfaces) and the centre is no vertex.
TEST(Def5_8_Association, FeatureAngleGroupsQuads) {
  HexMesh m = raised_centre();
  Topology t = build_topology(m);
  GridIds id{2, 2, 1};
  Association a30 = infer_association(m, t, 30);
  EXPECT_EQ(a30.num_surfaces, 9);
  EXPECT_GE(a30.node_vertex[id.node(1, 1, 1)], 0);
  Association a60 = infer_association(m, t, 60);
  EXPECT_EQ(a60.num_surfaces, 6);
  EXPECT_EQ(a60.node_vertex[id.node(1, 1, 1)], -1);
  EXPECT_THROW(infer_association(m, t, 0), Error);
  EXPECT_THROW(infer_association(m, t, 200), Error);
}

// Labels: one label on the whole boundary of a box = one smooth surface (a sphere, say):
// no curve, no vertex. A cut label on an interior face is not a model surface.
TEST(Def5_8_Association, FromLabels) {
  HexMesh m = box_grid(2, 2, 2);
  FaceLabels l = label_whole_boundary(m, 0);
  l[0][1] = kCutLabelBase;  // interior face x = 1 of hex 0 (and of hex 1, by convention)
  l[1][0] = kCutLabelBase;
  Topology t = build_topology(m);
  Association a = association_from_labels(m, t, l);
  EXPECT_EQ(a.num_surfaces, 1);
  EXPECT_EQ(a.num_curves(), 0);
  EXPECT_EQ(a.num_vertices, 0);
  EXPECT_TRUE(a.unassociated_faces.empty());
  EXPECT_EQ(a.face_surface[t.hex_faces[0][1]], -1);
  // Two labels splitting the bottom z = 0 (label 1) from the rest (label 0): one closed
  // curve around the bottom, without vertex (only 2 surfaces anywhere).
  for (Index f : t.boundary_faces) {
    bool bottom = true;
    for (Index n : t.faces[f]) bottom = bottom && m.nodes[n].z == 0;
    if (bottom) l[t.face_hexes[f][0].hex][t.face_hexes[f][0].local] = 1;
  }
  Association b = association_from_labels(m, t, l);
  EXPECT_EQ(b.num_surfaces, 2);
  ASSERT_EQ(b.num_curves(), 1);
  EXPECT_EQ(b.num_vertices, 0);
  EXPECT_EQ(curve_edges(b, 0).size(), 8u);  // the square of side 2 edges around z = 0
  EXPECT_TRUE(check_mesh_line(t, curve_edges(b, 0)).ok);
}

namespace {
/// The unit cube [0,1]^3 as a BRep built by hand (Def. 7): 6 planar surfaces, 12 curves,
/// 8 vertices.
BRep unit_cube_brep() {
  BRep g;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) g.points.push_back({double(i), double(j), double(k)});
  auto P = [](int i, int j, int k) { return static_cast<Index>(k * 4 + j * 2 + i); };
  g.polygons = {{P(0, 0, 0), P(0, 0, 1), P(0, 1, 1), P(0, 1, 0)},   // x = 0
                {P(1, 0, 0), P(1, 1, 0), P(1, 1, 1), P(1, 0, 1)},   // x = 1
                {P(0, 0, 0), P(1, 0, 0), P(1, 0, 1), P(0, 0, 1)},   // y = 0
                {P(0, 1, 0), P(0, 1, 1), P(1, 1, 1), P(1, 1, 0)},   // y = 1
                {P(0, 0, 0), P(0, 1, 0), P(1, 1, 0), P(1, 0, 0)},   // z = 0
                {P(0, 0, 1), P(1, 0, 1), P(1, 1, 1), P(0, 1, 1)}};  // z = 1
  const Vec3 n[6] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
  for (int s = 0; s < 6; ++s) {
    g.polygon_surface.push_back(s);
    BRep::Surface S;
    S.polygons = {s};
    S.normal = n[s];
    S.offset = s % 2;
    g.surfaces.push_back(S);
  }
  // Curves: the 12 cube edges, between the two surfaces whose polygons contain both ends.
  for (int a = 0; a < 8; ++a)
    for (int b = a + 1; b < 8; ++b) {
      Vec3 d = g.points[b] - g.points[a];
      if (std::abs(d.x) + std::abs(d.y) + std::abs(d.z) != 1) continue;
      BRep::Curve c;
      int k = 0;
      for (int s = 0; s < 6; ++s) {
        auto& p = g.polygons[s];
        if (std::count(p.begin(), p.end(), a) && std::count(p.begin(), p.end(), b)) c.surfaces[k++] = s;
      }
      c.points = {a, b};
      g.curves.push_back(c);
    }
  for (int v = 0; v < 8; ++v) g.vertices.push_back({v, {}});
  g.source = "unit_cube";
  return g;
}
}  // namespace

// Def. 8 by distance to a model: a 2x2x2 grid of the unit cube associates every boundary
// face with the cube's face plane it lies on, 2 edges with each of the 12 curves, and the
// 8 corner nodes with the 8 vertices. The grid scaled by 1.1 lies off the model: no face is
// associated and the reason is reported.
TEST(Def5_8_Association, FromModelByDistance) {
  BRep g = unit_cube_brep();
  ASSERT_EQ(g.curves.size(), 12u);
  HexMesh m = box_grid(2, 2, 2);
  Topology t = build_topology(m);
  Association a = associate_with_model(m, t, g);
  EXPECT_TRUE(a.unassociated_faces.empty());
  EXPECT_TRUE(a.warnings.empty()) << a.warnings[0];
  for (Index f : t.boundary_faces) {
    int s = a.face_surface[f];
    ASSERT_GE(s, 0);
    for (Index n : t.faces[f]) EXPECT_EQ(m.nodes[n][s / 2], double(s % 2));
  }
  for (int c = 0; c < 12; ++c) EXPECT_EQ(curve_edges(a, c).size(), 2u);
  int vertices = 0;
  for (Index n = 0; n < m.num_nodes(); ++n) vertices += a.node_vertex[n] >= 0;
  EXPECT_EQ(vertices, 8);
  // The checker on this association: the 2x2x2 grid is fundamental (as with the inferred one).
  Sheets s = primal_sheets(m, t);
  Chords k = primal_chords(m, t, s);
  MeshOnModel mm(m, t, s, k, a);
  EXPECT_TRUE(is_fundamental(mm).fundamental);

  HexMesh big = box_grid(2, 2, 2, {1.1, 1.1, 1.1});
  Topology tb = build_topology(big);
  Association b = associate_with_model(big, tb, g);
  // Grid nodes at 0, 0.55, 1.1 per axis. A face on x = 1.1 (y, z) is 0.1 off every plane; a
  // face on x = 0 lies on the cube's face only if all its nodes are in [0, 1]^2 (within the
  // tolerance 1e-3 * sqrt 3): only [0, .55]^2. So 1 face on each of x, y, z = 0 is associated.
  EXPECT_EQ(b.unassociated_faces.size(), tb.boundary_faces.size() - 3);
  EXPECT_FALSE(b.warnings.empty());
}

// Defs. 5-6 directly: a non-manifold face set (3 faces at one edge), a pinched one (two
// faces touching at one node only, joined elsewhere), a disconnected one; edge sets with a
// node of degree 3 or two components.
TEST(Def5_6_MeshSurfaceLine, RejectsNonManifoldSets) {
  HexMesh m = box_grid(2, 1, 1, {2, 1, 1});
  Topology t = build_topology(m);
  // Top faces of both hexes and the interior face x = 1 all contain edge (1,0,1)-(1,1,1).
  std::vector<Index> three{face_with_centroid(m, t, {.5, .5, 1}), face_with_centroid(m, t, {1.5, .5, 1}),
                           face_with_centroid(m, t, {1, .5, .5})};
  auto r = check_mesh_surface(t, three);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("in 3 faces"), std::string::npos) << r.reason;
  EXPECT_TRUE(check_mesh_surface(t, top_faces(m, t, 1)).ok);
  EXPECT_FALSE(check_mesh_surface(t, {}).ok);

  // Pinch: a 3x3 top without its faces (1,1) and (2,2): faces (2,1) and (1,2) touch at node
  // (2,2) only, and are joined around the ring.
  HexMesh g3 = box_grid(3, 3, 1, {3, 3, 1});
  Topology t3 = build_topology(g3);
  std::vector<Index> ring;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!(i == 1 && j == 1) && !(i == 2 && j == 2))
        ring.push_back(face_with_centroid(g3, t3, {i + .5, j + .5, 1}));
  auto p = check_mesh_surface(t3, ring);
  EXPECT_FALSE(p.ok);
  EXPECT_NE(p.reason.find("pinched"), std::string::npos) << p.reason;
  // Disconnected: faces (0,0) and (2,2) only.
  auto d = check_mesh_surface(t3, {face_with_centroid(g3, t3, {.5, .5, 1}), face_with_centroid(g3, t3, {2.5, 2.5, 1})});
  EXPECT_FALSE(d.ok);

  // Lines: the three edges at corner (0,0,0) of the 2x1x1 grid; two far apart edges.
  GridIds id{2, 1, 1};
  Index ex = find_edge(m, t, id.node(0, 0, 0), id.node(1, 0, 0));
  Index ey = find_edge(m, t, id.node(0, 0, 0), id.node(0, 1, 0));
  Index ez = find_edge(m, t, id.node(0, 0, 0), id.node(0, 0, 1));
  Index ex2 = find_edge(m, t, id.node(1, 0, 0), id.node(2, 0, 0));
  EXPECT_TRUE(check_mesh_line(t, {ex, ex2}).ok);
  EXPECT_TRUE(check_mesh_line(t, {ey, ex, ex2}).ok);
  EXPECT_FALSE(check_mesh_line(t, {ex, ey, ez}).ok);
  EXPECT_FALSE(check_mesh_line(t, {ey, ex2}).ok);
}
