// Def. 4 (primal chord) on the paper's examples: Fig. 3 (chords and the sheets whose
// intersection they are), box grids, the swept mesh, THex, Fig. 5's self-intersection chord.
#include <gtest/gtest.h>

#include "figures.hpp"

using namespace funsheet;
using namespace funsheet::test;

// Box grid: the chords are the columns along x (one per (j, k)), y and z:
// nx ny + ny nz + nz nx chords. The column along x at (j, k) is the intersection of the
// y-layer j and the z-layer k (Fig. 3).
TEST(Def4_PrimalChord, Fig3_ChordsOfABoxGridAndTheirSheets) {
  for (auto [nx, ny, nz] : {std::array{1, 1, 1}, std::array{2, 3, 4}}) {
    auto c = check_inferred(box_grid(nx, ny, nz));
    GridIds id{nx, ny, nz};
    EXPECT_EQ(c->chords.count(), nx * ny + ny * nz + nz * nx);
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) {
        Index k_chord = c->chords.hex_chord[id.hex(0, j, k)][0];
        std::vector<Index> col;
        for (int i = 0; i < nx; ++i) col.push_back(id.hex(i, j, k));
        EXPECT_EQ(c->chord_hexes(k_chord), col);
        Index yj = c->sheet_of(id.node(0, j, 0), id.node(0, j + 1, 0));
        Index zk = c->sheet_of(id.node(0, 0, k), id.node(0, 0, k + 1));
        EXPECT_EQ(c->chords.chord_sheets[k_chord],
                  (std::array<Index, 2>{std::min(yj, zk), std::max(yj, zk)}));
      }
  }
}

// Swept pillowed square, 3 layers: per layer the 3 chords of the 2D mesh (ring, two
// straight) = 9, plus one z-column per 2D quad = 5: 14 chords.
TEST(Def4_PrimalChord, SweptMeshChords) {
  auto c = check_inferred(swept_pillowed_square(3));
  EXPECT_EQ(c->chords.count(), 14);
  // The z-column of the centre quad: hexes 0, 5, 10, in the two straight sheets.
  Index col = c->chords.hex_chord[0][2];
  EXPECT_EQ(c->chord_hexes(col), (std::vector<Index>{0, 5, 10}));
  Index s1 = c->sheet_of(4, 5), s2 = c->sheet_of(5, 6);
  EXPECT_EQ(c->chords.chord_sheets[col], (std::array<Index, 2>{std::min(s1, s2), std::max(s1, s2)}));
}

// THex: the chord of tet edge (a, b) is the intersection of the sheets of a and b: the hexes
// of the tets around (a, b) at their two other vertices. One chord per tet edge. Kuhn 1x1x1:
// 12 cube edges + 6 face diagonals + 1 main diagonal = 19 chords. Kuhn 2x2x2: 54 lattice
// edges + 36 face diagonals (one per unit square) + 8 main diagonals = 98.
TEST(Def4_PrimalChord, THexHasOneChordPerTetEdge) {
  EXPECT_EQ(check_inferred(thex(kuhn_tets(1)))->chords.count(), 19);
  EXPECT_EQ(check_inferred(thex(kuhn_tets(2)))->chords.count(), 98);
}

// Fig. 5 mesh: the z-column of X is the self-intersection of sheet A (its two sheets are A
// and A); 9 chords = 6 z-columns + the 3 swept dual curves A, L, H.
TEST(Def4_PrimalChord, Fig5_SelfIntersectionChord) {
  auto c = check_inferred(fig5_self_intersecting());
  EXPECT_EQ(c->chords.count(), 9);
  Index A = c->sheet_of(0, 1);
  Index col = c->chords.hex_chord[0][2];
  EXPECT_EQ(c->chords.chord_sheets[col], (std::array<Index, 2>{A, A}));
  // The swept A chord passes X twice: once along each in-plane axis.
  EXPECT_EQ(c->chords.hex_chord[0][0], c->chords.hex_chord[0][1]);
}
