// The extension of a curved surface at a Type 3 curve (classify/ruled_extension.cpp), on the
// corpus' blind hole (corpus/cad/blind_hole.geo: the box [0, 3]^2 x [0, 2] with a hole of
// radius 0.6 about x = y = 1.5 down to its floor z = 1). Derived by hand: the floor circle is
// concave (270 deg), so Type 3, and both its surfaces continue into the solid:
//  - the floor's plane z = 1, outside the disc: the square ring of area 9 - pi 0.6^2 (up to the
//    facets' chords);
//  - the wall's cylinder below the floor, down to the bottom z = 0: a tube of radius 0.6 and
//    height 1, its rulings exactly -z, its "+" side (the wall's outward normal) towards the
//    axis.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "classify/classify.hpp"
#include "classify/cycles.hpp"
#include "classify/report.hpp"
#include "cuts_test_util.hpp"
#include "model/read_model.hpp"

using namespace funsheet;
using test::polygon_area;

TEST(CutsRuled, BlindHoleWallContinuesAsATubeToTheBottom) {
  const BRep b = read_model(std::string(FUNSHEET_SOURCE_DIR) + "/corpus/cad/blind_hole.step");
  const classify::Classification c = classify::classify(b, {});
  const classify::Decomposition& d = c.decomposition;
  EXPECT_TRUE(d.problems.empty()) << d.problems.front();
  const classify::Cut* tube = nullptr;
  const classify::Cut* ring = nullptr;
  for (const classify::Cut& k : d.cuts) {
    if (k.kind != "extension") continue;
    (k.polygon_normals.empty() ? ring : tube) = &k;
  }
  ASSERT_NE(tube, nullptr);
  ASSERT_NE(ring, nullptr);
  EXPECT_FALSE(b.surfaces[tube->surface].planar);
  EXPECT_TRUE(b.surfaces[ring->surface].planar);
  EXPECT_EQ(tube->curve, ring->curve);
  EXPECT_EQ(c.types[tube->curve], 3);

  // The ring: z = 1, the square minus the disc (the facets' polygon inscribed in the circle).
  double ring_area = 0;
  for (const auto& p : ring->polygons) {
    ring_area += polygon_area(p);
    for (const Vec3& q : p) EXPECT_NEAR(q.z, 1, 1e-12);
  }
  EXPECT_NEAR(ring_area, 9 - M_PI * 0.36, 0.05);

  // The tube: every corner at radius 0.6 about the axis (a curve point or its ruling's foot),
  // between z = 0 and 1; its triangles vertical, facing the axis; its area 2 pi 0.6 x 1 up
  // to the chords.
  ASSERT_EQ(tube->polygons.size(), tube->polygon_normals.size());
  double tube_area = 0;
  int on_bottom = 0;
  for (size_t i = 0; i < tube->polygons.size(); ++i) {
    const auto& p = tube->polygons[i];
    ASSERT_EQ(p.size(), 3u);
    tube_area += polygon_area(p);
    Vec3 centre{0, 0, 0};
    for (const Vec3& q : p) {
      EXPECT_NEAR(std::hypot(q.x - 1.5, q.y - 1.5), 0.6, 1e-6);
      EXPECT_TRUE(std::abs(q.z - 1) < 1e-9 || q.z == 0) << q.z;  // the bottom exactly
      on_bottom += q.z == 0;
      centre += q / 3.0;
    }
    const Vec3& n = tube->polygon_normals[i];
    EXPECT_NEAR(n.z, 0, 1e-12);
    EXPECT_GT(dot(n, Vec3{1.5, 1.5, centre.z} - centre), 0);  // "+": towards the axis
  }
  EXPECT_GT(on_bottom, 0);
  EXPECT_NEAR(tube_area, 2 * M_PI * 0.6, 0.05);

  // Fun sheets: the wall's level 2 sheet runs along the tube, the floor's along the ring, and
  // each extension has its level 3 sheet on its "+" side.
  int wall_l2 = 0, tube_l3 = 0;
  const int tube_id = static_cast<int>(tube - d.cuts.data());
  for (const classify::FunSheet& f : d.fun_sheets) {
    const bool on_tube = std::find(f.cuts.begin(), f.cuts.end(), tube_id) != f.cuts.end();
    wall_l2 += f.level == 2 && on_tube && f.surfaces == std::vector<int>{tube->surface};
    tube_l3 += f.level == 3 && on_tube && f.side == "+";
  }
  EXPECT_EQ(wall_l2, 1);
  EXPECT_EQ(tube_l3, 1);
}

// The boss on a half cylinder (corpus/cad/boss_on_half_cylinder.geo: the half z >= 0 of the
// cylinder y^2 + z^2 = 4 along x in [0, 6], a boss of radius 0.8 about x = 3, y = 0 on its top).
// Derived by hand: the rulings of the curved top at the boss's base circle all run under the
// boss, towards the circle's middle, where they would cross; the top's extension is instead
// the disc the circle bounds on the top's own cylinder (its untrimmed CAD surface): every
// corner on y^2 + z^2 = 4, within the boss's radius of its axis, each triangle facing the
// top's outward side (radially out), area about that of the disc, pi 0.8^2 (a little more: it
// is curved). The boss's wall continues down as a tube to the bottom z = 0.
TEST(CutsRuled, BossBaseOnACurvedTopContinuesAsTheDiscOnTheTopsCylinder) {
  const BRep b = read_model(std::string(FUNSHEET_SOURCE_DIR) + "/corpus/cad/boss_on_half_cylinder.step");
  const classify::Classification c = classify::classify(b, {});
  const classify::Decomposition& d = c.decomposition;
  EXPECT_TRUE(d.problems.empty()) << d.problems.front();
  const classify::Cut* disc = nullptr;
  const classify::Cut* tube = nullptr;
  for (const classify::Cut& k : d.cuts) {
    if (k.kind != "extension") continue;
    ASSERT_FALSE(k.polygon_normals.empty());
    bool on_top = true;
    for (const auto& p : k.polygons)
      for (const Vec3& q : p) on_top = on_top && std::abs(std::hypot(q.y, q.z) - 2) < 1e-3;
    (on_top ? disc : tube) = &k;
  }
  ASSERT_NE(disc, nullptr);
  ASSERT_NE(tube, nullptr);
  EXPECT_EQ(disc->curve, tube->curve);
  EXPECT_EQ(c.types[disc->curve], 3);
  double area = 0;
  for (size_t i = 0; i < disc->polygons.size(); ++i) {
    const auto& p = disc->polygons[i];
    area += polygon_area(p);
    Vec3 centre{0, 0, 0};
    for (const Vec3& q : p) {
      EXPECT_NEAR(std::hypot(q.y, q.z), 2, 1e-6);                  // on the top's cylinder
      EXPECT_LE(std::hypot(q.x - 3, q.y), 0.8 + 1e-6);             // under the boss
      centre += q / 3.0;
    }
    EXPECT_GT(dot(disc->polygon_normals[i], Vec3{0, centre.y, centre.z}), 0);  // radially out
  }
  EXPECT_GT(area, M_PI * 0.64 * 0.95);
  EXPECT_LT(area, M_PI * 0.64 * 1.1);
  for (const auto& p : tube->polygons)
    for (const Vec3& q : p) {
      EXPECT_NEAR(std::hypot(q.x - 3, q.y), 0.8, 1e-6);
      EXPECT_GE(q.z, -1e-9);
    }
}

// The curved wall on a floor (corpus/cad/curved_wall.geo: a floor slab 4 x 3 x 1 whose wall's
// front is the vertical cylinder (x - 2)^2 + (y - 5)^2 = 3.2^2, meeting the floor along an open
// arc from x = 0 to x = 4). Derived by hand, with the derived table: the arc is Type 3 and has
// vertices; the wall's extension is the strip of its cylinder below the arc, its rulings
// exactly -z down to the bottom z = 0, its first and last on the side faces x = 0 and x = 4,
// its area the arc's length 6.4 asin(0.625) = 4.321 times 1 (a little less: chords), its "+"
// side (the wall's outward normal) away from the axis. The floor's is the plane z = 1 between
// the arc and the back: 2 sqrt(6.24) + 10.24 asin(0.625) - 8 = 3.909 (a little less).
TEST(CutsRuled, CurvedWallAtAnOpenArcContinuesAsAStripDownToTheBottom) {
  const BRep b = read_model(std::string(FUNSHEET_SOURCE_DIR) + "/corpus/cad/curved_wall.step");
  classify::ClassifyOptions co;
  co.solver = classify::Solver::exact;
  co.rules = classify::Rules::derived;
  const classify::Classification c = classify::classify(b, co);
  const classify::Decomposition& d = c.decomposition;
  ASSERT_TRUE(d.problems.empty()) << d.problems.front();
  const classify::Cut* strip = nullptr;
  const classify::Cut* floor = nullptr;
  for (const classify::Cut& k : d.cuts) {
    ASSERT_EQ(k.kind, "extension");
    (k.polygon_normals.empty() ? floor : strip) = &k;
  }
  ASSERT_NE(strip, nullptr);
  ASSERT_NE(floor, nullptr);
  EXPECT_EQ(strip->curve, floor->curve);
  EXPECT_EQ(c.types[strip->curve], 3);
  EXPECT_GE(b.curves[strip->curve].vertices[0], 0);  // open
  const double arc = 6.4 * std::asin(0.625);
  double area = 0, lo_x = 4, hi_x = 0;
  int on_bottom = 0;
  for (size_t i = 0; i < strip->polygons.size(); ++i) {
    const auto& p = strip->polygons[i];
    area += polygon_area(p);
    Vec3 centre{0, 0, 0};
    for (const Vec3& q : p) {
      EXPECT_NEAR(std::hypot(q.x - 2, q.y - 5), 3.2, 1e-6);
      EXPECT_TRUE(std::abs(q.z - 1) < 1e-9 || q.z == 0) << q.z;
      on_bottom += q.z == 0;
      lo_x = std::min(lo_x, q.x), hi_x = std::max(hi_x, q.x);
      centre += q / 3.0;
    }
    EXPECT_NEAR(strip->polygon_normals[i].z, 0, 1e-12);
    EXPECT_LT(dot(strip->polygon_normals[i], Vec3{2, 5, centre.z} - centre), 0);  // "+": away from the axis
  }
  EXPECT_GT(on_bottom, 0);
  EXPECT_NEAR(lo_x, 0, 1e-9);  // the end rulings on the side faces
  EXPECT_NEAR(hi_x, 4, 1e-9);
  EXPECT_LT(area, arc);
  EXPECT_GT(area, arc - 0.01);
  double floor_area = 0;
  for (const auto& p : floor->polygons) {
    floor_area += polygon_area(p);
    for (const Vec3& q : p) EXPECT_NEAR(q.z, 1, 1e-12);
  }
  // Less the circular segments between the arc and its k chords (the strip's 2k triangles):
  // 3.2^2 (t - sin t) / 2 each, for chords of t = 2 asin(0.625) / k if they are even.
  const double ring = 2 * std::sqrt(6.24) + 10.24 * std::asin(0.625) - 8;
  const double k = static_cast<double>(strip->polygons.size()) / 2, t = 2 * std::asin(0.625) / k;
  EXPECT_NEAR(floor_area, ring - k * 10.24 * (t - std::sin(t)) / 2, 0.005) << k << " chords";
  // Fun sheets: each surface's level 2 sheet along its extension, a level 3 sheet per extension.
  int l2 = 0, l3 = 0;
  for (const classify::FunSheet& f : d.fun_sheets) {
    l2 += f.level == 2 && f.cuts.size() == 1;
    l3 += f.level == 3 && f.side == "+";
  }
  EXPECT_EQ(l2, 2);
  EXPECT_EQ(l3, 2);
}

// The same wall on a floor 1 wider on either side (corpus/cad/curved_wall_on_wider_floor.geo):
// the strip's end rulings, x = 0 and x = 4 below the arc's ends, run through the slab, on no
// surface. Refused in one line naming the wall's surface, its curve and the end.
TEST(CutsRuled, AnOpenArcWhoseEndRulingsRunInsideTheSolidIsRefusedInOneLine) {
  const BRep b = read_model(std::string(FUNSHEET_SOURCE_DIR) + "/corpus/cad/curved_wall_on_wider_floor.step");
  classify::ClassifyOptions co;
  co.solver = classify::Solver::exact;
  co.rules = classify::Rules::derived;
  const classify::Decomposition d = classify::classify(b, co).decomposition;
  ASSERT_EQ(d.problems.size(), 1u);
  const std::string& p = d.problems.front();
  EXPECT_NE(p.find(" is not planar and its extension's side at the curve's end ("), std::string::npos) << p;
  EXPECT_NE(p.find("runs inside the solid, on no surface"), std::string::npos) << p;
  EXPECT_EQ(p.find('\n'), std::string::npos);
}
