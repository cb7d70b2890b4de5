// Def. 10 (fundamental primal chord): for curve c and adjacent surface s, H_c = hexes with a
// face on s having an edge on c; chord k is fundamental iff H_c is in k, each once, along c.
#include <gtest/gtest.h>

#include "figures.hpp"

using namespace funsheet;
using namespace funsheet::test;

// Box grid 2x3x4, curve x = 0, y = 0 (along z): H_c is the column (0,0,k), k = 0..3, on both
// sides; the z-column through it is fundamental for both surfaces (the same chord).
TEST(Def10_FundamentalChord, BoxGridEdgeColumn) {
  auto c = check_inferred(box_grid(2, 3, 4));
  GridIds id{2, 3, 4};
  int curve = c->curve_of(id.node(0, 0, 0), id.node(0, 0, 1));
  ASSERT_GE(curve, 0);
  auto k = fundamental_chords(*c->g, curve);
  Index column = c->chords.hex_chord[id.hex(0, 0, 0)][2];
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(k[i].fundamental) << k[i].reason();
    EXPECT_EQ(k[i].chord, column);
    EXPECT_EQ(k[i].hexes, 4);
  }
  EXPECT_EQ(c->chord_hexes(column),
            (std::vector<Index>{id.hex(0, 0, 0), id.hex(0, 0, 1), id.hex(0, 0, 2), id.hex(0, 0, 3)}));
  // The paper's wording: fundamental_chords(curve, surface).
  EXPECT_EQ(fundamental_chords(*c->g, curve, c->assoc.curve_surfaces[curve][1]).chord, column);
  // Another chord (the column at (1,0)) misses all of H_c.
  ChordCapture other = is_fundamental_chord(*c->g, c->chords.hex_chord[id.hex(1, 0, 0)][2], curve, 0);
  EXPECT_FALSE(other.fundamental);
  EXPECT_EQ(other.why.missing.size(), 4u);
}

// Padded 1x1x1 cube (core + 6 pad hexes): the curve between the outer bottom and the outer
// front (along x) has H_c = {bottom pad} on the bottom and {front pad} on the front; the
// chord along x through the bottom pad is the ring bottom -> x=1 pad -> top -> x=0 pad, the
// one through the front pad the ring front -> x=1 -> back -> x=0: two different fundamental
// chords of one curve, each of 4 hexes.
TEST(Def10_FundamentalChord, PaddedCubeHasTwoChordsPerCurve) {
  HexMesh core = box_grid(1, 1, 1);
  Topology t = build_topology(core);
  HexMesh m = pad_faces(core, t.boundary_faces);
  // Pad hex 1 + q pillows boundary face q of the core (t.boundary_faces order).
  auto c = check_inferred(m);
  ASSERT_EQ(c->assoc.num_curves(), 12);
  for (int curve = 0; curve < 12; ++curve) {
    auto k = fundamental_chords(*c->g, curve);
    EXPECT_TRUE(k[0].fundamental && k[1].fundamental);
    EXPECT_NE(k[0].chord, k[1].chord);
    EXPECT_EQ(k[0].hexes, 1);
    EXPECT_EQ(c->chords.chord_hexes[k[0].chord].size(), 4u);
    for (Index h : c->chord_hexes(k[0].chord)) EXPECT_NE(h, 0);  // the core is not in it
  }
}

// A curve that turns within a face: the top of a 2x2x1 grid labelled 1 on hex (0,0)'s top
// face and 2 on the three others (0 elsewhere). Curve (1,2) runs along x = 1 (y-edge of hex
// (1,0)... and of (0,0)) then along y = 1 (x-edge of (0,1) and (0,0)), turning at (1,1,1)
// where only surfaces 1 and 2 meet (no vertex). On surface 1, H_c = {(0,0)} needs its chord
// along x and along y at once: wrong way. On surface 2, H_c = {(1,0), (0,1)}: the y-column
// through (1,0) misses (0,1).
TEST(Def10_FundamentalChord, TurningCurveIsNotCapturedByOneChord) {
  HexMesh m = box_grid(2, 2, 1, {2, 2, 1});
  Topology t = build_topology(m);
  GridIds id{2, 2, 1};
  FaceLabels l = label_whole_boundary(m, 0);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) l[id.hex(i, j, 0)][5] = (i == 0 && j == 0) ? 1 : 2;
  auto c = check_labelled(m, l);
  int curve = c->curve_of(id.node(1, 1, 1), id.node(1, 0, 1));
  ASSERT_GE(curve, 0);
  EXPECT_EQ(c->curve_of(id.node(1, 1, 1), id.node(0, 1, 1)), curve);
  EXPECT_EQ(c->assoc.node_vertex[id.node(1, 1, 1)], -1);
  ChordCapture s1 = fundamental_chords(*c->g, curve, 1);
  ChordCapture s2 = fundamental_chords(*c->g, curve, 2);
  EXPECT_FALSE(s1.fundamental);
  EXPECT_EQ(s1.why.wrong_way, std::vector<Index>{id.hex(0, 0, 0)});
  EXPECT_FALSE(s2.fundamental);
  EXPECT_EQ(s2.why.missing.size(), 1u);
  EXPECT_NE(s2.reason().find("not in chord"), std::string::npos) << s2.reason();
  // Def. 14 reports it.
  EXPECT_FALSE(c->report.fundamental);
  EXPECT_GE(count_violations(c->report, "Def. 14 (2)"), 2);
}

// Fig. 5 mesh: the curve between the top and the front passes X and P1 on the top; the swept
// chord A runs through X twice (along both in-plane axes): not fundamental (repeated).
TEST(Def10_FundamentalChord, Fig5_SelfIntersectingChordIsNotFundamental) {
  auto c = check_inferred(fig5_self_intersecting());
  int curve = c->curve_of(0, 1);  // R1-R2 at z = 0: top / front
  ASSERT_GE(curve, 0);
  int top = c->surface_at(0, 2);
  ChordCapture k = fundamental_chords(*c->g, curve, top);
  EXPECT_FALSE(k.fundamental);
  EXPECT_EQ(k.why.repeated, std::vector<Index>{0});
  EXPECT_EQ(k.hexes, 2);
}
