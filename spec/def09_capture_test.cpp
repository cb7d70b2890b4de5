// Def. 9 (a primal sheet capturing a geometric surface), both conditions, on box grids, the
// paper's Fig. 4a/4b (one sheet vs six on one surface) and Fig. 5 (a self-intersecting sheet
// that contains H_s but is not simply connected locally).
#include <gtest/gtest.h>

#include "figures.hpp"

using namespace funsheet;
using namespace funsheet::test;

// Box grid 2x3x4: surface x = 0 is captured by the x-layer i = 0 (H_s = its 12 hexes, each
// once through its x-edges). The x-layer i = 1 misses all 12 (first condition); the y-layer
// j = 0 contains the 4 hexes (0,0,k), but through their y-edges, parallel to the face.
TEST(Def9_Capture, BoxGridBoundaryLayerCaptures) {
  auto c = check_inferred(box_grid(2, 3, 4));
  GridIds id{2, 3, 4};
  int x0 = c->surface_at(id.hex(0, 0, 0), 0);
  Index layer0 = c->sheet_of(id.node(0, 0, 0), id.node(1, 0, 0));
  Index layer1 = c->sheet_of(id.node(1, 0, 0), id.node(2, 0, 0));
  Index ylayer0 = c->sheet_of(id.node(0, 0, 0), id.node(0, 1, 0));
  Capture ok = captures(*c->g, layer0, x0);
  EXPECT_TRUE(ok.captures);
  EXPECT_EQ(ok.hexes, 12);
  EXPECT_EQ(ok.reason(), "");
  EXPECT_EQ(capturing_sheet(*c->g, x0).sheet, layer0);
  Capture miss = captures(*c->g, layer1, x0);
  EXPECT_FALSE(miss.captures);
  EXPECT_EQ(miss.why.missing.size(), 12u);
  Capture wrong = captures(*c->g, ylayer0, x0);
  EXPECT_FALSE(wrong.captures);
  EXPECT_EQ(wrong.why.wrong_way.size(), 4u);
  EXPECT_EQ(wrong.why.missing.size(), 8u);
  EXPECT_NE(wrong.reason().find("transversal"), std::string::npos) << wrong.reason();
  // Every surface of the grid is captured, each by a different sheet.
  std::set<Index> by;
  for (int s = 0; s < 6; ++s) {
    Capture k = capturing_sheet(*c->g, s);
    EXPECT_TRUE(k.captures) << k.reason();
    by.insert(k.sheet);
  }
  EXPECT_EQ(by.size(), 6u);
}

// Fig. 4b: a 3x3x3 grid of a smooth solid whose whole boundary is one geometric surface
// (one label): the boundary hexes are crossed transversally by the 6 boundary layers, so
// the surface is partially captured by six sheets and captured by none.
// Fig. 4a: the same grid padded (every boundary face pillowed outward): the pad layer holds
// every hex touching the surface, once each, transversally: one sheet captures it.
TEST(Def9_Capture, Fig4_OneSheetVersusSix) {
  HexMesh grid = box_grid(3, 3, 3);
  auto b = check_labelled(grid, label_whole_boundary(grid));
  ASSERT_EQ(b->assoc.num_surfaces, 1);
  EXPECT_EQ(transversal_sheets(*b->g, 0).size(), 6u);
  Capture none = capturing_sheet(*b->g, 0);
  EXPECT_FALSE(none.captures);
  // The candidate (a boundary layer) holds the 9 hexes of one side and a row of 3 more on
  // each of its 4 neighbouring sides... through the wrong group; the rest are missing.
  EXPECT_FALSE(none.why.missing.empty());
  EXPECT_FALSE(none.why.wrong_way.empty());

  HexMesh padded = pad_boundary(grid);
  auto a = check_labelled(padded, label_whole_boundary(padded));
  ASSERT_EQ(a->assoc.num_surfaces, 1);
  auto t = transversal_sheets(*a->g, 0);
  ASSERT_EQ(t.size(), 1u);
  Capture one = capturing_sheet(*a->g, 0);
  EXPECT_TRUE(one.captures) << one.reason();
  EXPECT_EQ(one.hexes, 54);  // one pad hex per boundary face: 6 x 9
  EXPECT_EQ(a->sheets.sheet_hexes[t[0]].size(), 54u);
}

// Fig. 5 in 3D: sheet A contains H_top = {X, P1} (first condition holds) but passes X twice:
// it is not simply connected locally to the top, so it does not capture it; same for the
// right side (H = {Q3, X}). A does capture the left side (H = {Q1}) and the bottom ({P2}):
// those hexes are in A once, through the edges crossing their boundary face.
TEST(Def9_Capture, Fig5_SelfIntersectingSheetFailsSecondCondition) {
  auto c = check_inferred(fig5_self_intersecting());
  ASSERT_EQ(c->assoc.num_surfaces, 6);  // rectangle sides + front + back
  Index A = c->sheet_of(0, 1);
  int top = c->surface_at(0, 2), right = c->surface_at(0, 0);
  int left = c->surface_at(3, 1), bottom = c->surface_at(2, 3);
  ASSERT_EQ(c->surface_at(1, 2), top);     // P1's top face
  ASSERT_EQ(c->surface_at(5, 0), right);   // Q3's right face (nodes R5, R6 = local 3, 0)
  Capture t = captures(*c->g, A, top);
  EXPECT_FALSE(t.captures);
  EXPECT_TRUE(t.why.missing.empty());      // first condition holds
  EXPECT_EQ(t.why.repeated, std::vector<Index>{0});  // X, twice
  EXPECT_NE(t.reason().find("more than once: 0"), std::string::npos) << t.reason();
  EXPECT_EQ(capturing_sheet(*c->g, top).sheet, A);
  EXPECT_FALSE(captures(*c->g, A, right).captures);
  EXPECT_TRUE(captures(*c->g, A, left).captures);
  EXPECT_TRUE(captures(*c->g, A, bottom).captures);
}

// A surface whose hex has faces on it along two axes (labels: x = 0 and y = 0 of a 2x2x2
// grid as one surface) cannot be captured: the corner hexes (0,0,k) would have to be in the
// sheet through both their x- and y-edges.
TEST(Def9_Capture, HexWithTwoFacesOnTheSurface) {
  HexMesh m = box_grid(2, 2, 2);
  Topology t = build_topology(m);
  FaceLabels l = label_whole_boundary(m, 1);
  for (Index f : t.boundary_faces) {
    bool x0 = true, y0 = true;
    for (Index n : t.faces[f]) x0 = x0 && m.nodes[n].x == 0, y0 = y0 && m.nodes[n].y == 0;
    if (x0 || y0) l[t.face_hexes[f][0].hex][t.face_hexes[f][0].local] = 0;
  }
  auto c = check_labelled(m, l);
  Capture k = capturing_sheet(*c->g, 0);
  EXPECT_FALSE(k.captures);
  GridIds id{2, 2, 2};
  // The candidate is a layer through hex 0 = (0,0,0); (0,0,0) and (0,0,1) are in it once,
  // but the surface needs them through two groups.
  EXPECT_EQ(k.why.wrong_way, (std::vector<Index>{id.hex(0, 0, 0), id.hex(0, 0, 1)}));
}
