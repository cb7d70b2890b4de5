// Def. 14 (fundamental mesh) on box grids, padded grids, L grids, THex meshes and the
// paper's vertex figures (Fig. 10: a corner in one hex; Fig. 11: a 4-valent vertex in 2 or
// 4 hexes), plus Fig. 5's mesh which is not fundamental.
#include <gtest/gtest.h>

#include "figures.hpp"

using namespace funsheet;
using namespace funsheet::test;

namespace {
int count_level1_sheets(const FundamentalReport& r) {
  int n = 0;
  for (const auto& s : r.levels.sheets) n += !s.level1.empty();
  return n;
}
int curves_at(const Checked& c, Index node) {
  std::set<int> k;
  for (Index e = 0; e < c.topo.num_edges(); ++e)
    if ((c.topo.edges[e][0] == node || c.topo.edges[e][1] == node) && c.assoc.edge_curve[e] >= 0)
      k.insert(c.assoc.edge_curve[e]);
  return static_cast<int>(k.size());
}
}  // namespace

// Box grids (spec/DEFINITIONS.md): nx+ny+nz sheets, nx ny + ny nz + nz nx chords; fundamental with
// 6 level 1 sheets (the 6 boundary layers, distinct when every n >= 2); 1x1x1: 3 sheets,
// each level 1 for two opposite faces.
TEST(Def14_FundamentalMesh, BoxGridsAreFundamental) {
  for (auto [nx, ny, nz] : {std::array{2, 2, 2}, std::array{2, 3, 4}, std::array{5, 2, 3}}) {
    auto c = check_inferred(box_grid(nx, ny, nz));
    EXPECT_TRUE(c->report.fundamental);
    EXPECT_TRUE(c->report.violations.empty());
    EXPECT_EQ(count_level1_sheets(c->report), 6);
    // Every curve: 2 level 3 sheets (the two boundary layers meeting there).
    for (const auto& l3 : c->report.levels.curve_level3) EXPECT_EQ(l3.size(), 2u);
  }
  auto one = check_inferred(box_grid(1, 1, 1));
  EXPECT_TRUE(one->report.fundamental);
  EXPECT_EQ(count_level1_sheets(one->report), 3);
  for (const auto& s : one->report.levels.sheets) EXPECT_EQ(s.level1.size(), 2u);
}

// Padded grids: padding adds one sheet (the pad) and, per the quad chords of the box's
// boundary (one ring around the box per slab: nx + ny + nz rings), one chord in the pad per
// ring; the grid's chords are extended through the pads at both ends. So nx+ny+nz+1 sheets
// and nx ny + ny nz + nz nx + nx + ny + nz chords. The pad is level 1 for all 6 surfaces;
// the mesh stays fundamental; each curve now has 2 hexes around it and 2 level 3 sheets.
TEST(Def14_FundamentalMesh, PaddedGridsAreFundamental) {
  for (auto [nx, ny, nz] : {std::array{1, 1, 1}, std::array{2, 3, 4}}) {
    auto c = check_inferred(pad_boundary(box_grid(nx, ny, nz)));
    EXPECT_EQ(c->sheets.count(), nx + ny + nz + 1);
    EXPECT_EQ(c->chords.count(), nx * ny + ny * nz + nz * nx + nx + ny + nz);
    EXPECT_TRUE(c->report.fundamental) << (c->report.violations.empty() ? "" : c->report.violations[0].reason);
    EXPECT_EQ(count_level1_sheets(c->report), 1);
    Index pad = c->sheets.hex_sheet[nx * ny * nz][2];
    EXPECT_EQ(c->report.levels.sheets[pad].level1.size(), 6u);
    for (int k = 0; k < c->assoc.num_curves(); ++k) {
      EXPECT_EQ(c->report.levels.curve_level3[k].size(), 2u);
      Index e = kNone;
      for (Index x = 0; x < c->topo.num_edges() && e == kNone; ++x)
        if (c->assoc.edge_curve[x] == k) e = x;
      EXPECT_EQ(c->topo.edge_hexes[e].size(), 2u);
    }
  }
}

// Is a plain L grid fundamental? Derivation for the L of 3 unit cells (one layer): every
// surface is captured at level 1: bottom/top by the single z-layer (all 3 hexes), x = 0 and
// the concave x = 1 face (of cell (0,1)) by the x-layer i = 0 = {(0,0), (0,1)}, x = 2 by
// i = 1 = {(1,0)}; y symmetric. Every curve is a straight row of cells whose column along
// the curve contains H_c once each, and that column lies in the capturing sheet. So yes.
// Refined by 2, the concave faces are captured at level 2 (Fig. 7) and it stays fundamental.
TEST(Def14_FundamentalMesh, LGridIsFundamental) {
  auto c = check_inferred(l_shape(1));
  EXPECT_TRUE(c->report.fundamental);
  EXPECT_EQ(c->sheets.count(), 5);  // x: i = 0, 1; y: j = 0, 1; z: k = 0
  int level2 = 0;
  for (const auto& s : c->report.levels.sheets) level2 += !s.level2.empty();
  EXPECT_EQ(level2, 0);
  auto r = check_inferred(l_shape(2));
  EXPECT_TRUE(r->report.fundamental);
}

// THex (docs/operations.md): a boundary hex of THex lies in the sheet of the tet vertex opposite its
// boundary triangle, so a surface is captured only when all its triangles' tets share that
// opposite vertex. One Kuhn cube: x = 0's two triangles both belong to tets whose fourth
// vertex is (1,1,1) (x is the last axis of their paths), and likewise for y = 0, z = 0;
// x = 1, y = 1, z = 1 have (0,0,0) opposite: fundamental. 2x2x2 Kuhn cubes: x = 0 has 8
// triangles whose opposite vertices differ: no surface is captured: 6 Def. 14 (1) violations.
TEST(Def14_FundamentalMesh, THexOfKuhnTets) {
  auto one = check_inferred(thex(kuhn_tets(1)));
  EXPECT_EQ(one->assoc.num_surfaces, 6);
  EXPECT_TRUE(one->report.fundamental);
  EXPECT_EQ(count_level1_sheets(one->report), 2);
  auto two = check_inferred(thex(kuhn_tets(2)));
  EXPECT_EQ(two->assoc.num_surfaces, 6);
  EXPECT_FALSE(two->report.fundamental);
  EXPECT_EQ(count_violations(two->report, "Def. 14 (1)"), 6);
  for (const Violation& v : two->report.violations)
    if (v.definition == "Def. 14 (1)") EXPECT_NE(v.reason.find("not in sheet"), std::string::npos) << v.reason;
}

// Fig. 5's mesh is not fundamental: top and right are not captured (sheet A passes X twice).
TEST(Def14_FundamentalMesh, Fig5MeshIsNotFundamental) {
  auto c = check_inferred(fig5_self_intersecting());
  EXPECT_FALSE(c->report.fundamental);
  EXPECT_EQ(count_violations(c->report, "Def. 14 (1)"), 2);
  for (const Violation& v : c->report.violations)
    if (v.definition == "Def. 14 (1)") EXPECT_NE(v.reason.find("more than once: 0"), std::string::npos);
}

// Fig. 10: a box corner is a vertex in exactly one hex, the intersection of the three level
// 1 sheets of its surfaces; its three chords are the fundamental chords of its three curves.
TEST(Def14_FundamentalMesh, Fig10_CornerInOneHex) {
  auto c = check_inferred(box_grid(3, 3, 3));
  GridIds id{3, 3, 3};
  Index v = id.node(0, 0, 0), h = id.hex(0, 0, 0);
  ASSERT_GE(c->assoc.node_vertex[v], 0);
  ASSERT_EQ(c->topo.node_hexes[v].size(), 1u);
  std::set<Index> capturers;
  for (int lf : {0, 2, 4}) capturers.insert(c->report.levels.surfaces[c->surface_at(h, lf)].sheet);
  EXPECT_EQ(capturers, (std::set<Index>{c->sheets.hex_sheet[h][0], c->sheets.hex_sheet[h][1], c->sheets.hex_sheet[h][2]}));
  for (Index P : capturers) EXPECT_FALSE(c->report.levels.sheets[P].level1.empty());
  std::set<Index> fundamental;
  for (int k = 0; k < c->assoc.num_curves(); ++k) {
    bool at_v = false;
    for (Index e = 0; e < c->topo.num_edges(); ++e)
      at_v |= c->assoc.edge_curve[e] == k && (c->topo.edges[e][0] == v || c->topo.edges[e][1] == v);
    if (at_v) for (auto& kc : c->report.levels.curves[k]) fundamental.insert(kc.chord);
  }
  EXPECT_EQ(fundamental, (std::set<Index>{c->chords.hex_chord[h][0], c->chords.hex_chord[h][1], c->chords.hex_chord[h][2]}));
}

// Fig. 11a: the 4-valent vertex (1,-.5,2) in 2 hexes: both roofs captured by the z-layer
// (with the bottom), both fronts by the y-layer (with the back), left/right by the x-layers:
// all level 1; every curve at the vertex is a column of one hex. Fundamental.
// Fig. 11b: the raised centre is a 4-valent vertex in 4 hexes; the one z-layer captures the
// 4 roof quads (and the bottom) at level 1, and each ridge's chords lie in it and an
// x- or y-layer (4 level 3 sheets around the vertex). Fundamental.
TEST(Def14_FundamentalMesh, Fig11_FourValentVertex) {
  auto a = check_inferred(fig11a_vertex_in_two_hexes());
  Index va = node_at(a->mesh, {1, -.5, 2});
  EXPECT_EQ(a->assoc.num_surfaces, 8);
  ASSERT_GE(a->assoc.node_vertex[va], 0);
  EXPECT_EQ(curves_at(*a, va), 4);
  EXPECT_EQ(a->topo.node_hexes[va].size(), 2u);
  EXPECT_TRUE(a->report.fundamental) << (a->report.violations.empty() ? "" : a->report.violations[0].reason);

  auto b = check_inferred(fig11b_vertex_in_four_hexes());
  Index vb = node_at(b->mesh, {1, 1, 2});
  EXPECT_EQ(b->assoc.num_surfaces, 9);
  ASSERT_GE(b->assoc.node_vertex[vb], 0);
  EXPECT_EQ(curves_at(*b, vb), 4);
  EXPECT_EQ(b->topo.node_hexes[vb].size(), 4u);
  EXPECT_TRUE(b->report.fundamental);
  Index zlayer = b->sheets.hex_sheet[0][2];
  EXPECT_EQ(b->report.levels.sheets[zlayer].level1.size(), 5u);
  std::set<Index> l3;
  for (int k = 0; k < b->assoc.num_curves(); ++k) {
    bool ridge = false;
    for (Index e = 0; e < b->topo.num_edges(); ++e)
      ridge |= b->assoc.edge_curve[e] == k && (b->topo.edges[e][0] == vb || b->topo.edges[e][1] == vb);
    if (ridge)
      for (Index P : b->report.levels.curve_level3[k]) if (P != zlayer) l3.insert(P);
  }
  EXPECT_EQ(l3.size(), 4u);
}

// Fig. 2's swept pillowed square is fundamental: the ring sheet captures the 4 sides at
// level 1, the bottom and top layers the two caps.
TEST(Def14_FundamentalMesh, SweptMeshIsFundamental) {
  auto c = check_inferred(swept_pillowed_square(3));
  EXPECT_TRUE(c->report.fundamental);
  Index ring = c->sheet_of(0, 4);
  EXPECT_EQ(c->report.levels.sheets[ring].level1.size(), 4u);
}
