// The paper's example meshes (mesh/examples.hpp): each has the property its figure shows.
// Expected counts are derived by hand in the comments, from the construction.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "dual/sheets.hpp"
#include "mesh/examples.hpp"
#include "mesh/reference_hex.hpp"
#include "mesh/topology.hpp"
#include "mesh/validity.hpp"

using namespace funsheet;

namespace {

struct Dual {
  HexMesh m;
  Topology t;
  Sheets s;
  Chords c;
  explicit Dual(HexMesh mesh) : m(std::move(mesh)), t(build_topology(m)), s(primal_sheets(m, t)), c(primal_chords(m, t, s)) {}
};

/// The node at position p (within 1e-9), or kNone.
Index node_at(const HexMesh& m, Vec3 p) {
  for (Index n = 0; n < m.num_nodes(); ++n)
    if (norm(m.nodes[n] - p) < 1e-9) return n;
  return kNone;
}

/// The sheets transversal to the boundary faces whose 4 nodes satisfy `on`: per such face of
/// hex h (local face f, orthogonal to axis a) the sheet of h's edge group a (Def. 9's "simply
/// connected locally": the layer parallel to the surface).
template <class Pred>
std::set<Index> transversal_sheets(const Dual& d, Pred on, int* faces = nullptr) {
  std::set<Index> out;
  int count = 0;
  for (Index f : d.t.boundary_faces) {
    bool all = true;
    for (Index n : d.t.faces[f]) all = all && on(d.m.nodes[n]);
    if (!all) continue;
    ++count;
    HexFace hf = d.t.face_hexes[f][0];
    out.insert(d.s.hex_sheet[hf.hex][ref::face_axis(hf.local)]);
  }
  if (faces) *faces = count;
  return out;
}

}  // namespace

TEST(Examples, EveryExampleIsAValidPositiveMesh) {
  for (const auto& e : examples::all()) {
    HexMesh m = e.build();
    Topology t = build_topology(m);
    EXPECT_TRUE(validate(m, t).empty()) << e.name;
    for (Index h = 0; h < m.num_hexes(); ++h) EXPECT_GT(scaled_jacobian(m, h), 0.0) << e.name << " hex " << h;
    EXPECT_EQ(&examples::find(e.name), &e);
  }
  EXPECT_THROW(examples::find("no_such_example"), Error);
}

TEST(Examples, Fig1SingleHexHasThreeSheetsOfFourEdges) {
  Dual d(examples::single_hex());
  ASSERT_EQ(d.s.count(), 3);
  ASSERT_EQ(d.c.count(), 3);
  for (Index s = 0; s < 3; ++s) EXPECT_EQ(d.s.sheet_edges[s].size(), 4u);
}

TEST(Examples, Fig2SweptDiscSheets) {
  Dual d(examples::swept_disc());
  // O-grid with a 4 x 4 core and 2 rings of 16 quads: 16 + 32 = 48 quads, 3 layers.
  EXPECT_EQ(d.m.num_hexes(), 48 * 3);
  // 2D chords: 2 closed rings + 4 core columns + 4 core rows (each running out through the
  // rings to the circle on both sides) = 10 sheets across the sweep, plus 3 sweep layers.
  EXPECT_EQ(d.s.count(), 13);
  for (Index s = 0; s < d.s.count(); ++s) EXPECT_FALSE(d.s.self_intersecting[s]);
}

TEST(Examples, Fig3ChordGridCounts) {
  Dual d(examples::chord_grid());
  // 4 x 3 x 3 grid: nx+ny+nz = 10 sheets, nx*ny+ny*nz+nz*nx = 12+9+12 = 33 chords.
  EXPECT_EQ(d.s.count(), 10);
  EXPECT_EQ(d.c.count(), 33);
}

TEST(Examples, Fig4OneSheetVersusFourSheetsOnTheCurvedSurface) {
  auto lateral = [](const Vec3& p) { return std::abs(std::hypot(p.x, p.y) - 1) < 1e-9; };
  int faces = 0;
  Dual a(examples::capture_one_sheet());
  EXPECT_EQ(transversal_sheets(a, lateral, &faces).size(), 1u);
  EXPECT_EQ(faces, 16 * 2);  // 16 quads around the circle, 2 layers
  Dual b(examples::capture_many_sheets());
  // The 4 x 4 mapped grid: its four outer rows and columns each meet the circle.
  EXPECT_EQ(transversal_sheets(b, lateral, &faces).size(), 4u);
  EXPECT_EQ(faces, 16 * 2);
}

TEST(Examples, Fig5SheetAlongTheTopSelfIntersects) {
  Dual d(examples::self_intersecting());
  // Six crossings (X, P1, P2, Q1, Q2, Q3), one layer: 6 hexes; the dual curves A, L, H swept
  // plus the one layer: 4 sheets.
  EXPECT_EQ(d.m.num_hexes(), 6);
  EXPECT_EQ(d.s.count(), 4);
  int si = 0;
  Index bad = kNone;
  for (Index s = 0; s < d.s.count(); ++s)
    if (d.s.self_intersecting[s]) ++si, bad = s;
  ASSERT_EQ(si, 1);
  // Every hex with a face on the top (y = 0.7) lies in that sheet through the transversal
  // group, and one of them (X) lies in it twice: Def. 9's local simplicity fails.
  auto top = [](const Vec3& p) { return std::abs(p.y - 0.7) < 1e-9; };
  EXPECT_EQ(transversal_sheets(d, top), std::set<Index>{bad});
  EXPECT_EQ(d.s.multiplicity(0, bad), 2);  // hex 0 is X
  int twice = 0;
  for (Index h : d.s.sheet_hexes[bad]) twice += d.s.multiplicity(h, bad) == 2;
  EXPECT_EQ(twice, 1);
}

TEST(Examples, Fig10CornerInOneHexOfThreeBoundaryLayers) {
  Dual d(examples::corner_grid());
  Index v = node_at(d.m, {3, 3, 3});
  ASSERT_NE(v, kNone);
  ASSERT_EQ(d.t.node_hexes[v].size(), 1u);
  Index h = d.t.node_hexes[v][0];
  std::set<Index> three(d.s.hex_sheet[h].begin(), d.s.hex_sheet[h].end());
  EXPECT_EQ(three.size(), 3u);
  for (Index s : three) EXPECT_EQ(d.s.sheet_hexes[s].size(), 9u);  // a 3 x 3 boundary layer
}

TEST(Examples, Fig11FourValentVertexInTwoOrFourHexes) {
  Dual a(examples::vertex4_two_hexes());
  // Two hexes side by side: one x-sheet each, one y-sheet and one z-sheet shared.
  EXPECT_EQ(a.s.count(), 4);
  Index v = node_at(a.m, {1, -0.5, 2});
  ASSERT_NE(v, kNone);
  EXPECT_EQ(a.t.node_hexes[v].size(), 2u);
  Dual b(examples::vertex4_four_hexes());
  EXPECT_EQ(b.s.count(), 5);  // 2 + 2 + 1 for a 2 x 2 x 1 grid
  Index apex = node_at(b.m, {1, 1, 2});
  ASSERT_NE(apex, kNone);
  EXPECT_EQ(b.t.node_hexes[apex].size(), 4u);
}

TEST(Examples, Fig13CornerCurveInOneTwoThreeHexes) {
  Dual t1(examples::curve_type1()), t2(examples::curve_type2()), t3(examples::curve_type3());
  auto hexes_at = [](const Dual& d, Vec3 p) {
    Index n = node_at(d.m, p);
    return n == kNone ? -1 : static_cast<int>(d.t.node_hexes[n].size());
  };
  EXPECT_EQ(hexes_at(t1, {1, 1, 0}), 1);
  EXPECT_EQ(hexes_at(t2, {3, 3, 0}), 2);  // the pillowed square's corner: right and top quads
  EXPECT_EQ(hexes_at(t3, {2, 2, 0}), 3);  // the L's concave corner
  // The pillowed square: one sheet (the closed padding chord, swept) is transversal to both
  // sides x = 0 and x = 3: it runs around the corners (Type 2), through the 4 outer quads.
  int left_faces = 0, right_faces = 0;
  auto left = transversal_sheets(t2, [](const Vec3& p) { return std::abs(p.x) < 1e-9; }, &left_faces);
  auto right = transversal_sheets(t2, [](const Vec3& p) { return std::abs(p.x - 3) < 1e-9; }, &right_faces);
  EXPECT_EQ(left_faces, 1);  // one boundary quad on each side
  EXPECT_EQ(right_faces, 1);
  ASSERT_EQ(left.size(), 1u);
  EXPECT_EQ(left, right);
  EXPECT_EQ(t2.s.sheet_hexes[*left.begin()].size(), 4u);
}

TEST(DualQuadMesh, GridArrangementGivesTheGrid) {
  // Two vertical and one horizontal chord across a 3 x 2 domain: 2 crossings, 2 quads;
  // nodes are the 6 regions; a disc: V - E + F = 1 with E = 4 boundary ends... counted below.
  QuadMesh2 q = dual_quad_mesh(3, 2, {{{1, 0}, {1, 2}}, {{2, 0}, {2, 2}}, {{0, 1}, {3, 1}}});
  EXPECT_EQ(q.quads.size(), 2u);
  EXPECT_EQ(q.nodes.size(), 6u);
  std::set<std::pair<Index, Index>> edges;
  for (const auto& f : q.quads)
    for (int k = 0; k < 4; ++k) edges.insert(std::minmax(f[k], f[(k + 1) % 4]));
  EXPECT_EQ(static_cast<int>(q.nodes.size()) - static_cast<int>(edges.size()) + static_cast<int>(q.quads.size()), 1);
  // Counter-clockwise quads: positive signed area.
  for (const auto& f : q.quads) {
    double a = 0;
    for (int k = 0; k < 4; ++k) {
      auto p = q.nodes[f[k]], r = q.nodes[f[(k + 1) % 4]];
      a += p[0] * r[1] - p[1] * r[0];
    }
    EXPECT_GT(a, 0);
  }
}

TEST(DualQuadMesh, RejectsArrangementsWithoutADual) {
  // A chord ending inside the domain.
  EXPECT_THROW(dual_quad_mesh(4, 4, {{{0, 2}, {2, 2}}}), Error);
  // A chord ending on another chord inside the domain.
  EXPECT_THROW(dual_quad_mesh(4, 4, {{{0, 2}, {4, 2}}, {{2, 0}, {2, 2}}}), Error);
  // A chord along the boundary.
  EXPECT_THROW(dual_quad_mesh(4, 4, {{{0, 0}, {4, 0}}}), Error);
  // A single chord: the crossing-free arrangement has a region in no quad.
  EXPECT_THROW(dual_quad_mesh(4, 4, {{{0, 2}, {4, 2}}}), Error);
}
