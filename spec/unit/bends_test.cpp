// Block nodes moved into the bends of their curves (ops/bends.hpp), on a hand-made case.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "model/brep.hpp"
#include "model/read_model.hpp"
#include "ops/bends.hpp"
#include "ops/projection.hpp"

using namespace funsheet;

namespace {

// A prism over the square [0, 10]^2 with rounded corners of radius 1 (each arc 4 facets of
// 22.5 degrees), z in [0, 2], as triangles. The feature angle (30) merges the walls into one
// curved surface, so top and wall meet along one closed curve without vertices.
BRep rounded_square_prism() {
  std::vector<Vec3> ring;
  const Vec3 centres[4] = {{9, 1, 0}, {9, 9, 0}, {1, 9, 0}, {1, 1, 0}};
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k <= 4; ++k) {
      const double a = (-90.0 + 90.0 * c + 22.5 * k) * std::numbers::pi / 180;
      ring.push_back(centres[c] + Vec3{std::cos(a), std::sin(a), 0});
    }
  const Index n = static_cast<Index>(ring.size());
  std::vector<Vec3> pts;
  for (const Vec3& p : ring) pts.push_back(p);                 // bottom ring 0..n-1
  for (const Vec3& p : ring) pts.push_back(p + Vec3{0, 0, 2});  // top ring n..2n-1
  pts.push_back({5, 5, 0});
  pts.push_back({5, 5, 2});
  const Index cb = 2 * n, ct = 2 * n + 1;
  std::vector<std::vector<Index>> tris;
  for (Index i = 0; i < n; ++i) {
    const Index j = (i + 1) % n;
    tris.push_back({ct, n + i, n + j});  // top, counter-clockwise from +z
    tris.push_back({cb, j, i});          // bottom
    tris.push_back({i, j, n + j});       // wall, outward
    tris.push_back({i, n + j, n + i});
  }
  return build_brep(pts, tris, "rounded square prism", {}, true);
}

// A prism over a regular 16-gon of radius 1 (a faceted circle: 22.5 degrees at each point),
// z in [0, 2]: as for the rounded square, top and wall meet along one closed curve.
BRep circle_prism() {
  std::vector<Vec3> pts;
  const Index n = 16;
  for (Index i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    pts.push_back({std::cos(a), std::sin(a), 0});
  }
  for (Index i = 0; i < n; ++i) pts.push_back(pts[i] + Vec3{0, 0, 2});
  pts.push_back({0, 0, 0});
  pts.push_back({0, 0, 2});
  std::vector<std::vector<Index>> tris;
  for (Index i = 0; i < n; ++i) {
    const Index j = (i + 1) % n;
    tris.push_back({2 * n + 1, n + i, n + j});
    tris.push_back({2 * n, j, i});
    tris.push_back({i, j, n + j});
    tris.push_back({i, n + j, n + i});
  }
  return build_brep(pts, tris, "16-gon prism", {}, true);
}

int surface_with_normal_z(const BRep& b, double z) {
  for (size_t s = 0; s < b.surfaces.size(); ++s)
    if (b.surfaces[s].planar && std::abs(b.surfaces[s].normal[2] - z) < 1e-9) return static_cast<int>(s);
  return -1;
}

}  // namespace

// Two blocks through the prism's height: A along the bottom side from r = (5, 0) to p = (8, 0),
// B from p across the corner to q = (10, 6) on the right side. The top curve runs straight from r
// to p (no turning), and from p on 1 straight, turns 90 degrees within the arc (at the
// polyline's points at 0, 22.5, ..., 90 degrees: 11.25 + 22.5 + 22.5 + 22.5 + 11.25), then runs
// 5 straight to q. Half of it (45 degrees) is reached at the arc's middle point
// (9 + cos 45, 1 - sin 45) = (9.70711, 0.29289), at 1 + 2 chords of 2 sin(11.25) = 1.780 of the
// edge's 1 + 4 * 0.3902 + 5 = 7.561 (0.235): within its first third. So p moves there, and both of
// its edges then turn 11.25 + 22.5 = 33.75 degrees. The same holds for p's twin on the bottom
// curve.
TEST(Bends, ANodeBesideARoundedCornerMovesToTheCornersMiddle) {
  const BRep b = rounded_square_prism();
  const int top = surface_with_normal_z(b, 1), bottom = surface_with_normal_z(b, -1);
  ASSERT_GE(top, 0);
  ASSERT_GE(bottom, 0);
  ASSERT_EQ(b.surfaces.size(), 3u) << "top, bottom and one curved wall";
  const int wall = 3 - top - bottom;
  ASSERT_FALSE(b.surfaces[wall].planar);
  const Projector targets = Projector::from_brep(b);
  ASSERT_TRUE(targets.has_curve(top, wall));

  HexMesh m;
  auto node = [&](double x, double y, double z) { return m.add_node({x, y, z}); };
  const Index rb = node(5, 0, 0), pb = node(8, 0, 0), p2b = node(8, 1.5, 0), r2b = node(5, 1.5, 0);
  const Index r = node(5, 0, 2), p = node(8, 0, 2), p2 = node(8, 1.5, 2), r2 = node(5, 1.5, 2);
  const Index qb = node(10, 6, 0), q2b = node(8.5, 6, 0), q = node(10, 6, 2), q2 = node(8.5, 6, 2);
  m.hexes.push_back({rb, pb, p2b, r2b, r, p, p2, r2});   // A
  m.hexes.push_back({pb, qb, q2b, p2b, p, q, q2, p2});   // B: its x = 0 face is A's x = 1 face
  // Local faces (mesh/reference_hex.hpp): 0 x=0, 1 x=1, 2 y=0 (the wall), 3 y=1, 4 z=0
  // (bottom), 5 z=1 (top); the faces inside the prism are labelled as bottom: any surface
  // label makes r and q (and their twins) vertices of the block mesh, which stay.
  FaceLabels labels = {{bottom, kNoLabel, wall, bottom, bottom, top}, {kNoLabel, bottom, wall, bottom, bottom, top}};

  const std::vector<BendMove> moves = move_nodes_into_bends(m, labels, b, targets);
  ASSERT_EQ(moves.size(), 2u);
  const double h = std::sqrt(0.5);
  for (const BendMove& mv : moves) {
    EXPECT_TRUE(mv.node == p || mv.node == pb) << mv.node;
    EXPECT_NEAR(mv.turning_deg, 90, 1e-6);
    EXPECT_NEAR(m.nodes[mv.node][0], 9 + h, 1e-9);
    EXPECT_NEAR(m.nodes[mv.node][1], 1 - h, 1e-9);
    EXPECT_NEAR(m.nodes[mv.node][2], mv.node == p ? 2 : 0, 1e-9);
  }
  EXPECT_EQ(m.nodes[r], (Vec3{5, 0, 2})) << "a vertex of the block mesh stays";
  EXPECT_EQ(m.nodes[q], (Vec3{10, 6, 2}));
  EXPECT_EQ(m.nodes[p2], (Vec3{8, 1.5, 2})) << "a surface node is not on a curve";

  // In the bend now: both edges turn 33.75 degrees, below the 60 that moves a node.
  EXPECT_TRUE(move_nodes_into_bends(m, labels, b, targets).empty());

  // The smoothing's guard: whether p at a position is beside a bend. At the bend's middle
  // not (both edges 33.75 degrees); back at (8, 0, 2) it is (as above); at (6, 0, 2) not (the
  // half turning at 0.395 of p -> q: past a third). At (10, 2, 2), on the right side 1 past
  // the arc, it is, from the other side: its edge to q is straight, and the one to r turns 90
  // degrees with half of it at 1 + 0.780 of 1 + 1.561 + 4 = 6.561 (0.271).
  const BendGuard guard(m, labels, b, targets);
  EXPECT_FALSE(guard.beside_bend(m, p, m.nodes[p]));
  EXPECT_TRUE(guard.beside_bend(m, p, Vec3{8, 0, 2}));
  EXPECT_FALSE(guard.beside_bend(m, p, Vec3{6, 0, 2}));
  EXPECT_TRUE(guard.beside_bend(m, p, Vec3{10, 2, 2}));
  EXPECT_FALSE(guard.beside_bend(m, p2, m.nodes[p2])) << "not a curve node";
}

// The same blocks with p in the middle of the bottom side (3 from the corner's start): the
// half turning is reached at 3 + 0.780 of 3 + 1.561 + 5 = 9.561, past the first third
// (0.395), so nothing moves: the bend is not next to p.
TEST(Bends, ANodeFarFromTheBendStays) {
  const BRep b = rounded_square_prism();
  const int top = surface_with_normal_z(b, 1), bottom = surface_with_normal_z(b, -1), wall = 3 - top - bottom;
  const Projector targets = Projector::from_brep(b);
  HexMesh m;
  auto node = [&](double x, double y, double z) { return m.add_node({x, y, z}); };
  const Index rb = node(3, 0, 0), pb = node(6, 0, 0), p2b = node(6, 1.5, 0), r2b = node(3, 1.5, 0);
  const Index r = node(3, 0, 2), p = node(6, 0, 2), p2 = node(6, 1.5, 2), r2 = node(3, 1.5, 2);
  const Index qb = node(10, 6, 0), q2b = node(8.5, 6, 0), q = node(10, 6, 2), q2 = node(8.5, 6, 2);
  m.hexes.push_back({rb, pb, p2b, r2b, r, p, p2, r2});
  m.hexes.push_back({pb, qb, q2b, p2b, p, q, q2, p2});
  FaceLabels labels = {{bottom, kNoLabel, wall, bottom, bottom, top}, {kNoLabel, bottom, wall, bottom, bottom, top}};
  EXPECT_TRUE(move_nodes_into_bends(m, labels, b, targets).empty());
  EXPECT_EQ(m.nodes[p], (Vec3{6, 0, 2}));
  EXPECT_EQ(m.nodes[pb], (Vec3{6, 0, 0}));
}

// Step 5's placement of a node that stands for a run of nodes along the top curve. The
// polyline starts at (9, 0), where the first corner's arc begins, and runs counter-clockwise.
// - A run from (5, 0) round the corner to (10, 5) goes through that start: its extent is the
//   way round that its points cover (the largest gap, from (10, 5) on round to (5, 0), is not).
//   It turns 90 degrees (11.25 + 22.5 + 22.5 + 22.5 + 11.25 at the arc's 5 points), and half of
//   that is reached at the arc's middle point (9 + sqrt 1/2, 1 - sqrt 1/2), where the node goes.
// - A run along the bottom side, (3, 0) to (7, 0), turns 0 degrees: no bend, the mean is used.
// - A run from (8, 0) to the arc's second point (9 + sin 22.5, 1 - cos 22.5) turns 11.25
//   degrees (the arc's first point only): below the 60 of a bend.
TEST(Bends, ARunRoundACornerIsPlacedAtTheCornersMiddle) {
  const BRep b = rounded_square_prism();
  const int top = surface_with_normal_z(b, 1), bottom = surface_with_normal_z(b, -1), wall = 3 - top - bottom;
  const BendPlacement place(b);
  const double h = std::sqrt(0.5);
  const std::vector<Vec3> round_corner = {{5, 0, 2}, {6, 0, 2}, {8, 0, 2}, {9, 0, 2}, {10, 1, 2}, {10, 3, 2}, {10, 5, 2}};
  const std::optional<Vec3> at = place.bend_of_run(top, wall, round_corner);
  ASSERT_TRUE(at.has_value());
  EXPECT_NEAR((*at)[0], 9 + h, 1e-9);
  EXPECT_NEAR((*at)[1], 1 - h, 1e-9);
  EXPECT_NEAR((*at)[2], 2, 1e-9);
  EXPECT_TRUE(place.bend_of_run(wall, top, round_corner).has_value()) << "either order of the surfaces";
  EXPECT_FALSE(place.bend_of_run(top, wall, std::vector<Vec3>{{3, 0, 2}, {5, 0, 2}, {7, 0, 2}}).has_value());
  const double s = std::sin(std::numbers::pi / 8), c = std::cos(std::numbers::pi / 8);
  EXPECT_FALSE(place.bend_of_run(top, wall, std::vector<Vec3>{{8, 0, 2}, {9 + s, 1 - c, 2}}).has_value());
  EXPECT_FALSE(place.bend_of_run(top, bottom, round_corner).has_value()) << "no curve between top and bottom";
}

// On a circle (the 16-gon, no straight stretch) a run over a quarter of it, turning 90
// degrees (the points at 22.5, 45, 67.5 and the end's share), keeps the mean: no placement.
TEST(Bends, ARunOnACircleKeepsItsMean) {
  const BRep b = circle_prism();
  const int top = surface_with_normal_z(b, 1), bottom = surface_with_normal_z(b, -1), wall = 3 - top - bottom;
  const BendPlacement place(b);
  std::vector<Vec3> quarter;
  for (int k = 0; k <= 9; ++k) {
    const double a = std::numbers::pi / 2 * (k + 0.5) / 10;
    quarter.push_back({std::cos(a), std::sin(a), 2});
  }
  EXPECT_FALSE(place.bend_of_run(top, wall, quarter).has_value());
}

// The block smoothing's guard keeps a node in its bend. Block A runs along the curve from r,
// on the arc of the corner at (1, 1) between its points at 247.5 and 225 degrees (angle
// 236.25), to p at the middle of the corner at (9, 1), block B on from p to q, on the arc of
// the corner at (9, 9) between its points at 0 and 22.5 degrees (angle 11.25). From p's
// place the edges turn: to r, 22.5 + 11.25 (p's corner) + 11.25 + 22.5 (r's) = 67.5 degrees,
// half of it at (9, 0), 0.78 of about 9.4 from p: within a third; to q, 22.5 + 11.25 + 11.25 =
// 45, not less than half of 67.5: p is not off a bend. Moved to (8, 0, 2) on the side before
// its corner, its edge to q turns 90 + 11.25 = 101.25 with half of it (50.6, reached at the
// corner's middle) 1 + 0.780 of about 10.6 from p (0.17), and its edge to r 33.75, less than
// half of 101.25: off the bend, so the move is refused (the straight-edge rule alone, < 30,
// would let it through). Moved instead along its own arc, to the 22.5-degree point
// (9 + sin 22.5, 1 - cos 22.5), its edges turn 11.25 + 33.75 = 45 (to r) and 22.5 + 22.5 +
// 11.25 + 11.25 = 67.5 (to q), 45 not less than half of 67.5: allowed.
TEST(Bends, TheGuardKeepsANodeInItsBend) {
  const BRep b = rounded_square_prism();
  const int top = surface_with_normal_z(b, 1), bottom = surface_with_normal_z(b, -1), wall = 3 - top - bottom;
  const Projector targets = Projector::from_brep(b);
  const double h = std::sqrt(0.5), deg = std::numbers::pi / 180;
  const Vec3 at_r{1 + std::cos(236.25 * deg), 1 + std::sin(236.25 * deg), 0};
  const Vec3 at_q{9 + std::cos(11.25 * deg), 9 + std::sin(11.25 * deg), 0};
  HexMesh m;
  auto node = [&](double x, double y, double z) { return m.add_node({x, y, z}); };
  const Index rb = node(at_r[0], at_r[1], 0), pb = node(9 + h, 1 - h, 0), p2b = node(8, 1.5, 0), r2b = node(1, 1.5, 0);
  const Index r = node(at_r[0], at_r[1], 2), p = node(9 + h, 1 - h, 2), p2 = node(8, 1.5, 2), r2 = node(1, 1.5, 2);
  const Index qb = node(at_q[0], at_q[1], 0), q2b = node(8.5, 8.5, 0), q = node(at_q[0], at_q[1], 2), q2 = node(8.5, 8.5, 2);
  m.hexes.push_back({rb, pb, p2b, r2b, r, p, p2, r2});
  m.hexes.push_back({pb, qb, q2b, p2b, p, q, q2, p2});
  FaceLabels labels = {{bottom, kNoLabel, wall, bottom, bottom, top}, {kNoLabel, bottom, wall, bottom, bottom, top}};
  const BendGuard guard(m, labels, b, targets);
  const Vec3 middle = m.nodes[p];
  EXPECT_FALSE(guard.off_bend(m, p, middle));
  EXPECT_TRUE(guard.off_bend(m, p, Vec3{8, 0, 2}));
  EXPECT_FALSE(guard.beside_bend(m, p, Vec3{8, 0, 2})) << "its other edge is not straight";
  m.nodes[p] = {8, 0, 2};
  EXPECT_FALSE(guard.allows(m, p, middle));
  m.nodes[p] = {9 + std::sin(22.5 * deg), 1 - std::cos(22.5 * deg), 2};
  EXPECT_FALSE(guard.off_bend(m, p, m.nodes[p]));
  EXPECT_TRUE(guard.allows(m, p, middle));
  EXPECT_TRUE(guard.allows(m, p2, m.nodes[p2])) << "not a curve node";
}

// On a curve with no straight stretch (the 16-gon: every point turns 22.5 degrees) the guard
// lets nodes move: p at 20 degrees, its edge to q at 110 degrees turns 90 (the points at 22.5,
// 45, 67.5, 90) with half of it at the 45-degree point, 25 of the edge's 90 degrees of arc from
// p (within a third), and its edge to r at -20 degrees turns 22.5 (the point at 0), less than
// half of 90: the rounded square's corner pattern, which on a circle is not a bend that p has
// left (nodes spread evenly on circles stay free).
TEST(Bends, TheGuardLetsNodesMoveOnACircle) {
  const BRep b = circle_prism();
  const int top = surface_with_normal_z(b, 1), bottom = surface_with_normal_z(b, -1);
  ASSERT_EQ(b.surfaces.size(), 3u) << "top, bottom and one curved wall";
  const int wall = 3 - top - bottom;
  const Projector targets = Projector::from_brep(b);
  const double deg = std::numbers::pi / 180;
  auto on = [&](double a, double z) { return Vec3{std::cos(a * deg), std::sin(a * deg), z}; };
  HexMesh m;
  const Index rb = m.add_node(on(-20, 0)), pb = m.add_node(on(10, 0)), p2b = m.add_node({0.5, 0.1, 0}), r2b = m.add_node({0.5, -0.2, 0});
  const Index r = m.add_node(on(-20, 2)), p = m.add_node(on(10, 2)), p2 = m.add_node({0.5, 0.1, 2}), r2 = m.add_node({0.5, -0.2, 2});
  const Index qb = m.add_node(on(110, 0)), q2b = m.add_node({-0.1, 0.5, 0}), q = m.add_node(on(110, 2)), q2 = m.add_node({-0.1, 0.5, 2});
  m.hexes.push_back({rb, pb, p2b, r2b, r, p, p2, r2});
  m.hexes.push_back({pb, qb, q2b, p2b, p, q, q2, p2});
  FaceLabels labels = {{bottom, kNoLabel, wall, bottom, bottom, top}, {kNoLabel, bottom, wall, bottom, bottom, top}};
  const BendGuard guard(m, labels, b, targets);
  const Vec3 from = m.nodes[p];
  m.nodes[p] = on(20, 2);
  EXPECT_FALSE(guard.off_bend(m, p, m.nodes[p]));
  EXPECT_TRUE(guard.allows(m, p, from));
}
