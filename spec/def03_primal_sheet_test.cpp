// Def. 3 (primal sheet) on the paper's examples: Fig. 1 (topologically parallel edges),
// Fig. 2 (sheets of a swept mesh), box grids, a THex mesh, Fig. 5's self-intersecting sheet.
#include <gtest/gtest.h>

#include "figures.hpp"

using namespace funsheet;
using namespace funsheet::test;

// Fig. 1: in a single hex, E_e of Def. 3 is exactly e's parallel group: 3 sheets of 4 edges,
// and the 4 edges of a group are geometrically parallel on the unit cube.
TEST(Def3_PrimalSheet, Fig1_ParallelEdgesOfOneHex) {
  auto c = check_inferred(box_grid(1, 1, 1));
  ASSERT_EQ(c->sheets.count(), 3);
  for (int g = 0; g < 3; ++g) {
    Index s = c->sheets.hex_sheet[0][g];
    EXPECT_EQ(c->sheets.sheet_edges[s].size(), 4u);
    for (int k = 0; k < 4; ++k) {
      Index e = c->topo.hex_edges[0][4 * g + k];
      EXPECT_EQ(c->sheets.edge_sheet[e], s);
      Vec3 d = c->mesh.nodes[c->topo.edges[e][1]] - c->mesh.nodes[c->topo.edges[e][0]];
      // Parallel to axis g: the other two coordinates do not change.
      EXPECT_EQ(d[(g + 1) % 3], 0.0);
      EXPECT_EQ(d[(g + 2) % 3], 0.0);
    }
  }
  // The sheet of any edge is the one hex (Def. 3: hexes incident to an edge of E_e).
  for (Index s = 0; s < 3; ++s) EXPECT_EQ(c->sheet_hexes(s), std::vector<Index>{0});
}

// Box grid nx x ny x nz: the sheets are the layers i = const (x-edges between x = i and
// i+1), j = const and k = const: nx + ny + nz sheets; the x-layer i holds ny*nz hexes.
TEST(Def3_PrimalSheet, BoxGridHasOneSheetPerLayer) {
  for (auto [nx, ny, nz] : {std::array{1, 1, 1}, std::array{2, 3, 4}, std::array{4, 1, 2}}) {
    auto c = check_inferred(box_grid(nx, ny, nz));
    GridIds id{nx, ny, nz};
    EXPECT_EQ(c->sheets.count(), nx + ny + nz);
    for (int i = 0; i < nx; ++i) {
      Index s = c->sheet_of(id.node(i, 0, 0), id.node(i + 1, 0, 0));
      EXPECT_EQ(c->sheets.sheet_hexes[s].size(), size_t(ny * nz));
      for (Index h : c->sheet_hexes(s)) EXPECT_EQ(h % nx, i);  // hex (i, j, k) = (k ny + j) nx + i
      EXPECT_FALSE(c->sheets.self_intersecting[s]);
      EXPECT_FALSE(c->sheets.closed[s]);  // its x-edges on y = 0 are boundary edges
    }
  }
}

// Fig. 2: the swept pillowed square. Its 2D dual has 3 chords: the ring through the 4 outer
// quads and two straight chords (bottom-centre-top, left-centre-right). Sweeping through
// 3 layers gives their 3 sheets (ring: 4 x 3 = 12 hexes; straight: 3 x 3 = 9) plus one
// sheet per layer (the z-edges between two levels: 5 hexes): 3 + 3 = 6 sheets.
TEST(Def3_PrimalSheet, Fig2_SweptMeshSheets) {
  auto c = check_inferred(swept_pillowed_square(3));
  ASSERT_EQ(c->sheets.count(), 6);
  std::multiset<size_t> sizes;
  for (Index s = 0; s < 6; ++s) sizes.insert(c->sheets.sheet_hexes[s].size());
  EXPECT_EQ(sizes, (std::multiset<size_t>{5, 5, 5, 9, 9, 12}));
  // The ring sheet is the sheet of the diagonal edge 0-4 (level 0): the 4 outer quads of
  // every layer (hex 5k + q, q = 1..4).
  Index ring = c->sheet_of(0, 4);
  std::vector<Index> expect;
  for (int k = 0; k < 3; ++k)
    for (int q = 1; q <= 4; ++q) expect.push_back(5 * k + q);
  EXPECT_EQ(c->sheet_hexes(ring), expect);
  for (Index s = 0; s < 6; ++s) EXPECT_FALSE(c->sheets.self_intersecting[s]);
}

// THex of a tet mesh: the hexes of tet T at its vertices w != a, through their edge group
// pointing towards a, form the sheet of tet vertex a (the layer around a's hexes); there is
// one sheet per tet vertex, and each hex lies in the sheets of the 3 other vertices of its
// tet once each (no self-intersection). Kuhn 2x2x2: 27 vertices -> 27 sheets; 48 tets ->
// 192 hexes. The centre vertex (1,1,1) is corner r = (1,1,1) - o of the cube at offset o; a
// Kuhn cube's tets through corner r are the axis orders whose path passes r: |r|!(3-|r|)!
// of them (6 for r = 000 or 111, 2 otherwise), so 6 + 6 + 3*2 + 3*2 = 24 tets, and its sheet
// has 3 x 24 = 72 hexes.
TEST(Def3_PrimalSheet, THexHasOneSheetPerTetVertex) {
  TetMesh t = kuhn_tets(2);
  auto c = check_inferred(thex(t));
  EXPECT_EQ(c->mesh.num_hexes(), 192);
  EXPECT_EQ(c->sheets.count(), 27);
  for (Index s = 0; s < c->sheets.count(); ++s) EXPECT_FALSE(c->sheets.self_intersecting[s]);
  // Centre vertex id 13 = (1 * 3 + 1) * 3 + 1. Hex 4T + i is at vertex t.tets[T][i].
  Index centre = 13;
  Index T0 = -1;
  for (Index T = 0; T < 48 && T0 < 0; ++T)
    for (int i = 0; i < 4; ++i)
      if (t.tets[T][i] == centre) T0 = T;
  ASSERT_GE(T0, 0);
  int ci = 0;
  while (t.tets[T0][ci] != centre) ++ci;
  // In hex (T0, w) for w != centre, the edge from w towards the centre: w -> mid(w, centre).
  Index w_hex = 4 * T0 + (ci + 1) % 4;
  Index w = t.tets[T0][(ci + 1) % 4];
  Index mid = kNone;
  for (Index n : c->mesh.hexes[w_hex])
    if (norm(c->mesh.nodes[n] - (t.nodes[w] + t.nodes[centre]) / 2.0) < 1e-12) mid = n;
  ASSERT_NE(mid, kNone);
  Index s = c->sheet_of(w, mid);
  EXPECT_EQ(c->sheets.sheet_hexes[s].size(), 72u);
  for (Index h : c->sheet_hexes(s)) EXPECT_NE(t.tets[h / 4][h % 4], centre);
}

// Fig. 5 mesh: 4 sheets (A, L, H swept, and the layer); A = {X, P1, P2, Q1, Q3} passes X
// through both in-plane groups, so it self-intersects; the others do not.
TEST(Def3_PrimalSheet, Fig5_SelfIntersectingSheet) {
  auto c = check_inferred(fig5_self_intersecting());
  ASSERT_EQ(c->sheets.count(), 4);
  Index A = c->sheet_of(0, 1);  // the top edge R1-R2 of X is crossed by A's stem
  EXPECT_EQ(c->sheet_hexes(A), (std::vector<Index>{0, 1, 2, 3, 5}));
  EXPECT_EQ(c->sheets.multiplicity(0, A), 2);
  EXPECT_TRUE(c->sheets.self_intersecting[A]);
  int self = 0;
  for (Index s = 0; s < 4; ++s) self += c->sheets.self_intersecting[s];
  EXPECT_EQ(self, 1);
  EXPECT_EQ(c->sheet_hexes(c->sheet_of(1, 2)), (std::vector<Index>{1, 2, 4}));  // L
  EXPECT_EQ(c->sheet_hexes(c->sheet_of(2, 3)), (std::vector<Index>{3, 4, 5}));  // H
}
