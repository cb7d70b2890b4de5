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
#include <set>
#include <stdexcept>

#include "classify/classify.hpp"
#include "classify/cycles.hpp"
#include "classify/report.hpp"
#include "cuts_test_util.hpp"
#include "model/read_model.hpp"

using namespace funsheet;
using test::polygon_area;

namespace {
/// The classification by the exact solver under the derived table (the curved walls' Type 3).
classify::Classification exact_derived(const BRep& b) {
  classify::ClassifyOptions co;
  co.solver = classify::Solver::exact;
  co.rules = classify::Rules::derived;
  return classify::classify(b, co);
}
}  // namespace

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
  const classify::Classification c = exact_derived(b);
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
  const classify::Decomposition d = exact_derived(b).decomposition;
  ASSERT_EQ(d.problems.size(), 1u);
  const std::string& p = d.problems.front();
  EXPECT_NE(p.find(" is not planar and its extension's side at the curve's end ("), std::string::npos) << p;
  EXPECT_NE(p.find("runs inside the solid, on no surface"), std::string::npos) << p;
  EXPECT_EQ(p.find('\n'), std::string::npos);
}

namespace {

/// The blind hole's tube in a corpus variant (its only curved extension), with its area.
const classify::Cut& tube_of(const classify::Decomposition& d, double& area) {
  const classify::Cut* tube = nullptr;
  for (const classify::Cut& k : d.cuts)
    if (k.kind == "extension" && !k.polygon_normals.empty()) tube = &k;
  if (!tube) throw std::runtime_error("no curved extension");
  area = 0;
  for (const auto& p : tube->polygons) area += polygon_area(p);
  return *tube;
}

/// Whether q lies on a facet of surface s: within 1e-9 of its plane and inside it, seen along
/// z (the bottom's facets face down).
bool on_facet_of(const BRep& b, int s, const Vec3& q) {
  for (Index p : b.surfaces[s].polygons) {
    const auto& poly = b.polygons[p];
    const Vec3 &a = b.points[poly[0]];
    for (size_t k = 1; k + 1 < poly.size(); ++k) {
      const Vec3 &u = b.points[poly[k]], &w = b.points[poly[k + 1]];
      const Vec3 n = cross(u - a, w - a);
      if (std::abs(dot(q - a, n)) > 1e-9 * norm(n)) continue;
      auto side = [&](const Vec3& e0, const Vec3& e1) { return (e1.x - e0.x) * (q.y - e0.y) - (e1.y - e0.y) * (q.x - e0.x); };
      const double s0 = side(a, u), s1 = side(u, w), s2 = side(w, a), e = 1e-12;
      if ((s0 >= -e && s1 >= -e && s2 >= -e) || (s0 <= e && s1 <= e && s2 <= e)) return true;
    }
  }
  return false;
}

}  // namespace

// The blind hole over a curved bottom (corpus/cad/blind_hole_curved_bottom.geo, derived there:
// the bottom the cylinder (y - 1.5)^2 + (z - 4)^2 = 16). The tube leaves through a different
// facet of it between most pairs of rulings, so rulings are added where its exit changes
// facet: more strips than the circle has points, every exit on a facet of the bottom (and so
// near its cylinder), every corner within the hole's radius of its axis, and the area the
// circle's length times the mean height, 2 pi 0.6 (1 - 0.0225) = 3.686 (along its chords).
TEST(CutsRuled, TubeLeavingThroughACurvedBottomEndsOnItFacetByFacet) {
  const BRep b = read_model(std::string(FUNSHEET_SOURCE_DIR) + "/corpus/cad/blind_hole_curved_bottom.step");
  const classify::Decomposition d = classify::classify(b, {}).decomposition;
  ASSERT_TRUE(d.problems.empty()) << d.problems.front();
  double area = 0;
  const classify::Cut& tube = tube_of(d, area);
  int bottom = -1;  // the curved surface other than the hole's wall
  for (size_t s = 0; s < b.surfaces.size(); ++s)
    if (!b.surfaces[s].planar && static_cast<int>(s) != tube.surface) bottom = static_cast<int>(s);
  ASSERT_GE(bottom, 0);
  int exits = 0;
  for (const auto& p : tube.polygons)
    for (const Vec3& q : p) {
      EXPECT_LE(std::hypot(q.x - 1.5, q.y - 1.5), 0.6 + 1e-9);
      if (std::abs(q.z - 1) < 1e-9) continue;  // a foot, on the floor circle
      ++exits;
      EXPECT_NEAR(std::hypot(q.y - 1.5, q.z - 4), 4, 0.01) << q.x << " " << q.y << " " << q.z;
      EXPECT_TRUE(on_facet_of(b, bottom, q)) << q.x << " " << q.y << " " << q.z;
    }
  EXPECT_GT(exits, 0);
  EXPECT_GT(tube.polygons.size(), 2 * (b.curves[tube.curve].points.size() - 1));
  // The circle's perimeter along its chords (the facets' polygon), times the mean height; less
  // up to the bottom facets' sagitta (they are chords of the bottom too, inside the solid).
  double perimeter = 0;
  const auto& cp = b.curves[tube.curve].points;
  for (size_t k = 0; k + 1 < cp.size(); ++k) perimeter += norm(b.points[cp[k + 1]] - b.points[cp[k]]);
  EXPECT_LT(area, perimeter * (1 - 0.0225) + 1e-3);
  EXPECT_GT(area, perimeter * (1 - 0.0225) - 0.01);
}

// The blind hole over a groove (corpus/cad/blind_hole_over_groove.geo, derived there): the
// tube leaves through the bottom z = 0 where x < 1.8, through the groove's ceiling z = 0.3
// where x > 1.8, and jumps from one to the other along the groove's wall x = 1.8: corners on
// that line at both heights; area 2 pi 0.6 (2/3 + 0.7/3) = 3.393 (a little less).
TEST(CutsRuled, TubeOverAGrooveJumpsAlongItsWall) {
  const BRep b = read_model(std::string(FUNSHEET_SOURCE_DIR) + "/corpus/cad/blind_hole_over_groove.step");
  const classify::Decomposition d = classify::classify(b, {}).decomposition;
  ASSERT_TRUE(d.problems.empty()) << d.problems.front();
  double area = 0;
  const classify::Cut& tube = tube_of(d, area);
  int low_at_wall = 0, high_at_wall = 0;
  for (const auto& p : tube.polygons)
    for (const Vec3& q : p) {
      if (std::abs(q.z - 1) < 1e-9) continue;
      const bool low = std::abs(q.z) < 1e-9, high = std::abs(q.z - 0.3) < 1e-9;
      EXPECT_TRUE(low || high) << q.z;
      if (low) {
        EXPECT_LE(q.x, 1.8 + 1e-9);
      }
      if (high) {
        EXPECT_GE(q.x, 1.8 - 1e-9);
      }
      low_at_wall += low && std::abs(q.x - 1.8) < 1e-9;
      high_at_wall += high && std::abs(q.x - 1.8) < 1e-9;
    }
  EXPECT_GT(low_at_wall, 0);
  EXPECT_GT(high_at_wall, 0);
  const double expected = 2 * M_PI * 0.6 * (2.0 / 3 + 0.7 / 3);
  EXPECT_LT(area, expected);
  EXPECT_GT(area, expected - 0.03);
}

// The blind hole over a tunnel through the block (corpus/cad/blind_hole_over_tunnel.geo,
// derived there): where x > 1.8 the tube's rulings leave through the tunnel's ceiling z = 0.6
// and enter the solid again through its floor z = 0.3; the pieces below the floor are part of
// the tube (they join the first pieces at the tunnel's wall x = 1.8). No point of the tube is
// in the tunnel; every point below the floor's rim is at z = 0, 0.3 or 0.6, those at 0.3 and
// 0.6 with x >= 1.8; the area is 2 pi 0.6 (1 - 0.3 / 3) = 3.393 less the chords. Refused
// before ("its extension's rulings jump ... across the solid").
TEST(CutsRuled, TubeOverATunnelEntersTheSolidAgainBelowIt) {
  const BRep b = read_model(std::string(FUNSHEET_SOURCE_DIR) + "/corpus/cad/blind_hole_over_tunnel.step");
  const classify::Decomposition d = classify::classify(b, {}).decomposition;
  ASSERT_TRUE(d.problems.empty()) << d.problems.front();
  double area = 0;
  const classify::Cut& tube = tube_of(d, area);
  int ceiling = 0, floor = 0, bottom = 0;
  for (const auto& p : tube.polygons) {
    Vec3 c{0, 0, 0};
    for (const Vec3& q : p) c += q / 3.0;
    EXPECT_FALSE(c.x > 1.8 + 1e-9 && c.z > 0.3 + 1e-9 && c.z < 0.6 - 1e-9) << "a triangle in the tunnel at " << c.x << " " << c.z;
    for (const Vec3& q : p) {
      if (std::abs(q.z - 1) < 1e-9) continue;
      const bool low = std::abs(q.z) < 1e-9, mid = std::abs(q.z - 0.3) < 1e-9, high = std::abs(q.z - 0.6) < 1e-9;
      EXPECT_TRUE(low || mid || high) << q.x << " " << q.z;
      if (mid || high) {
        EXPECT_GE(q.x, 1.8 - 1e-9);
      }
      bottom += low, floor += mid, ceiling += high;
    }
  }
  EXPECT_GT(ceiling, 0);
  EXPECT_GT(floor, 0);
  EXPECT_GT(bottom, 0);
  const double expected = 2 * M_PI * 0.6 * (1 - 0.3 / 3);
  EXPECT_LT(area, expected);
  EXPECT_GT(area, expected - 0.03);
}

// The blind hole in a block with a vee bottom (corpus/cad/blind_hole_vee_bottom.geo, derived
// there: the planes z = 0.3 (1.3 - x) / 1.3 and z = 0.3 (x - 1.3) / 1.7 meeting along x = 1.3,
// z = 0): every exit on the plane of its side of the ridge, and a ruling ending on the ridge
// at each of the circle's two points with x = 1.3.
TEST(CutsRuled, TubeLeavingThroughTwoBottomPlanesEndsOnTheRidgeBetweenThem) {
  const BRep b = read_model(std::string(FUNSHEET_SOURCE_DIR) + "/corpus/cad/blind_hole_vee_bottom.step");
  const classify::Decomposition d = classify::classify(b, {}).decomposition;
  ASSERT_TRUE(d.problems.empty()) << d.problems.front();
  double area = 0;
  const classify::Cut& tube = tube_of(d, area);
  std::set<std::pair<long, long>> on_ridge;  // distinct points, in 1e-6 units
  for (const auto& p : tube.polygons)
    for (const Vec3& q : p) {
      if (std::abs(q.z - 1) < 1e-9) continue;
      const double bottom = q.x < 1.3 ? 0.3 * (1.3 - q.x) / 1.3 : 0.3 * (q.x - 1.3) / 1.7;
      EXPECT_NEAR(q.z, bottom, 1e-9) << q.x << " " << q.y;
      if (std::abs(q.x - 1.3) < 1e-9) on_ridge.insert({std::lround(q.y * 1e6), std::lround(q.z * 1e6)});
    }
  EXPECT_EQ(on_ridge.size(), 2u);
}

// gmds' B45 (../shared/external/models/gmds_mambo_tets/B45.vtk, a tet mesh): a box
// [-5, 5] x [-5, 5] x [-2.5, 2.5] with a half-elliptic boss (x = -5 + 5 sin t, y = 2.5 cos t,
// 2 high) on its top against its side x = -5. Under the derived table the boss's wall is
// continued at its concave foot (Type 3) down to the bottom z = -2.5. From its facets the
// ruling at the foot's ends leaned 1.3e-4 out of the side face, and the extension was refused
// ("the ruling at curve point 8 does not meet the boundary"). At an open curve's end the
// ruling is the wall's other curve continued (along_side_curves): the strip's sides are the
// lines x = -5, y = +-2.5 down to the bottom. Every point is on the foot (z = 2.5) or on the
// bottom, none outside the side face, and the area is about 5 times the foot's length.
TEST(CutsRuled, BossWallAgainstASideFaceContinuesAlongTheSideFace) {
  std::filesystem::path f = std::filesystem::path(FUNSHEET_SHARED_DIR) / "external/models/gmds_mambo_tets/B45.vtk";
  if (!std::filesystem::exists(f)) GTEST_SKIP() << f << " absent";
  const BRep b = read_model(f.string());
  const classify::Classification c = exact_derived(b);
  const classify::Decomposition& d = c.decomposition;
  ASSERT_TRUE(d.problems.empty()) << d.problems.front();
  const classify::Cut* strip = nullptr;
  for (const classify::Cut& k : d.cuts)
    if (!k.polygon_normals.empty()) strip = &k;
  ASSERT_NE(strip, nullptr);
  const BRep::Curve& foot = b.curves[strip->curve];
  ASSERT_GE(foot.vertices[0], 0);  // open
  double length = 0;
  for (size_t i = 0; i + 1 < foot.points.size(); ++i) {
    EXPECT_NEAR(b.points[foot.points[i]].z, 2.5, 1e-9);
    length += norm(b.points[foot.points[i + 1]] - b.points[foot.points[i]]);
  }
  double area = 0;
  int side_feet = 0;
  for (const auto& p : strip->polygons) {
    area += polygon_area(p);
    for (const Vec3& q : p) {
      EXPECT_TRUE(std::abs(q.z - 2.5) < 1e-9 || std::abs(q.z + 2.5) < 1e-9) << q.z;
      EXPECT_GE(q.x, -5);
      side_feet += q.x == -5 && std::abs(std::abs(q.y) - 2.5) < 1e-9 && std::abs(q.z + 2.5) < 1e-9;
    }
  }
  EXPECT_GT(side_feet, 0);
  // (Its inner rulings, from the facets' normals, lean off the vertical by a few thousandths.)
  EXPECT_NEAR(area, 5 * length, 5e-3 * area);
}
