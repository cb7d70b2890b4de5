// Unit tests of extract_sheets (ops/extract_sheets.hpp): a set of sheets extracted at once.
// Expected counts are derived by hand in the comments.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "dual/sheets.hpp"
#include "extract_sequence.hpp"
#include "geom_generators.hpp"
#include "mesh/examples.hpp"
#include "mesh/grid.hpp"
#include "mesh/reference_hex.hpp"
#include "mesh/topology.hpp"
#include "ops/extract_sheets.hpp"
#include "ops/pillow.hpp"
#include "ops_test_util.hpp"

using namespace funsheet;
using funsheet::test::combinatorially_valid;
using funsheet::testing::box_side_labels;

namespace {

/// The layer of a box grid whose edges join nodes a and b.
Index layer(const HexMesh& m, const Topology& t, const Sheets& s, Index a, Index b) {
  const Index e = find_edge(m, t, a, b);
  EXPECT_NE(e, kNone);
  return s.edge_sheet[e];
}

/// Node (i, j, k) of box_grid(nx, ny, ...).
Index node(int nx, int ny, int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); }

bool has_defect(const ExtractSetResult& r, ExtractRefusal code) {
  return std::any_of(r.defects.begin(), r.defects.end(), [&](const QuotientDefect& d) { return d.code == code; });
}

}  // namespace

TEST(ExtractSheets, GridLayersAtOnceAndInEveryOrder) {
  // 4x3x2 grid of [0,4]x[0,3]x[0,2], labelled box: 4 + 3 + 2 = 9 sheets. The x-layers
  // [0,1] and [2,3] and the y-layer [1,2] at once leave a 2x2x2 grid: 8 hexes, 27 nodes, 6
  // sheets. Nodes on x = 0 (surface 0) merge with volume or surface nodes at x = 1 and keep
  // their place, so the box keeps its extent.
  HexMesh m = box_grid(4, 3, 2, {4, 3, 2});
  FaceLabels L = box_side_labels(m);
  const Topology t = build_topology(m);
  const Sheets S = primal_sheets(m, t);
  const std::vector<Index> set{layer(m, t, S, node(4, 3, 0, 0, 0), node(4, 3, 1, 0, 0)),
                               layer(m, t, S, node(4, 3, 2, 0, 0), node(4, 3, 3, 0, 0)),
                               layer(m, t, S, node(4, 3, 0, 1, 0), node(4, 3, 0, 2, 0))};
  const HexMesh m0 = m;
  const FaceLabels L0 = L;
  ExtractSetResult r = extract_sheets(m, L, t, S, set);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(m.num_hexes(), 8);
  EXPECT_EQ(m.num_nodes(), 27);
  EXPECT_TRUE(combinatorially_valid(m));
  EXPECT_EQ(primal_sheets(m, build_topology(m)).count(), 6);
  double lo = 1e9, hi = -1e9;
  for (const Vec3& p : m.nodes) {
    lo = std::min(lo, p.x);
    hi = std::max(hi, p.x);
  }
  EXPECT_EQ(lo, 0.0);
  EXPECT_EQ(hi, 4.0);
  // Each of the 6 orders of single extractions gives the same hexes and labels.
  const test::Named named = test::name_by_input(m0, m, L, r.quotient.node_map, r.quotient.hex_map);
  std::vector<size_t> order{0, 1, 2};
  do {
    test::Sequence q = test::extract_in_sequence(m0, L0, S, set, order);
    ASSERT_EQ(q.refusal, ExtractRefusal::None) << q.message;
    const test::Named seq = test::name_by_input(m0, q.mesh, q.labels, q.node_map, q.hex_map);
    EXPECT_EQ(seq.hexes, named.hexes);
    EXPECT_EQ(seq.labels, named.labels);
  } while (std::next_permutation(order.begin(), order.end()));
}

TEST(ExtractSheets, LabelsAreCarriedOntoTheMergedFaces) {
  // 3x1x1 grid; its interior faces on x = 1 carry cut label C. Contracting the x-layer
  // [1,2] glues the faces x = 1 (C) and x = 2 (no label): the face between the two hexes
  // left carries C. Contracting the layer [0,1] glues x = 1 onto the boundary face x = 0:
  // the result's face there is on the boundary and carries surface 0.
  const int C = kCutLabelBase + 5;
  HexMesh m0 = box_grid(3, 1, 1, {3, 1, 1});
  FaceLabels L0 = box_side_labels(m0);
  L0[0][1] = C;  // hex 0's x-max face, hex 1's x-min face: the faces x = 1
  L0[1][0] = C;
  const Topology t = build_topology(m0);
  const Sheets S = primal_sheets(m0, t);
  {
    HexMesh m = m0;
    FaceLabels L = L0;
    const std::vector<Index> set{layer(m0, t, S, node(3, 1, 1, 0, 0), node(3, 1, 2, 0, 0))};
    ExtractSetResult r = extract_sheets(m, L, t, S, set);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_EQ(m.num_hexes(), 2);
    EXPECT_EQ(L[r.quotient.hex_map[0]][1], C);
    EXPECT_EQ(L[r.quotient.hex_map[2]][0], C);
  }
  {
    HexMesh m = m0;
    FaceLabels L = L0;
    const std::vector<Index> set{layer(m0, t, S, node(3, 1, 0, 0, 0), node(3, 1, 1, 0, 0))};
    ExtractSetResult r = extract_sheets(m, L, t, S, set);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(L[r.quotient.hex_map[1]][0], 0);  // x = 0 side
  }
  {
    // The mirror image: C on the faces x = 2, the layer [2,3] glues them onto the boundary
    // face x = 3 (surface 1); the boundary label wins whichever face comes first.
    HexMesh m = m0;
    FaceLabels L = box_side_labels(m0);
    L[1][1] = C;
    L[2][0] = C;
    const std::vector<Index> set{layer(m0, t, S, node(3, 1, 2, 0, 0), node(3, 1, 3, 0, 0))};
    ExtractSetResult r = extract_sheets(m, L, t, S, set);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(L[r.quotient.hex_map[1]][1], 1);  // x = 3 side
  }
}

TEST(ExtractSheets, MergedNodesGoWherePlaceSays) {
  // 1x1x3 grid of [0,1]x[0,1]x[0,3], labelled box: the middle z-layer [1,2] merges each
  // node of the z = 1 ring with the one above it on z = 2. Both lie on the same vertical
  // curve of the box (two side surfaces), so each of the 4 classes is placed by `place`,
  // from the mean of its two nodes (z = 1.5).
  HexMesh m = box_grid(1, 1, 3, {1, 1, 3});
  FaceLabels L = box_side_labels(m);
  const Topology t = build_topology(m);
  const Sheets S = primal_sheets(m, t);
  const std::vector<Index> set{layer(m, t, S, node(1, 1, 0, 0, 1), node(1, 1, 0, 0, 2))};
  ExtractSetOptions opt;
  std::vector<std::vector<int>> asked;
  opt.contract.place = [&](const std::vector<int>& e, const Vec3& p) {
    asked.push_back(e);
    EXPECT_DOUBLE_EQ(p.z, 1.5);
    return Vec3{p.x, p.y, 7.0};
  };
  ExtractSetResult r = extract_sheets(m, L, t, S, set, opt);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(asked.size(), 4u);  // the four classes of the z = 1 and z = 2 rings
  for (const auto& e : asked) EXPECT_EQ(e.size(), 2u);  // each on a vertical curve
  int at7 = 0;
  for (const Vec3& p : m.nodes) at7 += p.z == 7.0;
  EXPECT_EQ(at7, 4);
}

TEST(ExtractSheets, RefusalsNameTheirCodeAndLeaveTheMeshUntouched) {
  HexMesh m = box_grid(2, 2, 1, {2, 2, 1});
  FaceLabels L = no_labels(m);
  const Topology t = build_topology(m);
  const Sheets S = primal_sheets(m, t);
  const HexMesh m0 = m;
  auto untouched = [&] {
    EXPECT_EQ(m.hexes, m0.hexes);
    EXPECT_EQ(m.nodes, m0.nodes);
    EXPECT_EQ(L, no_labels(m0));
  };
  // The z-layer of a one-hex-thick 2x2x1 grid: both faces across it on the boundary.
  const Index z = layer(m, t, S, node(2, 2, 0, 0, 0), node(2, 2, 0, 0, 1));
  ExtractSetResult r = extract_sheets(m, L, t, S, std::vector<Index>{z});
  EXPECT_EQ(r.refusal, ExtractRefusal::CollapsesThinPart) << r.message;
  EXPECT_NE(r.message.find("collapses_thin_part"), std::string::npos);
  untouched();
  // Both x-layers: no hex left (unlabelled: no vertex to protect).
  const std::vector<Index> xs{layer(m, t, S, node(2, 2, 0, 0, 0), node(2, 2, 1, 0, 0)),
                              layer(m, t, S, node(2, 2, 1, 0, 0), node(2, 2, 2, 0, 0))};
  r = extract_sheets(m, L, t, S, xs);
  EXPECT_EQ(r.refusal, ExtractRefusal::EmptyResult) << r.message;
  untouched();
  // Protected, and ids out of range.
  ExtractSetOptions opt;
  opt.protected_sheets = {xs[1]};
  EXPECT_EQ(extract_sheets(m, L, t, S, xs, opt).refusal, ExtractRefusal::Protected);
  EXPECT_EQ(extract_sheets(m, L, t, S, std::vector<Index>{0, 99}).refusal, ExtractRefusal::NoSuchSheet);
  untouched();
  // With the box's labels, both x-layers would also join its corners x = 0 and x = 2, two
  // model vertices: that comes first, and the empty result is listed too.
  FaceLabels B = box_side_labels(m);
  const FaceLabels B0 = B;
  r = extract_sheets(m, B, t, S, xs);
  EXPECT_EQ(r.refusal, ExtractRefusal::IncompatibleEntities) << r.message;
  EXPECT_TRUE(has_defect(r, ExtractRefusal::EmptyResult));
  EXPECT_EQ(B, B0);
  // Two nodes on model vertices never merge, even on the same label set: with the sides
  // x = 0 and x = 2 one surface (label 0), the corners at both ends are vertices {0, 2, 4}.
  for (auto& row : B)
    if (row[1] == 1) row[1] = 0;
  r = extract_sheets(m, B, t, S, xs);
  EXPECT_EQ(r.refusal, ExtractRefusal::IncompatibleEntities) << r.message;
  EXPECT_NE(r.message.find("two model vertices"), std::string::npos) << r.message;
}

TEST(ExtractSheets, ASelfTouchingSheetIsJudgedByItsQuotient) {
  // A set is refused only for a defect of its quotient, never for being self-touching as
  // such (extract_sheet refuses the doublet's sheet of ops_refusal_test as self_touching).
  // That sheet holds both hexes of the doublet, so its quotient has none.
  QuadMesh2 q;
  q.nodes = {{0, 2}, {1, 1.9}, {2, 2}, {1, 3}, {1, 1}};
  q.quads = {{0, 1, 2, 3}, {0, 4, 2, 1}};
  HexMesh m = extrude(q, 1, 1.0);
  FaceLabels L = no_labels(m);
  const Topology t = build_topology(m);
  const Sheets S = primal_sheets(m, t);
  const Index s = S.edge_sheet[find_edge(m, t, 2, 3)];
  ASSERT_TRUE(S.self_touching[s]);
  ExtractSetResult r = extract_sheets(m, L, t, S, std::vector<Index>{s});
  EXPECT_NE(r.refusal, ExtractRefusal::SelfTouching);
  EXPECT_EQ(r.refusal, ExtractRefusal::EmptyResult) << r.message;
}

TEST(ExtractSheets, ThePillowedSheetOfABoxComesOutAgain) {
  // Pillowing the whole boundary of a 2x2x2 box adds 24 hexes and one sheet; extracting
  // that sheet as a set of one gives back the 8 hexes on their 27 nodes, and the labels.
  HexMesh m = box_grid(2, 2, 2, {2, 2, 2});
  FaceLabels L = box_side_labels(m);
  const HexMesh m0 = m;
  const FaceLabels L0 = L;
  Topology t0 = build_topology(m);
  std::vector<HexFace> F;
  for (Index f : t0.boundary_faces) F.push_back(t0.face_hexes[f][0]);
  PillowResult p = pillow(m, L, F);
  ASSERT_TRUE(p.ok()) << p.message;
  ASSERT_EQ(m.num_hexes(), 8 + 24);
  const Topology t = build_topology(m);
  const Sheets S = primal_sheets(m, t);
  const Index s = S.hex_sheet[p.first_new_hex][ref::face_axis(F[0].local)];
  ExtractSetResult r = extract_sheets(m, L, t, S, std::vector<Index>{s});
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(m.num_hexes(), 8);
  EXPECT_EQ(m.num_nodes(), 27);
  EXPECT_EQ(m.hexes, m0.hexes);
  EXPECT_EQ(L, L0);
}
