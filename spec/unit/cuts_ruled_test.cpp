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
