// Defs. 11-13 (level 1, 2, 3 fun sheets) on the paper's Figs. 6, 7 and 8.
#include <gtest/gtest.h>

#include "figures.hpp"

using namespace funsheet;
using namespace funsheet::test;

namespace {
std::vector<int> sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return v;
}
int surface_on_plane(const Checked& c, int axis, double value) {
  for (Index f : c.topo.boundary_faces) {
    bool on = true;
    for (Index n : c.topo.faces[f]) on = on && std::abs(c.mesh.nodes[n][axis] - value) < 1e-9;
    if (on) return c.assoc.face_surface[f];
  }
  return -1;
}
}  // namespace

// Fig. 6a: in a 3x3x3 grid the layer i = 0 is a level 1 fun sheet capturing one surface
// (x = 0; P = H_s). It is also level 3 for the 4 curves bounding x = 0: each such curve's
// fundamental chord (the edge column) is its intersection with another level 1 sheet.
TEST(Def11_13_Levels, Fig6a_Level1CapturingOneSurface) {
  auto c = check_inferred(box_grid(3, 3, 3));
  GridIds id{3, 3, 3};
  Index P = c->sheet_of(id.node(0, 0, 0), id.node(1, 0, 0));
  int x0 = surface_on_plane(*c, 0, 0);
  SheetLevels L = fun_sheet_level(*c->g, P);
  EXPECT_EQ(L.level1, std::vector<int>{x0});
  EXPECT_TRUE(L.level2.empty());
  EXPECT_EQ(L.level3.size(), 4u);
  for (int curve : L.level3) {
    auto cs = c->assoc.curve_surfaces[curve];
    EXPECT_TRUE(cs[0] == x0 || cs[1] == x0);
  }
  EXPECT_EQ(L.levels(), (std::vector<int>{1, 3}));
  // The middle layer i = 1 captures nothing and is no fun sheet.
  EXPECT_FALSE(fun_sheet_level(*c->g, c->sheet_of(id.node(1, 0, 0), id.node(2, 0, 0))).fun());
}

// Fig. 6b: padding the three faces x = 0, y = 0, z = 0 of a 2x2x2 grid gives one sheet (the
// 12 pad hexes) that captures the three outer surfaces x = y = z = -d: level 1 for all three.
// The THex of one Kuhn cube does the same with no padding: the sheet of tet vertex (1,1,1)
// holds the hexes of the 6 tets at their other vertices, exactly the hexes on the triangles
// of x = 0, y = 0 and z = 0 (each Kuhn tet has one boundary triangle opposite (1,1,1)).
TEST(Def11_13_Levels, Fig6b_Level1CapturingThreeSurfaces) {
  HexMesh g = box_grid(2, 2, 2);
  std::vector<Index> f = faces_on_plane(g, 0, 0), fy = faces_on_plane(g, 1, 0), fz = faces_on_plane(g, 2, 0);
  f.insert(f.end(), fy.begin(), fy.end());
  f.insert(f.end(), fz.begin(), fz.end());
  const double d = 0.25;
  auto c = check_inferred(pad_faces(g, f, d));
  EXPECT_EQ(c->assoc.num_surfaces, 6);
  Index pad = c->sheets.hex_sheet[8][2];  // first pad hex, through its (n, n') edges
  EXPECT_EQ(c->sheets.sheet_hexes[pad].size(), 12u);
  SheetLevels L = fun_sheet_level(*c->g, pad);
  EXPECT_EQ(sorted(L.level1), sorted({surface_on_plane(*c, 0, -d), surface_on_plane(*c, 1, -d),
                                      surface_on_plane(*c, 2, -d)}));
  EXPECT_TRUE(c->report.fundamental);

  TetMesh t = kuhn_tets(1);
  auto k = check_inferred(thex(t));
  // Tet vertex 7 = (1,1,1): its sheet = hexes 4T + i with tets[T][i] != 7.
  Index T0 = 0;
  int i7 = 0;
  while (t.tets[T0][i7] != 7) ++i7;
  Index h = 4 * T0 + (i7 + 1) % 4;
  Index w = t.tets[T0][(i7 + 1) % 4];
  Index mid = node_at(k->mesh, (t.nodes[w] + t.nodes[7]) / 2.0);
  Index P = k->sheet_of(w, mid);
  ASSERT_NE(P, kNone);
  EXPECT_EQ(k->sheets.multiplicity(h, P), 1);
  EXPECT_EQ(k->sheets.sheet_hexes[P].size(), 18u);
  EXPECT_EQ(sorted(fun_sheet_level(*k->g, P).level1),
            sorted({surface_on_plane(*k, 0, 0), surface_on_plane(*k, 1, 0), surface_on_plane(*k, 2, 0)}));
}

// Fig. 7 left: the L refined by 2 (cells i, j in 0..3 without i, j >= 2; 2 layers). The
// y-layer j = 1 captures the concave face y = 2, x in [2, 4] (H_s = (2,1,k), (3,1,k)) but
// also holds (0,1,k) and (1,1,k), which lie on no surface it captures: level 2. Likewise
// the x-layer i = 1 for the concave face x = 2. Exactly these two sheets are level 2.
// The concave curve (x = y = 2) is captured by level 3 sheets x-layer i = 2 (its column
// (2,1,k) lies in x-layer 2 and the level 2 y-layer 1) and y-layer j = 2 (symmetric).
TEST(Def11_13_Levels, Fig7a_Level2CapturingOneSurface) {
  auto c = check_inferred(l_shape(2));
  const HexMesh& m = c->mesh;
  auto S = [&](Vec3 a, Vec3 b) { return c->sheet_of(node_at(m, a), node_at(m, b)); };
  Index y1 = S({0, 1, 0}, {0, 2, 0}), x1 = S({1, 0, 0}, {2, 0, 0});
  Index x2 = S({2, 0, 0}, {3, 0, 0}), y2 = S({0, 2, 0}, {0, 3, 0});
  auto levels = fun_sheet_levels(*c->g);
  std::vector<Index> level2;
  for (Index P = 0; P < c->sheets.count(); ++P)
    if (!levels.sheets[P].level2.empty()) level2.push_back(P);
  EXPECT_EQ(level2, (std::vector<Index>{std::min(x1, y1), std::max(x1, y1)}));
  int concave_y = c->surface_at(hex_at(m, {2.5, 1.5, .5}), 3);
  EXPECT_EQ(levels.sheets[y1].level2, std::vector<int>{concave_y});
  int concave_curve = c->curve_of(node_at(m, {2, 2, 0}), node_at(m, {2, 2, 1}));
  ASSERT_GE(concave_curve, 0);
  EXPECT_EQ(levels.curve_level3[concave_curve], (std::vector<Index>{std::min(x2, y2), std::max(x2, y2)}));
  EXPECT_TRUE(c->report.fundamental);
}

// Fig. 7 right: the inverted T refined by 2. Its y-layer j = 1 captures both concave faces
// y = 2, x in [0, 2] and x in [6, 8] (two surfaces: they are not connected), and holds the
// middle hexes (2..5, 1), on no surface it captures: level 2 for two surfaces.
TEST(Def11_13_Levels, Fig7b_Level2CapturingTwoSurfaces) {
  auto c = check_inferred(inverted_t());
  const HexMesh& m = c->mesh;
  Index y1 = c->sheet_of(node_at(m, {0, 1, 0}), node_at(m, {0, 2, 0}));
  int left = c->surface_at(hex_at(m, {.5, 1.5, .5}), 3), right = c->surface_at(hex_at(m, {7.5, 1.5, .5}), 3);
  ASSERT_NE(left, right);
  SheetLevels L = fun_sheet_level(*c->g, y1);
  EXPECT_EQ(sorted(L.level2), sorted({left, right}));
  EXPECT_TRUE(L.level1.empty());
}

// Fig. 8: in the padded 2x2x2 grid, the curve between the outer bottom z = -d and the outer
// front y = -d (along x) has two level 3 sheets, one per adjacent surface: its fundamental
// chord on the bottom runs through the bottom pads of row j = 0, in the pad sheet and the
// (extended) y-layer j = 0; on the front through the front pads of row k = 0, in the pad
// sheet and the z-layer k = 0. Neither of those two layers captures any surface: they are
// level 3 only.
TEST(Def11_13_Levels, Fig8_TwoLevel3SheetsOnOneCurve) {
  HexMesh g = box_grid(2, 2, 2);
  GridIds id{2, 2, 2};
  const double d = 0.25;
  auto c = check_inferred(pad_boundary(g, d));
  Index ylayer0 = c->sheet_of(id.node(0, 0, 0), id.node(0, 1, 0));
  Index zlayer0 = c->sheet_of(id.node(0, 0, 0), id.node(0, 0, 1));
  int bottom = surface_on_plane(*c, 2, -d), front = surface_on_plane(*c, 1, -d);
  int curve = -1;
  for (int k = 0; k < c->assoc.num_curves(); ++k)
    if (sorted({c->assoc.curve_surfaces[k][0], c->assoc.curve_surfaces[k][1]}) == sorted({bottom, front})) curve = k;
  ASSERT_GE(curve, 0);
  auto levels = fun_sheet_levels(*c->g);
  EXPECT_EQ(levels.curve_level3[curve], (std::vector<Index>{std::min(ylayer0, zlayer0), std::max(ylayer0, zlayer0)}));
  EXPECT_EQ(levels.sheets[ylayer0].levels(), std::vector<int>{3});
  EXPECT_EQ(levels.sheets[zlayer0].levels(), std::vector<int>{3});
  // Each level 3 sheet is relative to one surface: y-layer 0 through the bottom's chord.
  auto k = fundamental_chords(*c->g, curve, bottom);
  auto ks = c->chords.chord_sheets[k.chord];
  EXPECT_TRUE(ks[0] == ylayer0 || ks[1] == ylayer0);
}
