// generate/outline: one PLC facet per planar surface of a triangulated model, so that the
// coarse tet mesh of a triangle soup is as coarse as that of its polygons.
#include <gtest/gtest.h>

#include <set>

#include "generate/outline.hpp"
#include "generate/plc.hpp"
#include "model/read_model.hpp"
#include "plc_fixtures.hpp"

using namespace funsheet;
using namespace funsheet::generate;

namespace {

/// The unit cube as an STL-like triangle soup: every face fanned around its centre (4
/// triangles), and the edge 0-1 split at its midpoint (point 14), as triangulations of CAD
/// models are. Points 0..7 corners, 8..13 face centres, 14 the midpoint.
BRep triangulated_cube() {
  std::vector<Vec3> p{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const std::vector<std::array<Index, 4>> quads{{0, 4, 7, 3}, {1, 2, 6, 5}, {0, 1, 5, 4},
                                                 {3, 7, 6, 2}, {0, 3, 2, 1}, {4, 5, 6, 7}};
  for (const auto& q : quads) {
    Vec3 c{0, 0, 0};
    for (Index v : q) c += p[v] / 4.0;
    p.push_back(c);
  }
  p.push_back({0.5, 0, 0});
  const Index mid = 14;
  std::vector<std::vector<Index>> tris;
  for (size_t f = 0; f < quads.size(); ++f) {
    const Index m = static_cast<Index>(8 + f);
    for (int i = 0; i < 4; ++i) {
      Index a = quads[f][i], b = quads[f][(i + 1) % 4];
      if ((a == 0 && b == 1) || (a == 1 && b == 0)) {
        tris.push_back({a, mid, m});
        tris.push_back({mid, b, m});
      } else {
        tris.push_back({a, b, m});
      }
    }
  }
  return build_brep(std::move(p), std::move(tris), "triangulated-cube", {}, /*triangle_mesh=*/true);
}

}  // namespace

// Six surfaces, each bounded by one loop: six quads of corner points only (the face
// centres are inside, the midpoint lies inside the straight curve 0-1).
TEST(Outline, TriangulatedCubeGivesSixQuads) {
  BRep m = triangulated_cube();
  ASSERT_EQ(m.surfaces.size(), 6u);
  std::vector<SurfaceFacet> f = surface_facets(m);
  ASSERT_EQ(f.size(), 6u);
  std::set<int> surfaces;
  for (const SurfaceFacet& s : f) {
    surfaces.insert(s.surface);
    EXPECT_EQ(s.loop.size(), 4u);
    for (Index v : s.loop) EXPECT_LT(v, 8) << "surface " << s.surface << " keeps a non-corner point";
  }
  EXPECT_EQ(surfaces.size(), 6u);
}

// The PLC of the triangle soup is the PLC of the cube's six quads: 12 triangles, each
// surface of area 1, only the 8 corners; TetGen then sees the same input as for cube.off.
TEST(Outline, PlcOfATriangleSoupIsAsCoarseAsItsPolygons) {
  Plc soup = build_plc(triangulated_cube(), {});
  Plc quads = build_plc(funsheet::testing::box_brep(), {});
  EXPECT_EQ(soup.triangles.size(), 12u);
  EXPECT_EQ(soup.points.size(), 8u);
  EXPECT_EQ(soup.triangles.size(), quads.triangles.size());
  for (const auto& [marker, area] : funsheet::testing::area_per_marker(soup)) EXPECT_NEAR(area, 1.0, 1e-12) << marker;
  EXPECT_TRUE(validate_plc(soup).empty());
}

// A surface whose polygons leave a hole keeps its own polygons (one PLC facet with a hole
// is not made): the x = 0 face of a box with a square tunnel along x is an annulus.
TEST(Outline, SurfaceWithAHoleKeepsItsPolygons) {
  // Box [0,3]^2 x [0,1] ... tunnel [1,2]^2 along z: the top and bottom faces are annuli,
  // each given as 4 quads.
  std::vector<Vec3> p;
  auto add = [&](double x, double y, double z) {
    p.push_back({x, y, z});
    return static_cast<Index>(p.size() - 1);
  };
  Index o[2][4], i[2][4];
  for (int z = 0; z < 2; ++z) {
    o[z][0] = add(0, 0, z), o[z][1] = add(3, 0, z), o[z][2] = add(3, 3, z), o[z][3] = add(0, 3, z);
    i[z][0] = add(1, 1, z), i[z][1] = add(2, 1, z), i[z][2] = add(2, 2, z), i[z][3] = add(1, 2, z);
  }
  std::vector<std::vector<Index>> polys;
  for (int k = 0; k < 4; ++k) {
    int n = (k + 1) % 4;
    polys.push_back({o[1][k], o[1][n], i[1][n], i[1][k]});  // top annulus piece (outward +z)
    polys.push_back({o[0][n], o[0][k], i[0][k], i[0][n]});  // bottom annulus piece (-z)
    polys.push_back({o[0][k], o[0][n], o[1][n], o[1][k]});  // outer wall
    polys.push_back({i[0][n], i[0][k], i[1][k], i[1][n]});  // tunnel wall
  }
  BRep m = build_brep(std::move(p), std::move(polys), "tunnel-box");
  std::vector<SurfaceFacet> f = surface_facets(m);
  size_t quads_of_annuli = 0;
  for (const SurfaceFacet& s : f)
    if (std::abs(m.surfaces[s.surface].normal.z) > 0.5) {
      ++quads_of_annuli;
      EXPECT_EQ(s.loop.size(), 4u);
    }
  EXPECT_EQ(quads_of_annuli, 8u);  // 2 annuli x 4 quads, not merged
  EXPECT_TRUE(validate_plc(build_plc(m, {})).empty());
}
