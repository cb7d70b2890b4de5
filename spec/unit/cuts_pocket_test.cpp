// Cuts of a box with a square pocket (trimesh's origin_inside.STL, ../shared/external):
// the [-0.5, 0.5]^3 box with the pocket [-0.375, -0.125] x [0.125, 0.375] x [0, 0.5].
// Two facts the decomposition (Sect. 3.2-3.3) must respect there, derived by hand:
//  - the two diagonal cycles through opposite pocket corners lie in one plane and bound the
//    same section: one cut (and one pair of level 3 sheets) serves both, never two copies;
//  - the pocket floor's plane continued into the solid (the extension at its Type 3 edges)
//    is the ring z = 0 around the pocket: area 1 - 0.25^2, and nothing of it lies on the
//    floor itself (a cut over the floor would duplicate the model's own facets).
#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>

#include <algorithm>
#include <filesystem>

#include "classify/classify.hpp"
#include "classify/cycles.hpp"
#include "generate/plc.hpp"
#include "cuts_test_util.hpp"
#include "model/read_model.hpp"

using namespace funsheet;

namespace {

using test::polygon_area;

/// Sum of the corners of a cut's polygons (with the area: a fingerprint of its region).
Vec3 corner_sum(const classify::Cut& c) {
  Vec3 s{0, 0, 0};
  for (const auto& p : c.polygons)
    for (const Vec3& q : p) s += q;
  return s;
}

/// No two cuts lie in one plane with the same area and corners (coinciding cuts would give
/// TetGen the same triangles twice).
void expect_no_coinciding_cuts(const classify::Decomposition& d) {
  for (size_t i = 0; i < d.cuts.size(); ++i)
    for (size_t j = i + 1; j < d.cuts.size(); ++j) {
      if (d.cuts[i].polygons.empty() || d.cuts[j].polygons.empty()) continue;
      bool same_plane = std::abs(std::abs(dot(d.cuts[i].normal, d.cuts[j].normal)) - 1) < 1e-9 &&
                        std::abs(std::abs(d.cuts[i].offset) - std::abs(d.cuts[j].offset)) < 1e-9;
      double ai = 0, aj = 0;
      for (auto& p : d.cuts[i].polygons) ai += polygon_area(p);
      for (auto& p : d.cuts[j].polygons) aj += polygon_area(p);
      EXPECT_FALSE(same_plane && std::abs(ai - aj) < 1e-9 && norm(corner_sum(d.cuts[i]) - corner_sum(d.cuts[j])) < 1e-9)
          << "cuts " << i << " and " << j << " coincide";
    }
}

}  // namespace

// CGAL's extruded P (../shared/external/models/cgal/P.off) under the derived table: the
// notch face x = 1 (surface 3) and the hole's wall x = 1 (surface 10) are coplanar, both
// facing +x, and each one's extension is the rectangle x = 1, 2 <= y <= 3 between them: one
// cut, and one level 2 sheet capturing both surfaces (as Fig. 7b's sheet captures two).
TEST(CutsCoplanar, TwoSurfacesJoinedThroughTheVolumeShareOneSheet) {
  std::filesystem::path f = std::filesystem::path(FUNSHEET_SHARED_DIR) / "external/models/cgal/P.off";
  if (!std::filesystem::exists(f)) GTEST_SKIP() << f << " absent";
  BRep b = read_model(f.string());
  classify::GreedyResult g = classify::solve_greedy(b, classify::Rules::derived);
  ASSERT_TRUE(g.ended) << g.failure;
  classify::Decomposition d = classify::decompose(b, g.types);
  expect_no_coinciding_cuts(d);
  bool joined = false;
  for (const auto& fs : d.fun_sheets)
    if (fs.level == 2) {
      bool has3 = std::count(fs.surfaces.begin(), fs.surfaces.end(), 3) > 0;
      bool has10 = std::count(fs.surfaces.begin(), fs.surfaces.end(), 10) > 0;
      joined = joined || (has3 && has10);
    }
  EXPECT_TRUE(joined) << "surfaces 3 and 10 are not on one level 2 sheet";
}

TEST(CutsPocket, SharedCyclePlaneAndFloorRing) {
  std::filesystem::path f = std::filesystem::path(FUNSHEET_SHARED_DIR) / "external/models/trimesh/origin_inside.STL";
  if (!std::filesystem::exists(f)) GTEST_SKIP() << f << " absent";
  BRep b = read_model(f.string());
  classify::GreedyResult g = classify::solve_greedy(b, classify::Rules::paper);
  ASSERT_TRUE(g.ended) << g.failure;
  classify::Decomposition d = classify::decompose(b, g.types);
  expect_no_coinciding_cuts(d);
  // Cycles sharing a cut point to one index.
  int cycles_with_cut = 0;
  for (const auto& cy : d.cycles) cycles_with_cut += cy.cut >= 0;
  int cycle_cuts = 0;
  for (const auto& c : d.cuts) cycle_cuts += c.kind == "cycle";
  EXPECT_LT(cycle_cuts, cycles_with_cut);
  // The floor's extension: the ring.
  bool found = false;
  for (const auto& c : d.cuts) {
    if (c.kind != "extension" || std::abs(c.normal.z) < 0.5) continue;
    found = true;
    double a = 0;
    for (const auto& p : c.polygons) {
      a += polygon_area(p);
      Vec3 m{0, 0, 0};
      for (const Vec3& q : p) m += q / static_cast<double>(p.size());
      EXPECT_FALSE(m.x > -0.375 && m.x < -0.125 && m.y > 0.125 && m.y < 0.375) << "a cut polygon on the pocket floor";
    }
    EXPECT_NEAR(a, 1.0 - 0.25 * 0.25, 1e-12);
    // A ring is given as its triangles, which come out of a set of face handles (memory
    // order): they are sorted by all their corners, (x, y, z) one after the other, so that
    // two runs give one order (triangles round one corner share their first two corners).
    auto before = [](const std::vector<Vec3>& x, const std::vector<Vec3>& y) {
      return std::lexicographical_compare(x.begin(), x.end(), y.begin(), y.end(), [](const Vec3& p, const Vec3& q) {
        return std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z);
      });
    };
    EXPECT_GT(c.polygons.size(), 1u) << "the ring is one polygon: not given as triangles";
    for (size_t k = 1; k < c.polygons.size(); ++k) EXPECT_TRUE(before(c.polygons[k - 1], c.polygons[k])) << "polygons " << k - 1 << ", " << k;
  }
  EXPECT_TRUE(found) << "no extension of the pocket floor";
  // And TetGen's input is valid (no triangle twice).
  std::vector<generate::CutPolygon> cuts;
  for (size_t k = 0; k < d.cuts.size(); ++k)
    for (const auto& p : d.cuts[k].polygons)
      if (d.cuts[k].problem.empty()) cuts.push_back({p, static_cast<int>(k), d.cuts[k].normal});
  EXPECT_NO_THROW(generate::build_plc(b, cuts));
}
