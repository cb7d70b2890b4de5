// The PLC builder: cuts embedded as internal facets, split exactly where they cross.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <set>

#include "classify/report.hpp"
#include "generate/generate.hpp"
#include "unit/plc_fixtures.hpp"

using namespace funsheet;
using namespace funsheet::generate;
using funsheet::testing::area_per_marker;
using funsheet::testing::box_brep;

namespace {

int count_marker(const Plc& plc, int m) { return static_cast<int>(std::count(plc.markers.begin(), plc.markers.end(), m)); }

Index find_point(const Plc& plc, Vec3 p) {
  for (size_t i = 0; i < plc.points.size(); ++i)
    if (norm(plc.points[i] - p) < 1e-12) return static_cast<Index>(i);
  return kNone;
}

}  // namespace

TEST(Plc, CubeWithoutCutsIsTwelveTriangles) {
  Plc plc = build_plc(box_brep(), {});
  // 6 quads, 2 triangles each; the 8 corners and nothing else.
  EXPECT_EQ(plc.triangles.size(), 12u);
  EXPECT_EQ(plc.points.size(), 8u);
  EXPECT_EQ(plc.intersection_points, 0);
  EXPECT_TRUE(validate_plc(plc).empty());
  for (int s = 0; s < 6; ++s) EXPECT_NEAR(area_per_marker(plc)[s], 1.0, 1e-12);
}

TEST(Plc, HorizontalCutSplitsTheFourWalls) {
  // The square z = 1/2: its corners lie on the 4 vertical edges, its border on the 4 walls.
  Plc plc = build_plc(box_brep(), {{{{0, 0, .5}, {1, 0, .5}, {1, 1, .5}, {0, 1, .5}}, 0}});
  EXPECT_TRUE(validate_plc(plc).empty());
  EXPECT_EQ(plc.points.size(), 12u);  // 8 corners + 4 cut corners
  EXPECT_EQ(plc.intersection_points, 0);
  // cut: 2 triangles; bottom, top: 2 each; each wall = two 1 x 1/2 rectangles = 4 triangles.
  EXPECT_EQ(count_marker(plc, cut_label(0)), 2);
  for (int s = 0; s < 4; ++s) EXPECT_EQ(count_marker(plc, s), 4) << "wall " << s;
  EXPECT_EQ(plc.triangles.size(), 2u + 4u + 16u);
  EXPECT_NEAR(area_per_marker(plc)[cut_label(0)], 1.0, 1e-12);
}

TEST(Plc, CrossingDiagonalCutsShareTheirIntersection) {
  // The two vertical diagonal planes of the unit cube (the house's two cut planes through
  // the apex, Fig. 15): they cross along x = y = 1/2, whose ends are 2 new points on the
  // bottom and the top, each the crossing of the two diagonals there.
  std::vector<CutPolygon> cuts{{{{0, 0, 0}, {1, 1, 0}, {1, 1, 1}, {0, 0, 1}}, 0},
                               {{{1, 0, 0}, {0, 1, 0}, {0, 1, 1}, {1, 0, 1}}, 1}};
  Plc plc = build_plc(box_brep(), cuts);
  EXPECT_TRUE(validate_plc(plc).empty());
  EXPECT_EQ(plc.intersection_points, 2);
  EXPECT_EQ(plc.points.size(), 10u);
  EXPECT_NE(find_point(plc, {.5, .5, 0}), kNone);
  EXPECT_NE(find_point(plc, {.5, .5, 1}), kNone);
  // Bottom and top are cut into 4 triangles by the two diagonals; each cut into 2 halves,
  // each a rectangle = 2 triangles.
  EXPECT_EQ(count_marker(plc, 4), 4);
  EXPECT_EQ(count_marker(plc, 5), 4);
  EXPECT_EQ(count_marker(plc, cut_label(0)), 4);
  EXPECT_EQ(count_marker(plc, cut_label(1)), 4);
  EXPECT_NEAR(area_per_marker(plc)[cut_label(0)], std::sqrt(2.0), 1e-12);
  // The crossing segment is an edge of triangles of both cuts.
  Index lo = find_point(plc, {.5, .5, 0}), hi = find_point(plc, {.5, .5, 1});
  std::set<int> markers_on_segment;
  for (size_t t = 0; t < plc.triangles.size(); ++t) {
    const auto& v = plc.triangles[t];
    int hits = (v[0] == lo || v[1] == lo || v[2] == lo) + (v[0] == hi || v[1] == hi || v[2] == hi);
    if (hits == 2) markers_on_segment.insert(plc.markers[t]);
  }
  EXPECT_EQ(markers_on_segment, (std::set<int>{cut_label(0), cut_label(1)}));
}

TEST(Plc, CrossingCutsOfARotatedHouseMeetAlongOneSegment) {
  // The house (Fig. 15) turned by a rigid motion, its coordinates rounded to doubles: its two
  // diagonal cut polygons through the apex are planar only up to rounding, and each is split
  // into planar triangles. They must still cross along one segment, from the apex to the
  // crossing of the two bottom diagonals (the one intersection point, as unrotated), an edge
  // of triangles of both cuts. (Triangulated each on its own, they crossed along a zigzag of
  // points that coincide in doubles, and the PLC was refused.)
  const funsheet::testing::RigidMotion move{0.28287447898629281, -0.59040616057788553, -0.35619317587391414,
                                             -0.66673009242928916,
                                             {-2.9390176786049826, 3.1332125135732003, 3.2358887253344548}};
  // a apex; b..e eaves; f..i bottom corners under them (corpus/house.off).
  const std::vector<Vec3> house{{1, 1, 2}, {0, 0, 1}, {2, 0, 1}, {2, 2, 1}, {0, 2, 1},
                                {0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
  std::vector<Vec3> P;
  for (const Vec3& p : house) P.push_back(move(p));
  BRep b = build_brep(P, {{1, 2, 0}, {2, 3, 0}, {3, 4, 0}, {4, 1, 0}, {5, 8, 7, 6}, {5, 6, 2, 1}, {6, 7, 3, 2},
                          {7, 8, 4, 3}, {8, 5, 1, 4}},
                      "rotated house");
  std::vector<CutPolygon> cuts{{{P[5], P[7], P[3], P[0], P[1]}, 0}, {{P[8], P[4], P[0], P[2], P[6]}, 1}};
  Plc plc;
  ASSERT_NO_THROW(plc = build_plc(b, cuts));
  EXPECT_TRUE(validate_plc(plc).empty());
  EXPECT_EQ(plc.intersection_points, 1);
  std::set<std::pair<Index, Index>> edges[2];
  for (size_t k = 0; k < plc.triangles.size(); ++k)
    for (int c = 0; c < 2; ++c)
      if (plc.markers[k] == cut_label(c))
        for (int i = 0; i < 3; ++i) {
          Index u = plc.triangles[k][i], v = plc.triangles[k][(i + 1) % 3];
          edges[c].insert({std::min(u, v), std::max(u, v)});
        }
  std::vector<std::pair<Index, Index>> shared;
  std::set_intersection(edges[0].begin(), edges[0].end(), edges[1].begin(), edges[1].end(),
                        std::back_inserter(shared));
  ASSERT_EQ(shared.size(), 1u);
  Index apex = kNone;
  for (size_t i = 0; i < plc.points.size(); ++i)
    if (norm(plc.points[i] - P[0]) < 1e-12) apex = static_cast<Index>(i);
  EXPECT_TRUE(shared[0].first == apex || shared[0].second == apex);
  const Index foot = shared[0].first == apex ? shared[0].second : shared[0].first;
  EXPECT_NEAR(norm(plc.points[foot] - move({1, 1, 0})), 0, 1e-12);
}

TEST(Plc, RotatedHouseCornerHasItsFiveCutsAndAValidPlc) {
  // corpus/house_corner.off (Fig. 17) under the derived table, moved by three rigid motions
  // that our measurement found refused (docs/generator.md, "Rigid motions"). The first two: a triangle
  // of the cycle cut 0 crossed one of an extension cut that ends on cut 0's plane (its edge
  // on the crossing line, which the crossing step must count as inside it). The third: a
  // third cycle cut, the same plane as the first, whose section kept one corner within
  // rounding of its neighbours' segment. The unmoved model has 5 cuts.
  const std::filesystem::path f = std::filesystem::path(FUNSHEET_SOURCE_DIR) / "corpus/house_corner.off";
  if (!std::filesystem::exists(f)) GTEST_SKIP() << f << " absent";
  const funsheet::testing::RigidMotion motions[] = {
      {-0.27143297192843752, -0.68843633564787776, -0.30831893429703494, 0.59776164837145529,
       {-0.34349929900226694, 0.078412730622710924, 0.87384828849896934}},
      {-0.45320527333897898, 0.28681351500726548, 0.7694285327875463, 0.34687565604885323,
       {4.9828262751795069, -3.0590452127625256, 1.708867302659983}},
      {-0.79056424415964044, -0.34058726362097413, -0.46589804226461701, -0.20481090285790618,
       {3.4933616138993013, -3.1427582612626459, -2.6944139103453191}},
  };
  const BRep original = read_model(f.string());
  for (const auto& move : motions) {
    std::vector<Vec3> P;
    for (const Vec3& p : original.points) P.push_back(move(p));
    BRep b = build_brep(P, original.polygons, "moved house_corner");
    classify::ClassifyOptions co;
    co.rules = classify::Rules::derived;
    const Plan plan = plan_from_classification(b, classify::classify(b, co));
    std::set<int> ids;
    for (const CutPolygon& c : plan.cuts) ids.insert(c.id);
    EXPECT_EQ(ids.size(), 5u);
    Plc plc;
    EXPECT_NO_THROW(plc = build_plc(b, plan.cuts));
    EXPECT_TRUE(validate_plc(plc).empty());
  }
}

TEST(Plc, InteriorCrossingOfTwoCutsIsAnExactNewPoint) {
  // Two perpendicular squares x = 1/3 and z = 1/3: their crossing segment x = z = 1/3
  // ends on the walls y = 0 and y = 1; 1/3 is not a double, the point is computed once.
  double t = 1.0 / 3.0;
  std::vector<CutPolygon> cuts{{{{t, 0, 0}, {t, 1, 0}, {t, 1, 1}, {t, 0, 1}}, 0},
                               {{{0, 0, t}, {1, 0, t}, {1, 1, t}, {0, 1, t}}, 1}};
  Plc plc = build_plc(box_brep(), cuts);
  EXPECT_TRUE(validate_plc(plc).empty());
  EXPECT_EQ(plc.intersection_points, 2);
  // Wall y = 0 (surface 2) is split into 4 rectangles by the two cut borders: 8 triangles.
  EXPECT_EQ(count_marker(plc, 2), 8);
  EXPECT_NEAR(area_per_marker(plc)[2], 1.0, 1e-12);
  EXPECT_NEAR(area_per_marker(plc)[cut_label(0)], 1.0, 1e-12);
}

TEST(Plc, CutCornersNearTheModelAreSnapped) {
  double e = 1e-13;
  Plc plc = build_plc(box_brep(), {{{{e, 0, .5}, {1, -e, .5}, {1, 1, .5 + e}, {0, 1, .5}}, 3}});
  EXPECT_TRUE(validate_plc(plc).empty());
  EXPECT_EQ(plc.points.size(), 12u);
  EXPECT_EQ(count_marker(plc, cut_label(3)), 2);
}

TEST(Plc, BadCutsAreRejectedWithAMessage) {
  BRep cube = box_brep();
  auto message = [&](std::vector<CutPolygon> cuts) {
    try {
      build_plc(cube, cuts);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({{{{0, 0, .5}, {1, 0, .5}}, 0}}).find("cut 0"), std::string::npos);
  // A bow tie.
  EXPECT_NE(message({{{{0, 0, .5}, {1, 1, .5}, {1, 0, .5}, {0, 1, .5}}, 1}}).find("self-intersecting"),
            std::string::npos);
  // Two overlapping coplanar cuts.
  std::string m = message({{{{0, 0, .5}, {1, 0, .5}, {1, 1, .5}, {0, 1, .5}}, 0},
                           {{{.2, .2, .5}, {.8, .2, .5}, {.8, .8, .5}}, 1}});
  EXPECT_NE(m.find("invalid"), std::string::npos) << m;
  // A cut poking out of the solid crosses the model's boundary without being split there
  // (it is not inside the solid): rejected too.
  EXPECT_NE(message({{{{.5, .5, .5}, {2, .5, .5}, {2, .6, .5}}, 2}}), "");
}

TEST(Plc, OpenModelIsRejected) {
  BRep open = box_brep();  // read_model refuses open models; the PLC builder checks again
  open.polygons.pop_back();
  open.polygon_surface.pop_back();
  try {
    build_plc(open, {});
    FAIL() << "an open model was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("closed"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("test-model"), std::string::npos) << e.what();
  }
}

TEST(Plc, ValidatorFindsCrossingAndRepeatedTriangles) {
  Plc plc;
  plc.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {.2, .2, -1}, {.2, .2, 1}, {.3, .1, 1}};
  plc.triangles = {{0, 1, 2}, {3, 4, 5}};
  plc.markers = {cut_label(0), cut_label(1)};
  auto p = validate_plc(plc);
  bool crossing = false;
  for (auto& s : p) crossing |= s.find("cross") != std::string::npos;
  EXPECT_TRUE(crossing);
  plc.triangles = {{0, 1, 2}, {2, 1, 0}};
  p = validate_plc(plc);
  bool repeated = false;
  for (auto& s : p) repeated |= s.find("same") != std::string::npos;
  EXPECT_TRUE(repeated);
}

TEST(Plc, ASpikeIsDroppedAndAPinchedCutIsSplitIntoItsParts) {
  // The square z = 1/2 with a spike up its right edge and back, (1,0) -> (1,0.5) -> (1,0), as
  // a section whose plane only touches the model along an edge has one: the same PLC as the
  // plain square (2 cut triangles, area 1).
  Plc spiked = build_plc(box_brep(), {{{{0, 0, .5}, {1, 0, .5}, {1, .5, .5}, {1, 0, .5}, {1, 1, .5}, {0, 1, .5}}, 0}});
  EXPECT_TRUE(validate_plc(spiked).empty());
  EXPECT_EQ(count_marker(spiked, cut_label(0)), 2);
  EXPECT_NEAR(area_per_marker(spiked)[cut_label(0)], 1.0, 1e-12);
  // Two triangles of z = 1/2 touching at the centre, given as one loop through it twice:
  // (0,0) (1,0) (.5,.5) (1,1) (0,1) (.5,.5). Its parts: (.5,.5) (1,1) (0,1) and (0,0) (1,0)
  // (.5,.5), each a quarter of the square: 2 cut triangles, area 1/2 in all.
  Plc pinched = build_plc(box_brep(), {{{{0, 0, .5}, {1, 0, .5}, {.5, .5, .5}, {1, 1, .5}, {0, 1, .5}, {.5, .5, .5}}, 0}});
  EXPECT_TRUE(validate_plc(pinched).empty());
  EXPECT_EQ(count_marker(pinched, cut_label(0)), 2);
  EXPECT_NEAR(area_per_marker(pinched)[cut_label(0)], 0.5, 1e-12);
}

TEST(PlcExternal, ScrewThreadCutsOnFacingFlanksAndAlongBentFacetsMakeAValidPlc) {
  // nightmare_of_polycubes' cuboid screw thread under the derived table. Two of its cut
  // pairs are the extensions of two faces on one plane facing each other (y = 4000 from the
  // thread's faces at x in [1000, 9000] and y = 6000 likewise): each pair is one set of
  // triangles (the second cut has faces_of), where the PLC held them twice ("triangles ...
  // are the same"). And the extension of the face x = 8000 runs along the slanted faces of
  // the thread, each a fan of facets planar on their own in the file's rounded coordinates:
  // its border now has a corner on every facet edge it crosses (before, a chord across them
  // gave a sliver of cut outside the model, its centroid 1e-10 outside).
  const std::filesystem::path f =
      std::filesystem::path(FUNSHEET_SHARED_DIR) / "external/models/nightmare_of_polycubes/cuboid_screw_thread.step";
  if (!std::filesystem::exists(f)) GTEST_SKIP() << f << " absent";
  BRep b = read_model(f.string());
  classify::ClassifyOptions co;
  co.rules = classify::Rules::derived;
  const classify::Classification c = classify::classify(b, co);
  ASSERT_TRUE(c.valid);
  int shared = 0;
  for (const classify::Cut& k : c.decomposition.cuts)
    if (k.faces_of >= 0) {
      ++shared;
      const classify::Cut& o = c.decomposition.cuts[k.faces_of];
      EXPECT_NEAR(dot(k.normal, o.normal), -1, 1e-9);
      EXPECT_NEAR(k.offset, -o.offset, 1e-6);
    }
  EXPECT_GE(shared, 2);
  const Plan plan = plan_from_classification(b, c);
  Plc plc;
  ASSERT_NO_THROW(plc = build_plc(b, plan.cuts));
  EXPECT_TRUE(validate_plc(plc, 1).empty());
  // A cut on another's faces has no triangle of its own; the other has.
  for (const CutPolygon& p : plan.cuts)
    if (p.faces_of >= 0) {
      EXPECT_EQ(count_marker(plc, cut_label(p.id)), 0);
      EXPECT_GT(count_marker(plc, cut_label(p.faces_of)), 0);
    }
}

TEST(Plc, AFlatTriangleIsRemovedAndItsNeighboursAreSplitAtItsMiddleCorner) {
  // The square [0,1]^2 at z = 0 as triangles (0,1,2), (0,2,3), and the flat triangle
  // (0,4,2) with point 4 = (1/2, 1/2, 0) on the diagonal 0-2, as rounding leaves one. The flat
  // one goes; each triangle on the edge 0-2 is split at 4 in its orientation: (0,1,2) into
  // (2,4,1) and (4,0,1), (0,2,3) into (0,4,3) and (4,2,3).
  Plc plc;
  plc.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 0}};
  plc.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 4, 2}};
  plc.markers = {7, 7, 9};
  split_flat_triangles(plc);
  ASSERT_EQ(plc.triangles.size(), 4u);
  EXPECT_EQ(count_marker(plc, 9), 0);
  EXPECT_EQ(count_marker(plc, 7), 4);
  // The area, 1, and the orientation (+z) are kept; every triangle uses point 4 and none
  // has the edge 0-2.
  double area = 0;
  for (const auto& t : plc.triangles) {
    const Vec3 n = cross(plc.points[t[1]] - plc.points[t[0]], plc.points[t[2]] - plc.points[t[0]]);
    EXPECT_GT(n.z, 0);
    area += 0.5 * n.z;
    EXPECT_NE(std::find(t.begin(), t.end(), 4), t.end());
    const bool has0 = std::find(t.begin(), t.end(), 0) != t.end(), has2 = std::find(t.begin(), t.end(), 2) != t.end();
    EXPECT_FALSE(has0 && has2);
  }
  EXPECT_NEAR(area, 1.0, 1e-15);
  // A triangle that is not flat is left alone.
  Plc solid = plc;
  split_flat_triangles(solid);
  EXPECT_EQ(solid.triangles, plc.triangles);
}

TEST(Plc, ValidatorFindsPointsCloserThanTetgenWouldKeepApart) {
  // A tetrahedron's four faces, and a fifth point 1e-12 from corner 0 (the diagonal is
  // sqrt(3)): below 1e-9 of the diagonal, TetGen would merge the two.
  Plc plc;
  plc.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1e-12, 0, 0}};
  plc.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  plc.markers = {0, 1, 2, 3};
  const std::vector<std::string> p = validate_plc(plc);
  ASSERT_FALSE(p.empty());
  EXPECT_NE(p.front().find("points 0 and 4 are"), std::string::npos) << p.front();
  plc.points[4] = {1e-6, 0, 0};  // 5.8e-7 of the diagonal: apart
  EXPECT_TRUE(validate_plc(plc).empty());
}

TEST(Plc, ACutEdgeThatPassesAnEarlierCornerByRoundingGoesThroughIt) {
  // The unit cube. Cut 0: the half section z = 1/2 for x >= 0.3, its corner (0.3, 0, 0.5) on
  // the face y = 0. Cut 1: the plane through (0.3, 0, 0) and (0.3 + 2e-13, 0, 1), tilted by
  // 2e-13 about y, so that its edge along the face y = 0 passes cut 0's corner 1e-13 away
  // (far below the snapping tolerance, 1.7e-9). Without the corner on that edge, the face
  // y = 0 would hold the corner and the edge 1e-13 apart (a sliver), and the two cuts' crossing
  // would end at a second point 1e-13 from the corner; TetGen merges such points. Derived by
  // hand: the corner becomes a corner of cut 1 too, every PLC point is at least 1e-9 of the
  // diagonal from every other, and no triangle is lower than that.
  const double e = 2e-13;
  std::vector<CutPolygon> cuts{{{{0.3, 0, 0.5}, {1, 0, 0.5}, {1, 1, 0.5}, {0.3, 1, 0.5}}, 0},
                               {{{0.3, 0, 0}, {0.3, 1, 0}, {0.3 + e, 1, 1}, {0.3 + e, 0, 1}}, 1}};
  Plc plc;
  ASSERT_NO_THROW(plc = build_plc(box_brep(), cuts));
  EXPECT_TRUE(validate_plc(plc).empty());
  const double diag = std::sqrt(3.0);
  for (size_t i = 0; i < plc.points.size(); ++i)
    for (size_t j = i + 1; j < plc.points.size(); ++j)
      EXPECT_GT(norm(plc.points[i] - plc.points[j]), 1e-9 * diag) << "points " << i << " and " << j;
  for (const auto& t : plc.triangles) {
    const Vec3 &p = plc.points[t[0]], &q = plc.points[t[1]], &r = plc.points[t[2]];
    const double longest = std::max({norm(q - p), norm(r - q), norm(p - r)});
    EXPECT_GT(norm(cross(q - p, r - p)) / longest, 1e-9 * diag);
  }
  const Index corner = find_point(plc, {0.3, 0, 0.5});
  ASSERT_NE(corner, kNone);
  bool on_cut1 = false;
  for (size_t t = 0; t < plc.triangles.size(); ++t)
    if (plc.markers[t] == cut_label(1))
      on_cut1 = on_cut1 || std::find(plc.triangles[t].begin(), plc.triangles[t].end(), corner) != plc.triangles[t].end();
  EXPECT_TRUE(on_cut1);
}
