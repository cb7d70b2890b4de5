// Unit tests of the operations (src/ops): THex, the TetGen wrapper, pillow, extraction.
// Expected counts are derived by hand in the comments.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "dual/sheets.hpp"
#include "mesh/grid.hpp"
#include "mesh/reference_hex.hpp"
#include "mesh/topology.hpp"
#include "mesh/validity.hpp"
#include "ops/extract.hpp"
#include "ops_test_util.hpp"
#include "geom_generators.hpp"
#include "ops/pillow.hpp"
#include "ops/tetgen.hpp"
#include "ops/thex.hpp"

using namespace funsheet;

namespace {

TetMesh one_tet(bool negative = false) {
  TetMesh t;
  t.nodes = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  t.tets = {{0, 1, 2, 3}};
  if (negative) std::swap(t.tets[0][2], t.tets[0][3]);
  return t;
}

using funsheet::test::combinatorially_valid;

bool all_positive(const HexMesh& m) {
  for (Index h = 0; h < m.num_hexes(); ++h)
    for (int c = 0; c < 9; ++c)
      if (!(corner_jacobian(m, h, c) > 0)) return false;
  return true;
}

/// Face labels of the boundary faces: label -> count.
std::map<int, int> boundary_label_counts(const HexMesh& m, const FaceLabels& L) {
  Topology t = build_topology(m);
  std::map<int, int> out;
  for (Index f : t.boundary_faces) {
    auto q = t.face_hexes[f][0];
    ++out[L[q.hex][q.local]];
  }
  return out;
}

// Box grids' boundary labels: surface = 2*axis + (max side), as a box has 6 surfaces.
using funsheet::testing::box_side_labels;

}  // namespace

TEST(Thex, OneTetGivesFourPositiveHexesAndFourSheets) {
  for (bool neg : {false, true}) {
    ThexResult r = thex(one_tet(neg));
    // 4 vertices + 6 edge midpoints + 4 face centroids + 1 centroid.
    EXPECT_EQ(r.mesh.num_nodes(), 15);
    EXPECT_EQ(r.mesh.num_hexes(), 4);
    EXPECT_TRUE(combinatorially_valid(r.mesh));
    EXPECT_TRUE(all_positive(r.mesh));
    Topology t = build_topology(r.mesh);
    Sheets s = primal_sheets(r.mesh, t);
    EXPECT_EQ(s.count(), 4);  // one per tet vertex
    // Every hex has 3 boundary faces (on the 3 tet faces at its vertex), label 0.
    EXPECT_EQ(t.boundary_faces.size(), 12u);
    auto counts = boundary_label_counts(r.mesh, r.labels);
    EXPECT_EQ(counts.size(), 1u);
    EXPECT_EQ(counts[0], 12);
  }
}

TEST(Thex, TagsGoToBoundaryFacesAndCutLabelsToInternalFacets) {
  // Two tets sharing triangle (1,2,3): it is interior and tagged 7 -> cut label on both
  // sides; boundary triangle (0,1,2) tagged 3 -> its 3 hex faces get 3; others default 0.
  TetMesh t;
  t.nodes = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  t.tets = {{0, 1, 2, 3}, {4, 1, 3, 2}};
  t.tagged_triangles = {{1, 2, 3}, {0, 1, 2}};
  t.triangle_tags = {7, 3};
  ThexResult r = thex(t);
  EXPECT_EQ(r.mesh.num_hexes(), 8);
  EXPECT_TRUE(all_positive(r.mesh));
  int cut_faces = 0, tagged = 0;
  for (const auto& row : r.labels)
    for (int l : row) {
      cut_faces += l == kCutLabelBase + 7;
      tagged += l == 3;
    }
  EXPECT_EQ(cut_faces, 6);  // 3 hex faces on the shared triangle, seen from both tets
  EXPECT_EQ(tagged, 3);
  Topology top = build_topology(r.mesh);
  // 2 tets x 3 boundary triangles x 3 hex faces each.
  EXPECT_EQ(top.boundary_faces.size(), 18u);
}

TEST(Thex, RefusesDegenerateTets) {
  TetMesh t = one_tet();
  t.nodes[3] = {1, 1, 0};  // coplanar
  EXPECT_THROW(thex(t), Error);
  t = one_tet();
  t.tets[0][3] = 9;
  EXPECT_THROW(thex(t), Error);
}

TEST(Tetgen, PointSetAndPlc) {
  std::vector<Vec3> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}, {1, 1, 0},
                           {1, 0, 1}, {0, 1, 1}};
  TetMesh m = tetrahedralize_points(pts);
  EXPECT_EQ(m.nodes.size(), 8u);
  EXPECT_GE(m.tets.size(), 5u);  // a cube needs at least 5 tets
  double vol = 0;
  for (auto& T : m.tets)
    vol += std::abs(dot(m.nodes[T[1]] - m.nodes[T[0]],
                        cross(m.nodes[T[2]] - m.nodes[T[0]], m.nodes[T[3]] - m.nodes[T[0]]))) / 6;
  EXPECT_NEAR(vol, 1.0, 1e-12);
  // The cube as a PLC with markers 1..6: every boundary triangle keeps its facet's marker.
  Plc plc;
  plc.points = pts;
  plc.facets = {{0, 2, 5, 1}, {3, 6, 4, 7}, {0, 1, 6, 3}, {2, 7, 4, 5}, {0, 3, 7, 2}, {1, 5, 4, 6}};
  plc.facet_markers = {1, 2, 3, 4, 5, 6};
  TetMesh c = tetrahedralize_plc(plc, {"Y"});
  std::set<int> tags(c.triangle_tags.begin(), c.triangle_tags.end());
  EXPECT_EQ(tags, (std::set<int>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(c.tagged_triangles.size(), 12u);  // 2 triangles per square facet with Y
}

TEST(Tetgen, BadInputIsAnErrorNotACrash) {
  Plc plc;
  plc.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  plc.facets = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {0, 1, 2}};  // open, duplicated facet
  EXPECT_THROW(tetrahedralize_plc(plc), Error);
  std::vector<Vec3> flat = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  EXPECT_THROW(tetrahedralize_points(flat), Error);
}

TEST(Pillow, WholeBoundaryOfABox) {
  // 3x2x2 grid: 7 sheets; boundary quads 2(6+4+6) = 32; pillowing adds 32 hexes, 1 sheet,
  // and twins for the (4*3*3) - (2*1*1) = 34 boundary nodes.
  const Vec3 size{3, 2, 2};
  HexMesh m = box_grid(3, 2, 2, size);
  FaceLabels L = box_side_labels(m);
  Topology t = build_topology(m);
  auto F = boundary_quads(m, t);
  ASSERT_EQ(F.size(), 32u);
  HexMesh before = m;
  PillowResult r = pillow(m, L, F);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(m.num_hexes(), 12 + 32);
  EXPECT_EQ(m.num_nodes(), before.num_nodes() + 34);
  EXPECT_TRUE(combinatorially_valid(m));
  EXPECT_TRUE(all_positive(m));
  Topology t2 = build_topology(m);
  Sheets s = primal_sheets(m, t2);
  EXPECT_EQ(s.count(), 8);
  // Every boundary face still has its surface label, each surface has its old face count.
  auto counts = boundary_label_counts(m, L);
  EXPECT_EQ(counts[0], 4);  // x = 0: 2x2
  EXPECT_EQ(counts[2], 6);  // y = 0: 3x2
  EXPECT_EQ(counts[4], 6);  // z = 0: 3x2
  EXPECT_EQ(counts.count(kNoLabel), 0u);
  // Extraction of the new sheet gives back exactly the original mesh and labels.
  Index new_sheet = s.hex_sheet[r.first_new_hex][ref::face_axis(F[0].local)];
  ExtractResult x = extract_sheet(m, L, new_sheet);
  ASSERT_TRUE(x.ok()) << x.message;
  EXPECT_EQ(m.hexes, before.hexes);
  EXPECT_EQ(m.nodes, before.nodes);  // boundary nodes keep their (surface) position
  EXPECT_EQ(L, box_side_labels(before));
}

TEST(Pillow, OneBoxSideGrowsTheNeighbours) {
  // Pillow only surface z = 0 (label 4) of a 2x2x2 grid: 4 new hexes; border nodes slide
  // along the 4 side surfaces, which grow one row: each of x0,x1,y0,y1 gains 2 faces.
  const Vec3 size{2, 2, 2};
  HexMesh m = box_grid(2, 2, 2, size);
  FaceLabels L = box_side_labels(m);
  Topology t = build_topology(m);
  int z0[] = {4};
  auto F = surface_quads(m, t, L, z0);
  ASSERT_EQ(F.size(), 4u);
  PillowResult r = pillow(m, L, F);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(m.num_hexes(), 12);
  EXPECT_TRUE(combinatorially_valid(m));
  EXPECT_TRUE(all_positive(m));
  auto counts = boundary_label_counts(m, L);
  EXPECT_EQ(counts[4], 4);
  EXPECT_EQ(counts[5], 4);
  for (int s : {0, 1, 2, 3}) EXPECT_EQ(counts[s], 6) << "surface " << s;
  EXPECT_EQ(counts.count(kNoLabel), 0u);
  // Border twins slide along their side surface: a twin of a node at x = 0 has x = 0.
  int border_twins = 0;
  for (Index n = 0; n < r.first_new_node; ++n)
    if (r.twin[n] != kNone && m.nodes[n].x == 0.0) {
      ++border_twins;
      EXPECT_EQ(m.nodes[r.twin[n]].x, 0.0);
      EXPECT_GT(m.nodes[r.twin[n]].z, 0.0);
    }
  EXPECT_EQ(border_twins, 3);  // the 3 nodes of z = 0 on x = 0
}

namespace {

/// The face of a grid whose centre is c.
Index face_at(const HexMesh& m, const Topology& t, Vec3 c) {
  for (Index f = 0; f < t.num_faces(); ++f) {
    Vec3 x{};
    for (Index n : t.faces[f]) x += m.nodes[n] * 0.25;
    if (norm(x - c) < 1e-9) return f;
  }
  ADD_FAILURE() << "no face at " << c.x << " " << c.y << " " << c.z;
  return 0;
}

/// Faces of the grid plane z = k (nx x ny faces).
std::vector<Index> plane_z(const HexMesh& m, const Topology& t, int nx, int ny, int k) {
  std::vector<Index> out;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) out.push_back(face_at(m, t, {i + 0.5, j + 0.5, double(k)}));
  return out;
}

/// Faces of the boundary of the cube of cells [lo, hi)^3 in a grid.
std::vector<Index> cube_surface(const HexMesh& m, const Topology& t, int lo, int hi) {
  std::vector<Index> out;
  for (int a = 0; a < 3; ++a)
    for (int side : {lo, hi})
      for (int i = lo; i < hi; ++i)
        for (int j = lo; j < hi; ++j) {
          double c[3];
          c[a] = side;
          c[(a + 1) % 3] = i + 0.5;
          c[(a + 2) % 3] = j + 0.5;
          out.push_back(face_at(m, t, {c[0], c[1], c[2]}));
        }
  return out;
}

}  // namespace

TEST(Pillow, InteriorCutFromBothSidesKeepsTheCutLabel) {
  // Cut plane z = 2 of a 3x3x4 grid labelled as cut 5: pillow it from side 0, then the
  // labelled faces again from side 1. Each pillow adds 9 hexes and one sheet; the cut label
  // still marks exactly 9 faces (a manifold quad set) after each.
  HexMesh m = box_grid(3, 3, 4, {3, 3, 4});
  FaceLabels L = no_labels(m);
  Topology t = build_topology(m);
  const int cut = kCutLabelBase + 5;
  for (Index f : plane_z(m, t, 3, 3, 2))
    for (auto q : t.face_hexes[f]) L[q.hex][q.local] = cut;
  Index sheets0 = primal_sheets(m, t).count();
  for (int side : {0, 1}) {
    Topology tt = build_topology(m);
    int want[] = {cut};
    auto faces = labelled_faces(m, tt, L, want);
    ASSERT_EQ(faces.size(), 9u);
    auto F = orient_faces(m, tt, faces, side);
    PillowResult r = pillow(m, L, F);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_TRUE(combinatorially_valid(m));
    EXPECT_TRUE(all_positive(m));
  }
  Topology t2 = build_topology(m);
  EXPECT_EQ(m.num_hexes(), 36 + 18);
  EXPECT_EQ(primal_sheets(m, t2).count(), sheets0 + 2);
  int labelled = 0;
  for (auto& row : L) labelled += std::count(row.begin(), row.end(), cut);
  EXPECT_EQ(labelled, 18);  // 9 faces, both sides
}

TEST(Pillow, MutatedSurfacesAreRefusedEachWithItsReason) {
  HexMesh m = box_grid(4, 4, 4, {4, 4, 4});
  FaceLabels L = no_labels(m);
  Topology t = build_topology(m);
  auto check = [&](std::vector<Index> faces, int side) {
    return check_pillow_set(m, t, orient_faces(m, t, faces, side)).refusal;
  };
  // The closed surface of the central 2x2x2 block (24 quads) is accepted from both sides.
  auto cube = cube_surface(m, t, 1, 3);
  ASSERT_EQ(cube.size(), 24u);
  EXPECT_EQ(check(cube, 0), PillowRefusal::None);
  EXPECT_EQ(check(cube, 1), PillowRefusal::None);
  // A hole: one quad removed.
  {
    auto f = cube;
    f.erase(f.begin() + 5);
    EXPECT_EQ(check(f, 0), PillowRefusal::Hole);
  }
  // A dangling quad on the middle edge of the top: the vertical face above it.
  {
    auto f = cube;
    f.push_back(face_at(m, t, {2, 1.5, 3.5}));
    EXPECT_EQ(check(f, 0), PillowRefusal::NonManifoldEdge);
    // The message says where: the edge (2, 1, 3)-(2, 2, 3) it shares with the top.
    const std::string msg = check_pillow_set(m, t, orient_faces(m, t, f, 0)).message;
    EXPECT_NE(msg.find("at (2, 1.5, 3) lies in 3 quads"), std::string::npos) << msg;
  }
  // A pinch: a quad touching the surface at its corner (3,3,3) only.
  {
    auto f = cube;
    f.push_back(face_at(m, t, {3.5, 3.5, 3}));
    EXPECT_EQ(check(f, 0), PillowRefusal::PinchedVertex);
  }
  // A plane spanning the box is accepted; without a border quad it has an interior free
  // border; without a middle quad, a hole.
  auto plane = plane_z(m, t, 4, 4, 2);
  EXPECT_EQ(check(plane, 0), PillowRefusal::None);
  {
    auto f = plane;
    f.erase(f.begin());  // the quad at (0.5, 0.5, 2), on the boundary
    EXPECT_EQ(check(f, 0), PillowRefusal::InteriorFreeBorder);
  }
  {
    auto f = plane;
    f.erase(std::find(f.begin(), f.end(), face_at(m, t, {1.5, 1.5, 2})));
    EXPECT_EQ(check(f, 0), PillowRefusal::Hole);
  }
  // Sides chosen inconsistently: half the plane from below, half from above.
  {
    auto F = orient_faces(m, t, plane, 0);
    for (size_t i = 0; i < F.size() / 2; ++i) {
      Index f = t.hex_faces[F[i].hex][F[i].local];
      Index other = t.neighbour(f, F[i].hex);
      F[i] = {other, t.local_face(other, f)};
    }
    EXPECT_EQ(check_pillow_set(m, t, F).refusal, PillowRefusal::NotSeparating);
  }
  // A refused pillow leaves the mesh untouched.
  {
    HexMesh copy = m;
    FaceLabels lc = L;
    auto f = cube;
    f.pop_back();
    PillowResult r = pillow(copy, lc, orient_faces(m, t, f, 0));
    EXPECT_EQ(r.refusal, PillowRefusal::Hole);
    EXPECT_NE(r.message.find("hole"), std::string::npos);
    EXPECT_EQ(copy.hexes, m.hexes);
    EXPECT_EQ(copy.nodes, m.nodes);
    EXPECT_EQ(lc, L);
  }
}

TEST(Extract, BoxLayers) {
  // 3x2x2 grid, labelled box: 7 sheets. Extracting the x-layer at x in [0,1] leaves a
  // 2x2x2 grid (6 sheets) with the x = 0 nodes kept in place.
  const Vec3 size{3, 2, 2};
  HexMesh m = box_grid(3, 2, 2, size);
  FaceLabels L = box_side_labels(m);
  Topology t = build_topology(m);
  Sheets s = primal_sheets(m, t);
  Index e = find_edge(m, t, 0, 1);  // nodes (0,0,0)-(1,0,0)
  Index layer = s.edge_sheet[e];
  EXPECT_EQ(s.sheet_hexes[layer].size(), 4u);
  ExtractResult r = extract_sheet(m, L, layer);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.removed_hexes, 4);
  EXPECT_EQ(m.num_hexes(), 8);
  EXPECT_EQ(m.num_nodes(), 27);
  EXPECT_TRUE(combinatorially_valid(m));
  Topology t2 = build_topology(m);
  EXPECT_EQ(primal_sheets(m, t2).count(), 6);
  double minx = 1e9;
  for (auto& p : m.nodes) minx = std::min(minx, p.x);
  EXPECT_EQ(minx, 0.0);
  auto counts = boundary_label_counts(m, L);
  EXPECT_EQ(counts[0], 4);
  EXPECT_EQ(counts[2], 4);  // y = 0 lost a column
  // A single hex: collapsing it would merge opposite surfaces ({0,2,4} with {1,2,4});
  // unlabelled, it would flatten the one-hex-thick mesh away.
  HexMesh one = box_grid(1, 1, 1);
  FaceLabels l1 = box_side_labels(one);
  EXPECT_EQ(extract_sheet(one, l1, 0).refusal, ExtractRefusal::IncompatibleEntities);
  l1 = no_labels(one);
  EXPECT_EQ(extract_sheet(one, l1, 0).refusal, ExtractRefusal::CollapsesThinPart);
}

TEST(Extract, RefusalsLeaveTheMeshUntouched) {
  // 2x1x1 grid whose y = 0 side is two surfaces (2 on x<1, 7 on x>1): the x-layer at x<1
  // would merge node (0,0,0) {0,2,4} with node (1,0,0) {2,4,7}: not incident.
  HexMesh m = box_grid(2, 1, 1, {2, 1, 1});
  FaceLabels L = box_side_labels(m);
  Topology t = build_topology(m);
  for (Index f : t.boundary_faces) {
    auto q = t.face_hexes[f][0];
    Vec3 c{};
    for (Index n : t.faces[f]) c += m.nodes[n] * 0.25;
    if (L[q.hex][q.local] == 2 && c.x > 1) L[q.hex][q.local] = 7;
  }
  Sheets s = primal_sheets(m, t);
  Index layer = s.edge_sheet[find_edge(m, t, 0, 1)];
  HexMesh m0 = m;
  FaceLabels L0 = L;
  ExtractResult r = extract_sheet(m, L, layer);
  EXPECT_EQ(r.refusal, ExtractRefusal::IncompatibleEntities) << r.message;
  EXPECT_EQ(m.hexes, m0.hexes);
  EXPECT_EQ(m.nodes, m0.nodes);
  EXPECT_EQ(L, L0);
  ExtractOptions opt;
  opt.protected_sheets = {layer};
  EXPECT_EQ(extract_sheet(m, L, layer, opt).refusal, ExtractRefusal::Protected);
  EXPECT_EQ(extract_sheet(m, L, 99).refusal, ExtractRefusal::NoSuchSheet);
  // The other x-layer merges (1,0,0) {2,4,7} with (2,0,0) {1,4,7}: refused as well.
  EXPECT_EQ(extract_sheet(m, L, s.edge_sheet[find_edge(m, t, 1, 2)]).refusal,
            ExtractRefusal::IncompatibleEntities);
}

TEST(Pillow, ACrossingQuadSetIsPillowedAsTwoPartsInTurn) {
  // The planes x = 2 and y = 1 of a 4 x 3 x 2 grid, the first from x > 2, the second from y > 1:
  // 6 + 8 = 14 quads, crossing along x = 2, y = 1 (2 edges in 4 quads each). The halves x > 2 of
  // y = 1 (4 quads) and y > 1 of x = 2 (4 quads) face into the quadrant x > 2, y > 1 between
  // them: one part of 8; the halves x < 2 (4) and y < 1 (2) the other: 6.
  HexMesh m = box_grid(4, 3, 2, {4, 3, 2});
  FaceLabels L = no_labels(m);
  const std::vector<HexFace> F = funsheet::testing::crossing_planes(m, 2, 1, +1, +1);
  ASSERT_EQ(F.size(), 14u);
  {
    HexMesh m2 = m;
    FaceLabels L2 = L;
    EXPECT_EQ(pillow(m2, L2, F).refusal, PillowRefusal::NonManifoldEdge);
  }
  const Index sheets0 = primal_sheets(m, build_topology(m)).count();
  const std::vector<std::vector<HexFace>> parts = crossing_free_parts(m, build_topology(m), F);
  ASSERT_EQ(parts.size(), 2u);
  std::multiset<size_t> sizes{parts[0].size(), parts[1].size()};
  EXPECT_EQ(sizes, (std::multiset<size_t>{6, 8}));
  for (const auto& part : parts) {
    for (const HexFace& q : part) {  // the quadrant x > 2, y > 1 part: its side hexes there
      Vec3 c{0, 0, 0};
      for (Index v : m.hexes[q.hex]) c += m.nodes[v] * 0.125;
      if (part.size() == 8) {
        EXPECT_TRUE(c.x > 2 && c.y > 1) << c.x << " " << c.y;
      }
    }
    PillowResult r = pillow(m, L, part);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_TRUE(combinatorially_valid(m));
    EXPECT_TRUE(all_positive(m));
  }
  EXPECT_EQ(m.num_hexes(), 24 + 14);
  EXPECT_EQ(primal_sheets(m, build_topology(m)).count(), sheets0 + 2);
  // A set that does not cross itself is one part, itself.
  const HexMesh g = box_grid(4, 3, 2, {4, 3, 2});
  const std::vector<HexFace> plane = funsheet::testing::crossing_planes(g, 2, 9, 1, 1);  // no y = 9 plane
  ASSERT_EQ(plane.size(), 6u);
  EXPECT_EQ(crossing_free_parts(g, build_topology(g), plane).size(), 1u);
  // A dangling quad at an edge of x = 2 away from the crossing (the top of the cell at
  // (2.5, 2.5, 0.5): that edge lies in 3 quads) stays in the part of the quads it meets there,
  // so that part is refused as the whole set would be, not pillowed apart.
  std::vector<HexFace> dangling = funsheet::testing::crossing_planes(g, 2, 1, +1, +1);
  for (Index h = 0; h < g.num_hexes(); ++h) {
    Vec3 c{0, 0, 0};
    for (Index v : g.hexes[h]) c += g.nodes[v] * 0.125;
    if (norm(c - Vec3{2.5, 2.5, 0.5}) < 1e-9)
      for (int lf = 0; lf < 6; ++lf) {
        Vec3 f{0, 0, 0};
        for (int k : ref::kFaces[lf]) f += g.nodes[g.hexes[h][k]] * 0.25;
        if (std::abs(f.z - 1) < 1e-9) dangling.push_back({h, lf});
      }
  }
  ASSERT_EQ(dangling.size(), 15u);
  const auto dparts = crossing_free_parts(g, build_topology(g), dangling);
  ASSERT_EQ(dparts.size(), 2u);
  for (const auto& part : dparts)
    if (std::any_of(part.begin(), part.end(), [&](const HexFace& q) {
          return q.hex == dangling.back().hex && q.local == dangling.back().local;
        })) {
      HexMesh m3 = g;
      FaceLabels L3 = no_labels(g);
      EXPECT_GT(part.size(), 1u);
      EXPECT_EQ(pillow(m3, L3, part).refusal, PillowRefusal::NonManifoldEdge);
    }
}
