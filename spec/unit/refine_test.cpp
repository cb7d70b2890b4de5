// Uniform refinement: counts by construction, conformity (validity), geometry of grids,
// sheets x k and chords x k^2, labels carried with their areas.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "dual/sheets.hpp"
#include "geom_generators.hpp"
#include "mesh/grid.hpp"
#include "mesh/topology.hpp"
#include "mesh/validity.hpp"
#include "ops/quality.hpp"
#include "ops/projection.hpp"
#include "ops/refine.hpp"

using namespace funsheet;

namespace {
double quad_area(const HexMesh& m, const std::array<Index, 4>& q) {
  return 0.5 * norm(cross(m.nodes[q[2]] - m.nodes[q[0]], m.nodes[q[3]] - m.nodes[q[1]]));
}
// Total area and face count per label over unique faces.
std::map<int, std::pair<double, int>> label_areas(const HexMesh& m, const FaceLabels& l) {
  Topology t = build_topology(m);
  std::map<int, std::pair<double, int>> out;
  for (Index f = 0; f < t.num_faces(); ++f) {
    auto [h, lf] = t.face_hexes[f][0];
    auto& e = out[l[h][lf]];
    e.first += quad_area(m, t.faces[f]);
    e.second += 1;
  }
  return out;
}
}  // namespace

TEST(Refine, BoxGridRefinedIsTheFinerGrid) {
  for (int k : {1, 2, 3}) {
    HexMesh m = box_grid(2, 3, 1, {2, 3, 1});
    Refined r = refine(m, {}, k);
    HexMesh fine = box_grid(2 * k, 3 * k, k, {2, 3, 1});
    ASSERT_EQ(r.mesh.num_nodes(), fine.num_nodes());
    ASSERT_EQ(r.mesh.num_hexes(), fine.num_hexes());
    Topology t = build_topology(r.mesh);
    EXPECT_TRUE(validate(r.mesh, t).empty());
    // Same node positions as a set (refinement keeps input node ids; new ones follow).
    auto key = [](const Vec3& p) { return std::array<long, 3>{std::lround(p.x * 1e9), std::lround(p.y * 1e9), std::lround(p.z * 1e9)}; };
    std::set<std::array<long, 3>> a, b;
    for (auto& p : r.mesh.nodes) a.insert(key(p));
    for (auto& p : fine.nodes) b.insert(key(p));
    EXPECT_EQ(a, b);
    EXPECT_EQ(a.size(), r.mesh.nodes.size());  // no duplicated node: conforming
    for (Index v = 0; v < m.num_nodes(); ++v) EXPECT_EQ(r.mesh.nodes[v], m.nodes[v]);
    auto q = summarize_quality(r.mesh);
    EXPECT_DOUBLE_EQ(q.min_scaled_jacobian, 1.0);
  }
}

TEST(Refine, CountsOnAnLShapeFollowTheEntityCounts) {
  // Each edge gets k-1 new nodes, each face (k-1)^2, each hex (k-1)^3; hexes x k^3;
  // boundary faces x k^2.
  HexMesh m = voxel_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}});
  Topology t = build_topology(m);
  ASSERT_TRUE(validate(m, t).empty());
  for (int k : {2, 3, 4}) {
    Refined r = refine(m, {}, k);
    Index expect = m.num_nodes() + t.num_edges() * (k - 1) + t.num_faces() * (k - 1) * (k - 1) +
                   m.num_hexes() * (k - 1) * (k - 1) * (k - 1);
    EXPECT_EQ(r.mesh.num_nodes(), expect);
    EXPECT_EQ(r.mesh.num_hexes(), m.num_hexes() * k * k * k);
    Topology rt = build_topology(r.mesh);
    EXPECT_EQ(rt.boundary_faces.size(), t.boundary_faces.size() * k * k);
    EXPECT_TRUE(validate(r.mesh, rt).empty());
    for (Index h = 0; h < r.mesh.num_hexes(); ++h) ASSERT_LT(r.parent[h], m.num_hexes());
  }
}

TEST(Refine, GridSheetsTimesKChordsTimesKSquared) {
  // An nx x ny x nz grid has nx+ny+nz sheets and nx ny + ny nz + nz nx chords (spec/DEFINITIONS.md, Defs. 3-4).
  HexMesh m = box_grid(3, 2, 4);
  for (int k : {2, 3}) {
    Refined r = refine(m, {}, k);
    Topology t = build_topology(r.mesh);
    Sheets s = primal_sheets(r.mesh, t);
    Chords c = primal_chords(r.mesh, t, s);
    EXPECT_EQ(s.count(), k * (3 + 2 + 4));
    EXPECT_EQ(c.count(), k * k * (3 * 2 + 2 * 4 + 4 * 3));
  }
}

TEST(Refine, LabelsAreCarriedWithTheirAreas) {
  // Box sides 0..5 on the boundary and a cut label on the interior faces x = 1 of a
  // 2 x 2 x 2 grid of [0,2]^3 (local face 1 of the hexes with i = 0, face 0 of i = 1).
  HexMesh m = box_grid(2, 2, 2, {2, 2, 2});
  FaceLabels l = funsheet::testing::box_side_labels(m);
  const int cut = kCutLabelBase + 7;
  for (Index h = 0; h < m.num_hexes(); ++h) l[h][(h % 2 == 0) ? 1 : 0] = cut;
  auto before = label_areas(m, l);
  for (int k : {2, 3}) {
    Refined r = refine(m, l, k);
    ASSERT_EQ(r.labels.size(), r.mesh.hexes.size());
    auto after = label_areas(r.mesh, r.labels);
    for (auto [label, v] : before) {
      if (label == kNoLabel) continue;
      EXPECT_NEAR(after[label].first, v.first, 1e-12) << label;  // same area
      EXPECT_EQ(after[label].second, v.second * k * k) << label;  // k^2 sub-faces each
    }
    // Each side has area 4, the cut 4; 6 sides + cut = 28 of labelled area.
    EXPECT_NEAR(after[cut].first, 4.0, 1e-12);
    // Both hexes at a labelled interior face carry its label.
    Topology t = build_topology(r.mesh);
    for (Index f = 0; f < t.num_faces(); ++f)
      if (t.face_valence[f] == 2) {
        auto a = t.face_hexes[f][0], b = t.face_hexes[f][1];
        EXPECT_EQ(r.labels[a.hex][a.local], r.labels[b.hex][b.local]);
      }
  }
}

TEST(Refine, RefusesBadArguments) {
  HexMesh m = box_grid(1, 1, 1);
  EXPECT_THROW(refine(m, {}, 0), Error);
  EXPECT_THROW(refine(m, FaceLabels(3), 2), Error);
}

// Block-structured refinement: one count per primal sheet (Def. 3). The grid's sheets are
// its layers, so the result is the anisotropic grid: every hex still a box (scaled Jacobian
// 1), conforming (no node twice), and each sheet s of the input now count[s] sheets.
TEST(Refine, PerSheetDivisionsGiveTheAnisotropicGrid) {
  HexMesh m = box_grid(2, 3, 2, {2, 3, 2});
  Topology t = build_topology(m);
  Sheets s = primal_sheets(m, t);
  ASSERT_EQ(s.count(), 7);
  std::vector<int> count(s.count());
  for (Index i = 0; i < s.count(); ++i) count[i] = 1 + static_cast<int>(i) % 3;
  const Divisions d = divisions_from_sheets(s, count);
  Refined r = refine(m, funsheet::testing::box_side_labels(m), d);
  size_t hexes = 0;
  for (const auto& n : d) hexes += static_cast<size_t>(n[0]) * n[1] * n[2];
  EXPECT_EQ(r.mesh.num_hexes(), static_cast<Index>(hexes));
  Topology rt = build_topology(r.mesh);
  EXPECT_TRUE(validate(r.mesh, rt).empty());
  auto key = [](const Vec3& p) { return std::array<long, 3>{std::lround(p.x * 1e9), std::lround(p.y * 1e9), std::lround(p.z * 1e9)}; };
  std::set<std::array<long, 3>> a;
  for (auto& p : r.mesh.nodes) a.insert(key(p));
  EXPECT_EQ(a.size(), r.mesh.nodes.size());
  EXPECT_DOUBLE_EQ(summarize_quality(r.mesh).min_scaled_jacobian, 1.0);
  int total = 0;
  for (int c : count) total += c;
  EXPECT_EQ(primal_sheets(r.mesh, rt).count(), total);
  // Counts that disagree across a shared face are refused by divisions_from_sheets' sizes.
  EXPECT_THROW(divisions_from_sheets(s, std::vector<int>(3, 2)), Error);
  EXPECT_THROW(refine(m, {}, Divisions(2, {2, 2, 2})), Error);
  EXPECT_THROW(refine(m, {}, Divisions(m.hexes.size(), {2, 0, 2})), Error);
}

// place_on_model: a unit cube block whose top side is a dome z = 1 + 0.2 sin(pi x) sin(pi y)
// (the targets: a fine grid's boundary, labelled by side like the block). The refined nodes
// of the top face end on the dome, the interior follows it (transfinite interpolation), and
// no hex inverts; the trilinear split alone leaves the top face flat.
TEST(Refine, PlaceOnModelPutsTheBlockFacesOnTheirSurface) {
  const double kPi = 3.14159265358979323846;
  auto dome = [&](double x, double y) { return 1 + 0.2 * std::sin(kPi * x) * std::sin(kPi * y); };
  HexMesh fine = box_grid(24, 24, 4);
  for (auto& p : fine.nodes) p.z *= dome(p.x, p.y);
  const FaceLabels fine_labels = funsheet::testing::box_side_labels(box_grid(24, 24, 4));
  Topology ft = build_topology(fine);
  Projector targets = Projector::from_mesh(fine, ft, fine_labels);

  HexMesh block = box_grid(1, 1, 1);
  const FaceLabels labels = funsheet::testing::box_side_labels(block);
  const Divisions d(1, {6, 6, 6});
  Refined flat = refine(block, labels, d);
  Refined r = refine(block, labels, d);
  place_on_model(r, block, d, targets);
  std::set<Index> top;  // the top layer's upper corners (sub-hexes (i, j, l) in order, i fastest)
  for (Index h = 5 * 36; h < 6 * 36; ++h)
    for (int c = 4; c < 8; ++c) top.insert(r.mesh.hexes[h][c]);
  double worst_flat = 0, worst = 0;
  for (Index v : top) {
    const Vec3& p = r.mesh.nodes[v];
    worst = std::max(worst, std::abs(p.z - dome(p.x, p.y)));
    const Vec3& q = flat.mesh.nodes[v];
    worst_flat = std::max(worst_flat, std::abs(q.z - dome(q.x, q.y)));
  }
  EXPECT_GT(worst_flat, 0.19);  // the trilinear split: the top face on the plane z = 1
  EXPECT_LT(worst, 0.01);       // on the dome, within the fine grid's facets
  const QualitySummary q = summarize_quality(r.mesh);
  EXPECT_EQ(q.inverted, 0);
  EXPECT_GT(q.min_scaled_jacobian, 0.8);
  // The middle node of the block lies between the floor and the dome's top: the interior bent.
  const Vec3 mid = r.mesh.nodes[r.mesh.hexes[(3 * 6 + 3) * 6 + 3][0]];
  EXPECT_NEAR(mid.z, 0.5 * dome(0.5, 0.5), 0.02);
}

// place_on_model across a gap: two blocks stacked along y in [0, 0.6] x [0, 1] x [0, 1], the
// lower one lining a wall that bulges up to y = 0.45 sin(pi x) (the targets: a fine grid of the
// same box, its side y = 0 bent so), the upper one under the flat side y = 0.6. At x = 1/2 the
// gap between the wall and that side is 0.15, while the blocks' interface starts 0.18 from
// the wall (the nearest wall point to (0, 0.3) lies near x = 0.15). Its chord y = 0.3 passes
// 0.15 beyond the wall's bulge; following the wall at the ends' offsets would take it 0.03
// beyond the side y = 0.6. Kept to its share of the gap, both layers keep a part of it: at
// x = 1/2 each at least 40 % of the 0.15 (the cap at half the gap gives 56 % and 44 %), and
// no refined hex inverts.
TEST(Refine, PlaceOnModelKeepsBothLayersOfANarrowingGap) {
  const double kPi = 3.14159265358979323846;
  auto wall = [&](double x) { return 0.45 * std::sin(kPi * x); };
  HexMesh fine = box_grid(48, 12, 2);
  const FaceLabels fine_labels = funsheet::testing::box_side_labels(fine);
  for (auto& p : fine.nodes) p.y = 0.6 * p.y + (1 - p.y) * wall(p.x);
  Topology ft = build_topology(fine);
  Projector targets = Projector::from_mesh(fine, ft, fine_labels);

  HexMesh blocks = box_grid(1, 2, 1);
  const FaceLabels labels = funsheet::testing::box_side_labels(blocks);
  for (auto& p : blocks.nodes) p.y *= 0.6;
  const Divisions d(2, {6, 6, 6});
  Refined r = refine(blocks, labels, d);
  place_on_model(r, blocks, d, targets);
  std::vector<double> column;  // the middle column of nodes on the face z = 0 (x within 0.02 of 1/2), by y
  for (const Vec3& p : r.mesh.nodes)
    if (std::abs(p.x - 0.5) < 0.02 && std::abs(p.z) < 1e-9) column.push_back(p.y);
  std::sort(column.begin(), column.end());
  ASSERT_EQ(column.size(), 13u);  // 6 + 6 divisions along y
  EXPECT_NEAR(column.front(), 0.45, 0.005);  // on the wall's bulge (within the fine facets)
  EXPECT_NEAR(column.back(), 0.6, 1e-9);
  const double gap = column.back() - column.front(), interface = column[6];
  EXPECT_GE(interface - column.front(), 0.4 * gap);
  EXPECT_GE(column.back() - interface, 0.4 * gap);
  EXPECT_EQ(summarize_quality(r.mesh).inverted, 0);
}

// place_on_model spreads opposite block edges alike. One block [0, 1] x [0, 1] x [0, 1] whose
// side y = 0 is a wall that stays flat to x = 1/2 and then rises to y = 0.3 at x = 1 along
// y = 0.15 (1 - cos 2 pi (x - 1/2)) (the targets: a fine grid of the same box, bent so). The
// block's edge along the wall on z = 0 lies on a curve and turns 2 atan(0.3 pi) = 86.6
// degrees, so its nodes are gathered where it bends (its measure is arc length plus as much
// again for that turning). The edge opposite it on the face z = 0, y = 1 from (0, 1) to (1, 1),
// is straight: spread by its length, its nodes would be at x = t / 8, and the face's rows
// would slant. Matched, its node t is at the wall node t's fraction of the wall's arc length
// (computed here from the wall's formula, by the trapezoidal rule on 4,000 steps).
TEST(Refine, PlaceOnModelSpreadsOppositeBlockEdgesAlike) {
  const double kPi = 3.14159265358979323846;
  auto wall = [&](double x) { return x <= 0.5 ? 0.0 : 0.15 * (1 - std::cos(2 * kPi * (x - 0.5))); };
  HexMesh fine = box_grid(64, 8, 2);
  const FaceLabels fine_labels = funsheet::testing::box_side_labels(fine);
  for (auto& p : fine.nodes) p.y = p.y + (1 - p.y) * wall(p.x);
  Topology ft = build_topology(fine);
  Projector targets = Projector::from_mesh(fine, ft, fine_labels);

  HexMesh block = box_grid(1, 1, 1);
  const FaceLabels labels = funsheet::testing::box_side_labels(block);
  for (auto& p : block.nodes) p.y = p.y + (1 - p.y) * wall(p.x);
  const Divisions d(1, {8, 4, 4});
  Refined r = refine(block, labels, d);
  place_on_model(r, block, d, targets);

  auto arc = [&](double x) {  // the wall's arc length from x = 0 to x
    double s = 0;
    const int steps = 4000;
    for (int i = 0; i < steps; ++i) {
      const double a = x * i / steps, b = x * (i + 1) / steps;
      s += std::hypot(b - a, wall(b) - wall(a));
    }
    return s;
  };
  std::vector<Vec3> on_wall, opposite;  // the nodes of the two edges on z = 0, by x
  for (const Vec3& p : r.mesh.nodes) {
    if (std::abs(p.z) > 1e-9) continue;
    if (std::abs(p.y - wall(p.x)) < 0.01) on_wall.push_back(p);
    if (std::abs(p.y - 1) < 1e-9) opposite.push_back(p);
  }
  auto by_x = [](const Vec3& a, const Vec3& b) { return a.x < b.x; };
  std::sort(on_wall.begin(), on_wall.end(), by_x);
  std::sort(opposite.begin(), opposite.end(), by_x);
  ASSERT_EQ(on_wall.size(), 9u);
  ASSERT_EQ(opposite.size(), 9u);
  const double total = arc(1);
  double graded = 0;  // how far the wall's fractions are from equal steps
  for (int t = 0; t <= 8; ++t) {
    const double fraction = arc(on_wall[t].x) / total;
    graded = std::max(graded, std::abs(fraction - t / 8.0));
    EXPECT_NEAR(opposite[t].x, fraction, 0.01) << "node " << t;
  }
  EXPECT_GT(graded, 0.05);  // the wall edge's nodes are gathered where it bends
  EXPECT_EQ(summarize_quality(r.mesh).inverted, 0);
}
