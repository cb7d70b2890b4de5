// CAD parts (model/cad.hpp): the corpus' parts written with Gmsh's OpenCASCADE .geo
// (corpus/cad/*.geo, exported to .step), read back with the CAD's topology; bad CAD input
// refused in one line; closest points on the exact surfaces; TetGen unharmed by Gmsh.
// The counts are derived by hand in the comments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "generate/plc.hpp"
#include "model/brep.hpp"
#include "model/cad.hpp"
#include "model/exact_planar.hpp"
#include "model/read_model.hpp"
#include "ops/projection.hpp"
#include "ops/tetgen.hpp"

namespace fs = std::filesystem;
using namespace funsheet;

namespace {

std::string cad(const std::string& name) { return std::string(FUNSHEET_SOURCE_DIR) + "/corpus/cad/" + name; }

struct Counts {
  size_t surfaces, curves, vertices, closed_curves;
  int genus;
};

Counts counts(const BRep& b) {
  size_t closed = 0;
  for (const auto& c : b.curves) closed += c.vertices[0] < 0;
  return {b.surfaces.size(), b.curves.size(), b.vertices.size(), closed, b.genus};
}

std::string error_of(const std::string& path) {
  try {
    read_model(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ModelCad, CorpusPartsHaveTheirCadTopology) {
  // cylinder: side, top, bottom; the two circles are closed curves (their seam vertices
  // have two faces only, so they are no vertices).
  {
    BRep b = read_model(cad("cylinder.step"));
    Counts c = counts(b);
    EXPECT_EQ(c.surfaces, 3u);
    EXPECT_EQ(c.curves, 2u);
    EXPECT_EQ(c.closed_curves, 2u);
    EXPECT_EQ(c.vertices, 0u);
    EXPECT_EQ(c.genus, 0);
    ASSERT_TRUE(b.cad);
    std::multiset<std::string> kinds;
    for (size_t s = 0; s < b.surfaces.size(); ++s)
      for (const std::string& k : b.cad->surface_kinds(static_cast<int>(s))) kinds.insert(k);
    EXPECT_EQ(kinds, (std::multiset<std::string>{"Cylinder", "Plane", "Plane"}));
    for (const auto& k : b.curves) EXPECT_NEAR(k.dihedral_deg, 90, 1.0);  // the rims are convex, 90 degrees
  }
  // plate with a through hole: 6 box faces and the hole's cylinder; 12 box edges and the
  // hole's two circles; the box's 8 corners; genus 1.
  {
    Counts c = counts(read_model(cad("plate_hole.step")));
    EXPECT_EQ(c.surfaces, 7u);
    EXPECT_EQ(c.curves, 14u);
    EXPECT_EQ(c.closed_curves, 2u);
    EXPECT_EQ(c.vertices, 8u);
    EXPECT_EQ(c.genus, 1);
  }
  // blind hole: 6 box faces, the hole's side and floor; 12 + 2 circles; 8 corners.
  {
    BRep b = read_model(cad("blind_hole.step"));
    Counts c = counts(b);
    EXPECT_EQ(c.surfaces, 8u);
    EXPECT_EQ(c.curves, 14u);
    EXPECT_EQ(c.closed_curves, 2u);
    EXPECT_EQ(c.vertices, 8u);
    EXPECT_EQ(c.genus, 0);
    // At the rim the material is below the top and outside the hole: a quarter space,
    // convex; at the floor's circle it is all but the cavity's quarter space: concave.
    int concave = 0;
    for (const auto& k : b.curves) concave += !k.convex;
    EXPECT_EQ(concave, 1);
  }
  // L bracket with a hole: the L prism's 8 faces and the hole; its 18 edges and 2 circles;
  // its 12 corners; genus 1.
  {
    Counts c = counts(read_model(cad("l_bracket.step")));
    EXPECT_EQ(c.surfaces, 9u);
    EXPECT_EQ(c.curves, 20u);
    EXPECT_EQ(c.vertices, 12u);
    EXPECT_EQ(c.genus, 1);
  }
  // box with one rounded edge (between y = 2 and z = 0): the fillet meets both faces
  // tangentially, so the three are one surface M (cad.hpp's rule): with x = 0, x = 3, y = 0,
  // z = 1, 5 surfaces; 9 curves: M with each of the other four, and x0-y0, x0-z1, x3-y0,
  // x3-z1, y0-z1; the 6 corners away from the fillet (its ends meet two surfaces only).
  {
    Counts c = counts(read_model(cad("filleted_box.step")));
    EXPECT_EQ(c.surfaces, 5u);
    EXPECT_EQ(c.curves, 9u);
    EXPECT_EQ(c.vertices, 6u);
    EXPECT_EQ(c.genus, 0);
  }
}

TEST(ModelCad, AxialPlanesAreImprintedOnTheFacets) {
  // A part with circles is meshed with its axial planes imprinted on its faces: each plane
  // (two per axis) meets the faceted boundary along facet edges only, so no facet has corners
  // strictly on both sides of it (exactly, on the model made exactly planar, as the cuts and
  // the PLC compute), and the points of its lines lie on it exactly. Without the imprint the
  // hole's wall triangles straddle it (the zigzag of docs/models.md, "CAD parts").
  for (const char* name : {"cylinder", "plate_hole", "l_bracket", "off_centre_hole"}) {
    SCOPED_TRACE(name);
    BRep b = read_model(cad(std::string(name) + ".step"));
    EXPECT_EQ(b.imprint_problem, "");
    ASSERT_EQ(b.axial_planes.size(), 2u);  // one axis
    const ExactPlanarModel exact = exact_planar(b);
    using K = ExactPlanarModel::K;
    for (const BRep::AxialPlane& a : b.axial_planes) {
      const K::Plane_3 plane(K::Point_3(a.through[0].x, a.through[0].y, a.through[0].z),
                             K::Point_3(a.through[1].x, a.through[1].y, a.through[1].z),
                             K::Point_3(a.through[2].x, a.through[2].y, a.through[2].z));
      EXPECT_GT(a.points.size(), 4u);
      for (Index p : a.points) EXPECT_TRUE(plane.has_on(exact.points[p])) << p;
      std::size_t straddling = 0, along = 0;
      for (const auto& poly : b.polygons) {
        std::set<CGAL::Oriented_side> sides;
        for (Index v : poly) sides.insert(plane.oriented_side(exact.points[v]));
        straddling += sides.count(CGAL::ON_POSITIVE_SIDE) && sides.count(CGAL::ON_NEGATIVE_SIDE);
        along += std::count_if(poly.begin(), poly.end(), [&](Index v) { return plane.has_on(exact.points[v]); }) == 2;
      }
      EXPECT_EQ(straddling, 0u);
      EXPECT_GT(along, 0u);
    }
  }
  // No circle, no plane.
  BRep f = read_model(cad("filleted_box.step"));
  EXPECT_TRUE(f.axial_planes.empty());
  EXPECT_EQ(f.imprint_problem, "");
}

TEST(ModelCad, AnArcTurningOver190DegreesGetsOnePlaneThroughItsMiddle) {
  // The arch (corpus/cad/arch.geo): the tunnel's circle, centre (5, *, 0.69), radius 3.08, is
  // cut by the bottom face z = 0, so its rims on the faces y = 0 and y = 5 are arcs turning
  // 180 + 2 asin(0.69 / 3.08) = 205.9 degrees, both on one axis (along y). One plane goes
  // through the axis and the arcs' middle (the crown, x = 5): normal +-x, offset +-5.
  BRep b = read_model(cad("arch.step"));
  EXPECT_EQ(b.imprint_problem, "");
  ASSERT_EQ(b.axial_planes.size(), 1u);
  const BRep::AxialPlane& a = b.axial_planes[0];
  EXPECT_EQ(a.curves.size(), 2u);
  EXPECT_NEAR(a.arc_deg, 180 + 2 * std::asin(0.69 / 3.08) * 180 / M_PI, 0.01);
  EXPECT_NEAR(std::abs(a.normal.x), 1, 1e-9);
  EXPECT_NEAR(std::abs(dot(a.normal, a.through[0])), 5, 1e-6);
  EXPECT_GT(a.points.size(), 4u);  // imprinted: the crown's line on the wall, the faces' above it
  for (Index p : a.points) EXPECT_NEAR(b.points[p].x, 5, 1e-9) << p;
  // A semicircle (the half cylinder's rims under the boss, 180 degrees) gets none: only the
  // boss circle's two planes.
  BRep c = read_model(cad("boss_on_half_cylinder.step"));
  EXPECT_EQ(c.axial_planes.size(), 2u);
  for (const BRep::AxialPlane& q : c.axial_planes) EXPECT_EQ(q.arc_deg, 0);
}

TEST(ModelCad, AConcaveSemicircleGetsOnePlaneNormalToItAtItsMiddle) {
  // corpus/cad/half_boss_against_wall.geo: the boss's foot is the concave semicircle
  // x = -5 + 2.5 sin t, y = 2.5 cos t, z = 2.5 (t in [0, 180] degrees), its ends on the side
  // x = -5. Its chords turn 180 degrees less one chord's angle, half a chord's at each end
  // counted back: 180 up to rounding. The plane normal to it at its middle (x = -2.5, y = 0)
  // is y = 0. Its top rim (z = 4.5) is a convex semicircle and gets none.
  BRep b = read_model(cad("half_boss_against_wall.step"));
  EXPECT_EQ(b.imprint_problem, "");
  ASSERT_EQ(b.axial_planes.size(), 1u);
  const BRep::AxialPlane& a = b.axial_planes[0];
  EXPECT_EQ(a.curves.size(), 1u);
  EXPECT_NEAR(a.arc_deg, 180, 1e-6);
  EXPECT_NEAR(std::abs(a.normal.y), 1, 1e-9);
  EXPECT_NEAR(dot(a.normal, a.through[0]), 0, 1e-9);
  EXPECT_GT(a.points.size(), 4u);
  for (Index p : a.points) EXPECT_NEAR(b.points[p].y, 0, 1e-9) << p;
  // gmds' B45, the half-elliptic boss as a tet mesh (x = -5 + 5 sin t, y = 2.5 cos t): its
  // foot's facets are symmetric in y, so the chord where half the turning is reached is the
  // one across y = 0, from (-0.033, 0.286) to (-0.033, -0.286): the plane y = 0 again.
  const std::filesystem::path f = std::filesystem::path(FUNSHEET_SHARED_DIR) / "external/models/gmds_mambo_tets/B45.vtk";
  if (!std::filesystem::exists(f)) GTEST_SKIP() << f << " absent";
  const std::vector<BRep::AxialPlane> e = find_axial_planes(read_model(f.string()));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NEAR(e[0].arc_deg, 180, 0.5);  // the tangent turns from +x to -x (chords: estimated)
  EXPECT_NEAR(std::abs(e[0].normal.y), 1, 1e-12);
  EXPECT_NEAR(dot(e[0].normal, e[0].through[0]), 0, 1e-12);
}

TEST(ModelCad, EightCircleSectorsImprintFourPlanesThroughEachCirclesAxis) {
  // corpus/cad/plate_hole.geo: one hole through the plate. With circle_sectors 8 its axis holds
  // four planes, 45 degrees apart (the two of 4 sectors and their bisectors), each imprinted on
  // the faces: the input points on it lie on it. The slot's stadium (corpus/cad/slot.geo) is
  // not a circle and keeps its three (ASlotGetsAPlaneAlongItAndOneAcrossEachRoundEnd).
  ModelOptions eight;
  eight.circle_sectors = 8;
  const BRep four = read_model(cad("plate_hole.step"));
  const BRep b = read_model(cad("plate_hole.step"), eight);
  EXPECT_EQ(b.imprint_problem, "");
  ASSERT_EQ(four.axial_planes.size(), 2u);
  ASSERT_EQ(b.axial_planes.size(), 4u);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_NEAR(std::abs(dot(b.axial_planes[i].normal, four.axial_planes[i].normal)), 1, 1e-12);
  for (std::size_t i = 0; i < 4; ++i) {
    const BRep::AxialPlane& a = b.axial_planes[i];
    for (std::size_t j = i + 1; j < 4; ++j) {
      const double c = std::abs(dot(a.normal, b.axial_planes[j].normal));
      EXPECT_TRUE(std::abs(c - std::sqrt(0.5)) < 1e-9 || c < 1e-9) << i << " " << j << ": " << c;
    }
    EXPECT_NEAR(norm(a.through[0] - b.axial_planes[0].through[0]), 0, 1e-12);  // all through one centre
    EXPECT_GT(a.points.size(), 4u);
    for (Index p : a.points) EXPECT_NEAR(dot(a.normal, b.points[p] - a.through[0]), 0, 1e-9) << i << " " << p;
  }
  EXPECT_EQ(read_model(cad("slot.step"), eight).axial_planes.size(), 3u);
  eight.circle_sectors = 6;
  try {
    read_model(cad("plate_hole.step"), eight);
    ADD_FAILURE() << "6 circle sectors accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("plate_hole.step"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("circle sectors must be 4 or 8"), std::string::npos) << e.what();
  }
}

TEST(ModelCad, EightSectorCurvesGiveFourPlanesAtTheirCircleOnly) {
  // ModelOptions::eight_sector_curves (generate --circle-sectors auto's second run): with 4
  // sectors, the axis of a listed circle holds four planes, imprinted as with 8; a listed curve
  // that is no circle (a straight edge of the plate) adds none.
  const BRep four = read_model(cad("plate_hole.step"));
  ASSERT_EQ(four.axial_planes.size(), 2u);
  const std::vector<int> circles = four.axial_planes[0].curves;
  ASSERT_FALSE(circles.empty());
  int straight = -1;
  for (std::size_t c = 0; c < four.curves.size() && straight < 0; ++c)
    if (std::find(circles.begin(), circles.end(), static_cast<int>(c)) == circles.end() && four.curves[c].vertices[0] >= 0)
      straight = static_cast<int>(c);
  ASSERT_GE(straight, 0);
  ModelOptions listed;
  listed.eight_sector_curves = {circles.front()};
  const BRep b = read_model(cad("plate_hole.step"), listed);
  EXPECT_EQ(b.circle_sectors, 4);
  EXPECT_EQ(b.imprint_problem, "");
  ASSERT_EQ(b.axial_planes.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {  // 45 or 90 degrees apart, every imprinted point on its plane
    const BRep::AxialPlane& a = b.axial_planes[i];
    for (std::size_t j = i + 1; j < 4; ++j) {
      const double c = std::abs(dot(a.normal, b.axial_planes[j].normal));
      EXPECT_TRUE(std::abs(c - std::sqrt(0.5)) < 1e-9 || c < 1e-9) << i << " " << j << ": " << c;
    }
    EXPECT_GT(a.points.size(), 4u);
    for (Index p : a.points) EXPECT_NEAR(dot(a.normal, b.points[p] - a.through[0]), 0, 1e-9);
  }
  listed.eight_sector_curves = {straight};
  EXPECT_EQ(read_model(cad("plate_hole.step"), listed).axial_planes.size(), 2u);
}

TEST(ModelCad, ASlotGetsAPlaneAlongItAndOneAcrossEachRoundEnd) {
  // corpus/cad/slot.geo: a pocket x 2..4, y 1..2 with ends of radius 0.5 round (2.5, 1.5) and
  // (3.5, 1.5), its straight part 1 long (twice the radius). The rims are stadiums: the plane
  // y = 1.5 along the slot, and x = 2.5 and x = 3.5 through the ends' centres (not one plane
  // x = 3 through the centroid), each holding both rims, imprinted.
  const BRep b = read_model(cad("slot.step"));
  EXPECT_EQ(b.imprint_problem, "");
  ASSERT_EQ(b.axial_planes.size(), 3u);
  std::vector<double> across;
  int along = 0;
  for (const BRep::AxialPlane& a : b.axial_planes) {
    EXPECT_EQ(a.curves.size(), 2u);
    EXPECT_GT(a.points.size(), 4u);
    for (Index p : a.points) EXPECT_NEAR(dot(a.normal, b.points[p] - a.through[0]), 0, 1e-9);
    if (std::abs(std::abs(a.normal.y) - 1) < 1e-9) {
      ++along;
      EXPECT_NEAR(a.through[0].y, 1.5, 1e-9);
    } else {
      EXPECT_NEAR(std::abs(a.normal.x), 1, 1e-9);
      across.push_back(a.through[0].x);
    }
  }
  EXPECT_EQ(along, 1);
  std::sort(across.begin(), across.end());
  ASSERT_EQ(across.size(), 2u);
  EXPECT_NEAR(across[0], 2.5, 1e-9);
  EXPECT_NEAR(across[1], 3.5, 1e-9);
  // A rounded rectangle is no stadium: its two planes through the centroid stay.
  EXPECT_EQ(read_model(cad("rounded_pocket.step")).axial_planes.size(), 2u);
}

TEST(ModelCad, ARoundedBoxsPlanesAreParallelToItsSides) {
  // corpus/cad/rounded_box.geo: sides and fillets one surface, so no planar surface is normal
  // to the rims' plane; the rims' longest straight run (a long side, along x) gives the planes
  // x = 2 and y = 1.5 through the centroid, each holding both rims, imprinted.
  const BRep b = read_model(cad("rounded_box.step"));
  EXPECT_EQ(b.surfaces.size(), 3u);
  EXPECT_EQ(b.curves.size(), 2u);
  EXPECT_EQ(b.imprint_problem, "");
  ASSERT_EQ(b.axial_planes.size(), 2u);
  EXPECT_NEAR(std::abs(b.axial_planes[0].normal.x), 1, 1e-9);
  EXPECT_NEAR(b.axial_planes[0].through[0].x, 2, 1e-9);
  EXPECT_NEAR(std::abs(b.axial_planes[1].normal.y), 1, 1e-9);
  EXPECT_NEAR(b.axial_planes[1].through[0].y, 1.5, 1e-9);
  for (const BRep::AxialPlane& a : b.axial_planes) {
    EXPECT_EQ(a.curves.size(), 2u);
    EXPECT_GT(a.points.size(), 4u);
    for (Index p : a.points) EXPECT_NEAR(dot(a.normal, b.points[p] - a.through[0]), 0, 1e-9);
  }
}

TEST(ModelCad, FacesJoinedTangentiallyButCreasedBetweenThemStaySurfacesOfTheirOwn) {
  // corpus/cad/top_filleted_box.geo: the sides join the top through the fillets, tangent, but
  // meet one another at sharp vertical edges: 10 surfaces, 20 curves, 12 vertices, derived
  // there (before: 2 surfaces, the sides, fillets and top one surface with 4 creases inside,
  // and 1 curve; generate then ran 6.5 minutes to 1,731 inverted refined hexes). The 8 curves
  // at 180 degrees are the tangent lines, the 4 at about 125 the fillets' mitres, the 8 at 90
  // the box's edges below the fillets.
  const BRep b = read_model(cad("top_filleted_box.step"));
  EXPECT_EQ(b.surfaces.size(), 10u);
  EXPECT_EQ(b.curves.size(), 20u);
  EXPECT_EQ(b.vertices.size(), 12u);
  int tangent = 0, mitre = 0, right = 0;
  for (const BRep::Curve& c : b.curves) {
    if (std::abs(c.dihedral_deg - 180) < 1) ++tangent;
    else if (std::abs(c.dihedral_deg - 90) < 1e-6) ++right;
    else if (c.dihedral_deg > 120 && c.dihedral_deg < 130) ++mitre;
  }
  EXPECT_EQ(tangent, 8);
  EXPECT_EQ(right, 8);
  EXPECT_EQ(mitre, 4);
  // The filleted box (one fillet, its two faces not creased between them) keeps its fillet
  // and faces one surface: 5 surfaces.
  EXPECT_EQ(read_model(cad("filleted_box.step")).surfaces.size(), 5u);
}

TEST(ModelCad, ARoundedCubeIsOneSurfaceAndProjectsOntoIt) {
  // corpus/cad/rounded_cube.geo: every face tangent to its neighbours, one surface. Points
  // round a corner (where the corner patch has edges without a curve, on which Gmsh's closest
  // point threw "curve is null", so that generate refused the part in every link) project onto
  // the rounded box: distance to it, from its signed distance function, below 1e-6.
  const BRep b = read_model(cad("rounded_cube.step"));
  ASSERT_EQ(b.surfaces.size(), 1u);
  EXPECT_TRUE(b.curves.empty());
  EXPECT_TRUE(b.vertices.empty());
  ASSERT_TRUE(b.cad);
  const auto rounded_box_distance = [](const Vec3& x) {  // |sdf| of [0,4]x[0,3]x[0,2], r 0.5
    const double q[3] = {std::abs(x.x - 2) - 1.5, std::abs(x.y - 1.5) - 1, std::abs(x.z - 1) - 0.5};
    const double out = std::sqrt(std::pow(std::max(q[0], 0.0), 2) + std::pow(std::max(q[1], 0.0), 2) +
                                 std::pow(std::max(q[2], 0.0), 2));
    return std::abs(out + std::min(std::max({q[0], q[1], q[2]}), 0.0) - 0.5);
  };
  for (double a : {-0.3, 0.0, 0.1, 0.2, 0.4, 0.7})
    for (double c : {-0.2, 0.05, 0.3})
      for (const Vec3& p : {Vec3{a, c, 2.1}, Vec3{c, a, 1.9}, Vec3{a, 0.2, c}, Vec3{4 - a, 3 - c, 2 - a}}) {
        const Vec3 q = b.cad->closest_on_surface(0, p);
        EXPECT_LT(rounded_box_distance(q), 1e-6) << p.x << " " << p.y << " " << p.z;
      }
}

TEST(ModelCad, BadCadInputIsOneLineNamingTheFile) {
  const fs::path dir = fs::temp_directory_path() / ("funsheet_cad_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string garbage = (dir / "garbage.step").string(), truncated = (dir / "truncated.stp").string();
  std::ofstream(garbage) << "ISO-10303-21;\nHEADER;\nthis is not STEP\n";
  {
    std::ifstream in(cad("plate_hole.step"));
    std::string all((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(truncated) << all.substr(0, all.size() / 2);
  }
  const std::vector<std::pair<std::string, std::string>> cases = {
      {(dir / "missing.step").string(), "cannot open"},
      {garbage, "not a readable step file"},
      {truncated, "not a readable stp file"},
      {cad("two_boxes.step"), "2 volumes; one solid is required"},
      {cad("open_shell.step"), "no volume: 5 faces"},
      // found by scripts/fuzz (fuzz_step): Gmsh threw inside its OpenMP meshing loop, which
      // terminated the process; the probe in a child process turns it into this line
      {std::string(FUNSHEET_SOURCE_DIR) + "/src/model/fuzz/regressions-step/gmsh-exception-in-openmp.step",
       "Gmsh/OpenCASCADE crashed reading or meshing it"},
  };
  for (const auto& [path, why] : cases) {
    const std::string e = error_of(path);
    EXPECT_EQ(e.rfind(path + ": ", 0), 0u) << e;
    EXPECT_NE(e.find(why), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  fs::remove_all(dir);
}

TEST(ModelCad, ProjectionIsOntoTheExactSurfacesAndCurves) {
  // The cylinder x^2 + y^2 = 1, 0 <= z <= 2: a point's closest point on the side is at
  // distance exactly 1 from the axis, on the rim circles also at z = 0 or 2; the facets
  // (chords of the circle) alone would give points inside.
  BRep b = read_model(cad("cylinder.step"));
  Projector p = Projector::from_brep(b);
  int side = -1, top = -1;
  for (size_t s = 0; s < b.surfaces.size(); ++s) {
    if (b.cad->surface_kinds(static_cast<int>(s)).front() == "Cylinder") side = static_cast<int>(s);
    else if (b.surfaces[s].normal.z > 0.5) top = static_cast<int>(s);
  }
  ASSERT_GE(side, 0);
  ASSERT_GE(top, 0);
  for (double a : {0.1, 0.7, 1.9, 3.0, 4.4}) {
    const Vec3 q = p.project_to_surface(side, {0.93 * std::cos(a), 0.93 * std::sin(a), 1.3});
    EXPECT_NEAR(std::hypot(q.x, q.y), 1.0, 1e-9);
    EXPECT_NEAR(q.z, 1.3, 1e-9);
    const Vec3 r = p.project_to_curve(side, top, {0.5 * std::cos(a), 0.5 * std::sin(a), 2.4});
    EXPECT_NEAR(std::hypot(r.x, r.y), 1.0, 1e-9);
    EXPECT_NEAR(r.z, 2.0, 1e-9);
  }
}

TEST(ModelCad, ProjectionOntoAFaceStaysOutOfItsHole) {
  // The plate's top z = 1 has a hole of radius 0.7 about (2, 1.5): the plane's closest point to
  // a point above the hole is inside the hole, not on the face. The face's closest point is
  // then on the hole's rim (the facets' chords of the circle, within their sagitta), never
  // nearer the axis; a point above the face itself projects straight down.
  BRep b = read_model(cad("plate_hole.step"));
  Projector p = Projector::from_brep(b);
  int top = -1;
  for (size_t s = 0; s < b.surfaces.size(); ++s)
    if (b.surfaces[s].planar && b.surfaces[s].normal.z > 0.5) top = static_cast<int>(s);
  ASSERT_GE(top, 0);
  for (double a : {0.2, 1.3, 2.8, 4.0, 5.5})
    for (double rho : {0.0, 0.3, 0.6}) {
      const Vec3 q = p.project_to_surface(top, {2 + rho * std::cos(a), 1.5 + rho * std::sin(a), 1.2});
      EXPECT_NEAR(q.z, 1, 1e-9);
      const double d = std::hypot(q.x - 2, q.y - 1.5);
      EXPECT_GE(d, 0.7 * std::cos(M_PI / 16) - 1e-9) << "a " << a << " rho " << rho;
      EXPECT_LE(d, 0.7 + 1e-9);
    }
  const Vec3 q = p.project_to_surface(top, {0.5, 0.5, 1.2});
  EXPECT_NEAR(norm(q - Vec3{0.5, 0.5, 1}), 0, 1e-9);
}

TEST(ModelCad, TetgenRunsAfterACadPartWasRead) {
  // Gmsh carries its own TetGen; loaded beside Debian's libtet it must not take TetGen's
  // place (model/gmsh_api.hpp). A CAD part is read, then TetGen meshes its PLC.
  BRep b = read_model(cad("plate_hole.step"));
  generate::Plc plc = generate::build_plc(b, {});
  funsheet::Plc in;
  in.points = plc.points;
  for (const auto& t : plc.triangles) in.facets.push_back({t[0], t[1], t[2]});
  TetgenOptions o;
  o.switches = "Y";
  TetMesh tm = tetrahedralize_plc(in, o);
  EXPECT_GT(tm.tets.size(), 100u);
}
