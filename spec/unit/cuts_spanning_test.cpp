// The cut of a cycle of Type 2 curves that is not planar (classify/cycle_cuts.cpp,
// detail::spanning_surface): a triangulated surface spanning the cycle inside the solid.
//
// The model, derived by hand: the regular octahedron (corpus/octahedron.off, vertices
// 0 = +z, 1 = +x, 2 = +y, 3 = -x, 4 = -y, 5 = -z) with +z moved to (0.2, 0.1, 1) and +x to
// (1, 0.3, 0.2). Its faces are triangles, so it stays a convex polyhedron with 8 planar faces,
// every vertex 4-valent. The paper's greedy gives it the regular octahedron's assignment: two
// closed cycles of Type 2 curves, 0-2-5-4 and 1-2-3-4, two level 1 sheets and four level 3
// ones (two per cycle cut), so 16 blocks as the octahedron. Neither cycle is planar any more
// (0 is off the plane x = 0 of 2, 5, 4; 1 is off the plane z = 0 of 2, 3, 4), so each cut is a
// spanning surface: a disc (Euler characteristic 1) whose border is exactly the cycle's four
// straight curves, inside the octahedron, touching its boundary nowhere else.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include "classify/classify.hpp"
#include "classify/cycles.hpp"
#include "classify/report.hpp"
#include "generate/generate.hpp"
#include "model/read_model.hpp"

using namespace funsheet;

namespace {

const std::vector<Vec3> kSkewOctahedron{{0.2, 0.1, 1}, {1, 0.3, 0.2}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
const std::vector<std::array<int, 3>> kFaces{{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1},
                                             {5, 2, 1}, {5, 3, 2}, {5, 4, 3}, {5, 1, 4}};

std::string write_skew_octahedron() {
  const std::string path = testing::TempDir() + "/skew_octahedron.off";
  std::ofstream f(path);
  f.precision(17);
  f << "OFF\n6 8 0\n";
  for (const Vec3& p : kSkewOctahedron) f << p.x << " " << p.y << " " << p.z << "\n";
  for (const auto& t : kFaces) f << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return path;
}

/// Signed distance to the octahedron's nearest face plane: negative inside.
double outside_by(const Vec3& p) {
  double worst = -HUGE_VAL;
  for (const auto& t : kFaces) {
    const Vec3 &a = kSkewOctahedron[t[0]], &b = kSkewOctahedron[t[1]], &c = kSkewOctahedron[t[2]];
    const Vec3 n = normalized(cross(b - a, c - a));  // outward: the faces wind counter-clockwise
    worst = std::max(worst, dot(p - a, n));
  }
  return worst;
}

using Key = std::array<long long, 3>;
Key key(const Vec3& p) { return {std::llround(p.x * 1e9), std::llround(p.y * 1e9), std::llround(p.z * 1e9)}; }

}  // namespace

TEST(CutsSpanning, SkewOctahedronCyclesAreSpannedByDiscsInsideTheSolid) {
  const BRep b = read_model(write_skew_octahedron());
  const classify::Classification c = classify::classify(b, {});
  ASSERT_TRUE(c.valid);
  const classify::Decomposition& d = c.decomposition;
  EXPECT_TRUE(d.problems.empty()) << d.problems.front();
  ASSERT_EQ(d.cycles.size(), 2u);
  for (const classify::Cycle& cy : d.cycles) {
    ASSERT_TRUE(cy.closed);
    ASSERT_EQ(cy.vertices.size(), 4u);
    ASSERT_GE(cy.cut, 0);
    const classify::Cut& cut = d.cuts[cy.cut];
    EXPECT_EQ(cut.kind, "cycle");
    ASSERT_FALSE(cut.polygon_normals.empty());
    ASSERT_EQ(cut.polygons.size(), cut.polygon_normals.size());

    // A disc: V - E + F = 1, its border the cycle's four segments (each edge used once).
    std::set<Key> vertices;
    std::map<std::pair<Key, Key>, int> edges;
    for (size_t i = 0; i < cut.polygons.size(); ++i) {
      const auto& t = cut.polygons[i];
      ASSERT_EQ(t.size(), 3u);
      for (int k = 0; k < 3; ++k) {
        vertices.insert(key(t[k]));
        Key u = key(t[k]), w = key(t[(k + 1) % 3]);
        ++edges[{std::min(u, w), std::max(u, w)}];
      }
      // Each triangle's "+" normal is its corners' and lies on the side of the cut's normal.
      const Vec3 n = normalized(cross(t[1] - t[0], t[2] - t[0]));
      EXPECT_NEAR(norm(n - cut.polygon_normals[i]), 0, 1e-9);
      EXPECT_GT(dot(n, cut.normal), 0);
    }
    EXPECT_EQ(static_cast<long>(vertices.size()) - static_cast<long>(edges.size()) +
                  static_cast<long>(cut.polygons.size()),
              1);
    std::set<std::pair<Key, Key>> border, cycle;
    for (const auto& [e, uses] : edges) {
      EXPECT_LE(uses, 2);
      if (uses == 1) border.insert(e);
    }
    for (size_t k = 0; k < 4; ++k) {
      Key u = key(b.points[b.vertices[cy.vertices[k]].point]), w = key(b.points[b.vertices[cy.vertices[(k + 1) % 4]].point]);
      cycle.insert({std::min(u, w), std::max(u, w)});
    }
    EXPECT_EQ(border, cycle);

    // Inside: the border on the boundary, every other point strictly inside.
    std::set<Key> on_cycle;
    for (int v : cy.vertices) on_cycle.insert(key(b.points[b.vertices[v].point]));
    for (const auto& t : cut.polygons)
      for (const Vec3& p : t) {
        if (on_cycle.count(key(p))) continue;
        EXPECT_LT(outside_by(p), -1e-3) << p.x << " " << p.y << " " << p.z;
      }
  }
}

TEST(CutsSpanning, SkewOctahedronGivesTheOctahedronsSixteenFundamentalBlocks) {
  const BRep b = read_model(write_skew_octahedron());
  generate::GenerateOptions go;
  go.refine = 2;
  const generate::GenerateResult r = generate::generate(b, {}, go);
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  EXPECT_EQ(r.inserted, (std::array<int, 3>{2, 0, 4}));
  EXPECT_EQ(r.blocks.num_hexes(), 16);
  EXPECT_TRUE(r.blocks_fundamental);
  EXPECT_EQ(generate::result_status(r), "ok");
}

// Two bores crossing in a block (corpus/cad/crossing_bores.geo, derived there): the axial
// planes of the two bores share z = 0, planned once with the four rims (two cuts on one plane
// would give TetGen the same triangles twice); and the cycle round the void where the bores
// meet is refused in one line, naming it.
TEST(CutsSpanning, CrossingBoresShareTheirAxialPlaneAndTheirEllipseCutIsRefused) {
  const BRep b = read_model(std::string(FUNSHEET_SOURCE_DIR) + "/corpus/cad/crossing_bores.step");
  ASSERT_EQ(b.surfaces.size(), 10u);
  ASSERT_EQ(b.curves.size(), 20u);
  const classify::Decomposition d = classify::classify(b, {}).decomposition;
  std::vector<const classify::Cut*> axial;
  for (const classify::Cut& k : d.cuts)
    if (k.kind == "axial") axial.push_back(&k);
  ASSERT_EQ(axial.size(), 3u);
  int on_z = 0;
  for (const classify::Cut* k : axial) {
    EXPECT_NEAR(k->offset, 0, 1e-9);
    int axes = 0;
    for (double c : {k->normal.x, k->normal.y, k->normal.z}) axes += std::abs(std::abs(c) - 1) < 1e-9;
    EXPECT_EQ(axes, 1);
    if (std::abs(std::abs(k->normal.z) - 1) < 1e-9) {
      ++on_z;
      EXPECT_EQ(k->curves.size(), 4u);  // the four rims
    } else {
      EXPECT_EQ(k->curves.size(), 2u);  // one bore's two rims
    }
  }
  EXPECT_EQ(on_z, 1);
  ASSERT_EQ(d.cycles.size(), 1u);
  ASSERT_FALSE(d.problems.empty());
  EXPECT_NE(d.problems.front().find(": the polygon bounded by the cycle lies outside the solid (the cycle goes round a void"),
            std::string::npos)
      << d.problems.front();
}
