// Example-based tests of the refusals that need a particular input to happen: extraction of
// a self-intersecting sheet (the paper's Fig. 5), of a self-touching sheet (a hand-made
// doublet), and a pillow whose side is not well defined. Each input is built here, the
// comment says why it must be refused, and the test checks the exact reason and that the
// mesh is unchanged (on the HexMesh and on the incremental DynamicHexMesh path).
#include <gtest/gtest.h>

#include <algorithm>

#include "dual/sheets.hpp"
#include "mesh/examples.hpp"
#include "mesh/topology.hpp"
#include "mesh/validity.hpp"
#include "ops/dynamic_mesh.hpp"
#include "ops/extract.hpp"
#include "ops_test_util.hpp"
#include "ops/pillow.hpp"

using namespace funsheet;

namespace {

using funsheet::test::combinatorially_valid;

/// Extracting sheet s of m must be refused with `why`, leaving m and its labels as they
/// were, on both paths (HexMesh overload, incremental and global; DynamicHexMesh).
void expect_refused_unchanged(const HexMesh& m0, Index s, ExtractRefusal why) {
  for (bool global : {false, true}) {
    HexMesh m = m0;
    FaceLabels L = no_labels(m0);
    ExtractOptions opt;
    opt.verify_globally = global;
    ExtractResult r = extract_sheet(m, L, s, opt);
    EXPECT_EQ(r.refusal, why) << (global ? "global: " : "incremental: ") << r.message;
    EXPECT_NE(r.message.find(to_string(why)), std::string::npos) << r.message;
    EXPECT_EQ(m.hexes, m0.hexes);
    EXPECT_EQ(m.nodes, m0.nodes);
    EXPECT_EQ(L, no_labels(m0));
  }
  DynamicHexMesh d = make_dynamic(m0, no_labels(m0));
  EXPECT_EQ(extract_sheet(d, s).refusal, why);
  FaceLabels L;
  HexMesh c = compact(d, &L);
  EXPECT_EQ(c.hexes, m0.hexes);
  EXPECT_EQ(c.nodes, m0.nodes);
  EXPECT_EQ(L, no_labels(m0));
  EXPECT_EQ(d.live_hexes, m0.num_hexes());
}

}  // namespace

TEST(ExtractRefusal, SelfIntersectingSheetOfFig5) {
  // Fig. 5 swept through one layer: dual curve A crosses itself in quad X (hex 0), so the
  // sheet of A passes through hex 0 by both of its horizontal edge groups (x and y). Its
  // edges cannot all be collapsed: collapsing both groups of hex 0 would merge 4 of its
  // nodes into one. Refused as self-intersecting.
  const HexMesh m = examples::fig5_self_intersecting();
  ASSERT_TRUE(combinatorially_valid(m));
  Topology t = build_topology(m);
  Sheets S = primal_sheets(m, t);
  const Index A = S.hex_sheet[0][0];
  ASSERT_EQ(S.hex_sheet[0][1], A) << "hex 0 is X = A x A: both horizontal groups in A";
  ASSERT_NE(S.hex_sheet[0][2], A);  // the sweep direction is the layer's sheet
  expect_refused_unchanged(m, A, ExtractRefusal::SelfIntersecting);
}

TEST(ExtractRefusal, SelfTouchingSheetOfADoublet) {
  // Two quads glued along two consecutive edges (a "doublet": node R4 inside, in 2 quads
  // only), swept through one layer. 2D nodes: 0 R6 (0,2), 1 R4 (1,1.9), 2 R3 (2,2),
  // 3 R2 (1,3), 4 R5 (1,1); quads (counter-clockwise) X1 = (R6,R4,R3,R2) above the
  // polyline R6-R4-R3 and X2 = (R6,R5,R3,R4) below it. The dual chord through the opposite
  // edges R6R4 ~ R3R2 (in X1) and R4R6 ~ R5R3 (in X2) is {R6R4, R3R2, R3R5}: it does not
  // cross itself (each quad once) but node R3 is an end of two of its edges, R3R2 and R3R5
  // (the chord comes back to touch itself at R3). Collapsing the sheet (the chord swept)
  // would merge R3 with both R2 and R5: refused as self-touching. (The doublet is
  // combinatorially valid; X2 is not convex at R4, which does not matter to the refusal.)
  QuadMesh2 q;
  q.nodes = {{0, 2}, {1, 1.9}, {2, 2}, {1, 3}, {1, 1}};
  q.quads = {{0, 1, 2, 3}, {0, 4, 2, 1}};
  const HexMesh m = extrude(q, 1, 1.0);  // bottom nodes 0..4, top nodes 5..9
  ASSERT_TRUE(combinatorially_valid(m));
  Topology t = build_topology(m);
  Sheets S = primal_sheets(m, t);
  const Index s = S.edge_sheet[find_edge(m, t, 2, 3)];  // bottom R3R2
  EXPECT_EQ(S.edge_sheet[find_edge(m, t, 0, 1)], s);     // R6R4
  EXPECT_EQ(S.edge_sheet[find_edge(m, t, 2, 4)], s);     // R3R5
  EXPECT_EQ(S.edge_sheet[find_edge(m, t, 7, 8)], s);     // top R3R2
  EXPECT_EQ(S.sheet_edges[s].size(), 6u);                // 3 edges per layer
  for (Index h : {0, 1}) EXPECT_EQ(S.multiplicity(h, s), 1);
  expect_refused_unchanged(m, s, ExtractRefusal::SelfTouching);
}

TEST(PillowRefusal, SideIllDefinedAtAFaceInThreeHexes) {
  // Hex A = [0,1]^2 x [-1,0]; hexes B and C both stand on A's top face g (z = 0), B up to
  // z = 1 and C up to z = 2 on their own top nodes: g is shared by three hexes (the input
  // is not a valid mesh). F = {A's face y = 0 (from A), B's face y = 0 (from B)}: two
  // boundary quads sharing edge e = (0,0,0)-(1,0,0) of g, a strip whose border lies on the
  // boundary, with no pinch. Around e the walk from A crosses g into B and meets B's quad
  // from B, as if A and B were on one side; but around node (0,0,0) the side of F is not
  // well defined: A and B are joined only through g, which also belongs to C, so from A
  // the side could continue into B or into C. The side hexes at the node are therefore not
  // face-connected through two-sided faces: refused as side_ill_defined.
  //
  // On a valid mesh this refusal cannot happen once the earlier checks pass (every walk
  // around an edge of F stays in the star of its nodes and crosses only two-sided faces,
  // so it lies inside the flood of the side around each node): it guards meshes with a
  // face in three hexes, which pillow does not validate first.
  HexMesh m;
  for (double z : {-1.0, 0.0, 1.0, 2.0})
    for (auto [x, y] : {std::pair{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}})
      m.add_node({x, y, z});
  // Nodes 4 * level + k (k = 0..3 counter-clockwise from (0,0)); z = -1, 0, 1, 2.
  const Index A = m.add_hex({0, 1, 2, 3, 4, 5, 6, 7});
  const Index B = m.add_hex({4, 5, 6, 7, 8, 9, 10, 11});
  const Index C = m.add_hex({4, 5, 6, 7, 12, 13, 14, 15});
  Topology t = build_topology(m);
  const Index g = t.hex_faces[A][5];
  ASSERT_EQ(t.hex_faces[B][4], g);
  ASSERT_EQ(t.hex_faces[C][4], g);
  ASSERT_EQ(t.face_valence[g], 3);
  // Local face 2 is y = 0 ({0,1,5,4}); on the boundary for A and B.
  std::vector<HexFace> F{{A, 2}, {B, 2}};
  ASSERT_EQ(t.face_valence[t.hex_faces[A][2]], 1);
  ASSERT_EQ(t.face_valence[t.hex_faces[B][2]], 1);
  PillowResult check = check_pillow_set(m, t, F);
  EXPECT_EQ(check.refusal, PillowRefusal::SideIllDefined) << check.message;
  HexMesh m1 = m;
  FaceLabels L = no_labels(m);
  PillowResult r = pillow(m1, L, F);
  EXPECT_EQ(r.refusal, PillowRefusal::SideIllDefined) << r.message;
  EXPECT_NE(r.message.find("side_ill_defined"), std::string::npos) << r.message;
  EXPECT_EQ(m1.hexes, m.hexes);
  EXPECT_EQ(m1.nodes, m.nodes);
  EXPECT_EQ(L, no_labels(m));
}

TEST(ExtractRefusal, AnInputDoubletLeftAsItWasIsNotRefused) {
  // Found by ExtractProperties.IncrementalSequenceAgreesWithGlobalRebuild on a mesh of the
  // doublets generator (properties/generators.hpp; shrunk to a 1 x 4 column, one layer): the
  // global path refused an extraction as low_valence_edge for the doublet's interior edge,
  // which the collapse does not touch, while the incremental path accepted it. An interior
  // edge in 2 hexes that the input already had, left as it was, is not the collapse's doing:
  // both paths accept. The column: unit quads of [0,1] x [0,4], the bottom one (a, b, c, d) =
  // (0,0), (1,0), (1,1), (0,1) split along a-c by p (node 10) into the doublet (a, b, c, p),
  // (a, p, c, d); swept through one layer (bottom nodes 0..10, top 11..21). p's vertical edge
  // (10, 21) is interior, in 2 hexes. The sheet extracted: the top row's vertical edges.
  QuadMesh2 q;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 1; ++i) q.nodes.push_back({static_cast<double>(i), static_cast<double>(j)});
  q.nodes.push_back({0.625, 0.375});
  q.quads = {{0, 1, 3, 10}, {0, 10, 3, 2}, {2, 3, 5, 4}, {4, 5, 7, 6}, {6, 7, 9, 8}};
  const HexMesh m0 = extrude(q, 1, 1.0);
  ASSERT_TRUE(combinatorially_valid(m0));
  const Topology t0 = build_topology(m0);
  const Index doublet = find_edge(m0, t0, 10, 21);
  ASSERT_NE(doublet, kNone);
  ASSERT_FALSE(t0.is_boundary_edge[doublet]);
  ASSERT_EQ(t0.edge_hexes[doublet].size(), 2u);
  const Sheets S = primal_sheets(m0, t0);
  const Index s = S.edge_sheet[find_edge(m0, t0, 6, 8)];  // (0,3)-(0,4), bottom
  for (bool global : {false, true}) {
    HexMesh m = m0;
    FaceLabels L = no_labels(m0);
    ExtractOptions opt;
    opt.verify_globally = global;
    ExtractResult r = extract_sheet(m, L, s, opt);
    ASSERT_TRUE(r.ok()) << (global ? "global: " : "incremental: ") << r.message;
    EXPECT_EQ(m.num_hexes(), m0.num_hexes() - 1);
    const Topology t = build_topology(m);
    const Index e = find_edge(m, t, r.node_map[10], r.node_map[21]);
    ASSERT_NE(e, kNone);
    EXPECT_FALSE(t.is_boundary_edge[e]);
    EXPECT_EQ(t.edge_hexes[e].size(), 2u);  // the doublet as it was
  }
  // Every sheet of the column gets the same verdict on both paths.
  for (Index x = 0; x < S.count(); ++x) {
    HexMesh a = m0, b = m0;
    FaceLabels La = no_labels(m0), Lb = no_labels(m0);
    ExtractOptions global;
    global.verify_globally = true;
    EXPECT_EQ(extract_sheet(a, La, x).refusal, extract_sheet(b, Lb, x, global).refusal) << "sheet " << x;
  }
}
