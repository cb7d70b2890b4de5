// The extension of a curved surface along its tangent plane at a straight Type 3 curve
// (classify/extension_cuts.cpp, detail::tangent_plane_along).
//
// The model, derived by hand: a profile extruded along z from 0 to 1, written as STL (so the
// facets of its arc make one curved surface under the feature-angle segmentation). The profile,
// counter-clockwise: (0,0), (4,0), (4,1), (2,1), then the arc of the circle of centre (1,1) and
// radius 1 from (2,1) (angle 0) to angle 45 degrees in 16 facets, then (0, 1 + sin 45), back
// to (0,0). At (2,1) the edge from (4,1) arrives along -x and the arc leaves along +y: a right
// turn, so the straight curve x = 2, y = 1 is concave (270 degrees), between the plane y = 1
// and the cylinder, and Type 3 (every other curve is convex). The cylinder's outward normal
// there is +x (the solid is inside the circle), the same all along the line: its tangent
// plane is x = 2, and its extension runs from the line away from the arc, along -y. On the
// facets (no CAD), the surface's normal at the line is that of its first facet strip, from
// angle 0 to 45/16 degrees: (cos h, sin h, 0) with h = 45/32 degrees, half a facet's angle;
// the plane holds the line and that strip, x = 2 + tan(h) (1 - y). Below the line it meets
// the solid in the quadrilateral y in [0, 1], z in [0, 1], of area 1 / cos h; beyond the
// strip it leaves the solid (the profile is convex there), so that is the whole extension.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "classify/classify.hpp"
#include "classify/cycles.hpp"
#include "classify/report.hpp"
#include "cuts_test_util.hpp"
#include "model/read_model.hpp"

using namespace funsheet;

namespace {

std::string write_arc_profile() {
  std::vector<std::array<double, 2>> p{{0, 0}, {4, 0}, {4, 1}, {2, 1}};
  for (int k = 1; k <= 16; ++k) {
    const double t = M_PI / 4 * k / 16;
    p.push_back({1 + std::cos(t), 1 + std::sin(t)});
  }
  p.push_back({0, 1 + std::sin(M_PI / 4)});
  const std::string path = testing::TempDir() + "/arc_profile.stl";
  std::ofstream f(path);
  f.precision(17);
  f << "solid arc\n";
  auto tri = [&](Vec3 a, Vec3 b, Vec3 c) {
    const Vec3 n = normalized(cross(b - a, c - a));
    f << "facet normal " << n.x << " " << n.y << " " << n.z << "\nouter loop\n";
    for (const Vec3& v : {a, b, c}) f << "vertex " << v.x << " " << v.y << " " << v.z << "\n";
    f << "endloop\nendfacet\n";
  };
  // Top and bottom: fans from (1, 0.9), which sees every corner of the profile.
  const Vec3 c0{1, 0.9, 0}, c1{1, 0.9, 1};
  const size_t n = p.size();
  for (size_t i = 0; i < n; ++i) {
    const auto &a = p[i], &b = p[(i + 1) % n];
    tri(c1, {a[0], a[1], 1}, {b[0], b[1], 1});
    tri(c0, {b[0], b[1], 0}, {a[0], a[1], 0});
    tri({a[0], a[1], 0}, {b[0], b[1], 0}, {b[0], b[1], 1});
    tri({a[0], a[1], 0}, {b[0], b[1], 1}, {a[0], a[1], 1});
  }
  f << "endsolid arc\n";
  return path;
}

}  // namespace

TEST(CutsTangent, CurvedWallAtAStraightConcaveEdgeContinuesAlongItsTangentPlane) {
  const BRep b = read_model(write_arc_profile());
  int curved = -1;
  for (size_t s = 0; s < b.surfaces.size(); ++s)
    if (!b.surfaces[s].planar) {
      ASSERT_EQ(curved, -1) << "one curved surface expected";
      curved = static_cast<int>(s);
    }
  ASSERT_GE(curved, 0);
  classify::ClassifyOptions co;
  co.rules = classify::Rules::derived;
  const classify::Classification c = classify::classify(b, co);
  const classify::Decomposition& d = c.decomposition;
  const classify::Cut* ext = nullptr;
  for (const classify::Cut& k : d.cuts)
    if (k.kind == "extension" && k.surface == curved) ext = &k;
  ASSERT_NE(ext, nullptr) << (d.problems.empty() ? std::string("no extension") : d.problems.front());
  EXPECT_TRUE(ext->problem.empty()) << ext->problem;
  EXPECT_EQ(c.types[ext->curve], 3);
  EXPECT_TRUE(ext->polygon_normals.empty());  // planar
  const double h = M_PI / 4 / 32;
  const double eps = 1e-5;  // the STL's points are read in single precision
  EXPECT_NEAR(norm(ext->normal - Vec3{std::cos(h), std::sin(h), 0}), 0, eps);
  ASSERT_EQ(ext->polygons.size(), 1u);
  EXPECT_NEAR(test::polygon_area(ext->polygons.front()), 1 / std::cos(h), eps);
  for (const Vec3& q : ext->polygons.front()) {
    EXPECT_NEAR(q.x, 2 + std::tan(h) * (1 - q.y), eps);
    EXPECT_GE(q.y, -eps);
    EXPECT_LE(q.y, 1 + eps);
  }
}

// The nightmare polycubes' tray with a step as STL (../shared/external/models/
// nightmare_of_polycubes/cuboid_tray_with_step.stl; its sloped top merged into one curved
// surface 2 by the feature angle). Derived by hand, under the derived table: the step's concave
// curve [6,17] runs from (1, 0.9, 3) to (1, 0.9, 2) between surface 2 and the wall x = 1; surface
// 2's tangent plane along it is y = 0.9, whose section is kept on the side x < 1, along the
// curve's line x = 1. That line runs on past the curve's end z = 2: to z = 1 on the pocket's
// wall (the solid empty past it), then to z = 0 through the solid. The one edge of the section
// along the line covers all three; the extension is refused, near a point with z < 1 (it was
// accepted, and step 4 stopped on the level 2 sheet's border inside the solid).
TEST(CutsTangent, TangentPlaneRunningOnInsideOverPartOfAnEdgePastTheCurveIsRefused) {
  std::filesystem::path f = std::filesystem::path(FUNSHEET_SHARED_DIR) /
                            "external/models/nightmare_of_polycubes/cuboid_tray_with_step.stl";
  if (!std::filesystem::exists(f)) GTEST_SKIP() << f << " absent";
  const BRep b = read_model(f.string());
  classify::ClassifyOptions co;
  co.solver = classify::Solver::exact;
  co.rules = classify::Rules::derived;
  const classify::Decomposition d = classify::classify(b, co).decomposition;
  const std::string want = "extension of surface 2 at [6,17]: its tangent plane continues past the curve's end inside the solid, near (";
  const std::string* found = nullptr;
  for (const std::string& p : d.problems)
    if (p.rfind(want, 0) == 0) found = &p;
  ASSERT_NE(found, nullptr) << (d.problems.empty() ? std::string("no problem") : d.problems.front());
  double x = 0, y = 0, z = 0;
  ASSERT_EQ(std::sscanf(found->c_str() + want.size(), "%lf, %lf, %lf", &x, &y, &z), 3) << *found;
  EXPECT_NEAR(x, 1, 1e-6);
  EXPECT_NEAR(y, 0.9, 1e-6);
  EXPECT_GT(z, 0);
  EXPECT_LT(z, 1);
}
