// CAD parts with the features of the sheets of any shape (docs/classification.md): random
// boxes with a milled slot with round ends, random half cylinders with a boss on their curved
// top, and random blind holes over a vee bottom (the hole's wall continued down leaves
// through both planes), exported to STEP by gmsh and generated with the default
// classification chain (cad_parts.hpp). Each must give valid blocks (its corpus twin's count
// where the topology is fixed: corpus/cad/slot.geo 58, boss_on_half_cylinder.geo 38, derived
// there by hand), none inverted, fundamental by their labels and (the bosses) with respect to
// the STEP file. A
// slot's blocks are not associated with its wall everywhere: see
// assert_valid_fundamental_blocks.
#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "cad_parts.hpp"
#include "coverage.hpp"

using namespace funsheet;
using namespace funsheet::test;

namespace {

/// The feature families' default case count (each case exports a STEP file and runs the whole
/// pipeline at --refine 1, about 2 s); RC_PARAMS="max_success=N" raises it.
constexpr int kFeatureCases = 30;

/// A box with a slot from its top: sides x 4-7, y 2.5-4, z 1.5-3; the slot along x or y, its
/// width (twice its ends' radius) 20-40 % of the cross side (less where the side along it is
/// short), its length (ends included) 30-60 % of the side along it, its depth 25-75 % of the
/// height, 0.3 or more from the sides. `stadium_planes`: whether its straight part is its ends'
/// radius long or more (then a plane across each end's centre is planned, not one through the
/// centroid; model/brep_build.cpp).
std::string slot_geo(bool& stadium_planes) {
  const Vec3 size{draw(4000, 7000), draw(2500, 4000), draw(1500, 3000)};
  const int along = *rc::gen::resize(rc::kNominalSize, rc::gen::inRange(0, 2));
  const int across = 1 - along;
  // The width at most what leaves the straight part 0.2 within 60 % of the side along it.
  const double width = std::min(draw(200, 400) * size[across], 0.6 * size[along] - 0.2);
  const double length = std::max(draw(300, 600) * size[along], width + 0.2);
  const double depth = draw(250, 750) * size.z, r = width / 2;
  const double c_along = 0.3 + length / 2 + draw(0, 1000) * (size[along] - length - 0.6);
  const double c_across = 0.3 + r + draw(0, 1000) * (size[across] - width - 0.6);
  RC_TAG(std::string("slot along ") + "xy"[along]);
  RC_TAG(depth < 0.5 * size.z ? "depth: under half the height" : "depth: half the height or more");
  RC_TAG(length - width < 0.5 ? "straight part: under 0.5" : "straight part: 0.5 or more");
  RC_PRE(std::abs(length - width - r) > 1e-3 * r);  // not on the border of the two plans
  stadium_planes = length - width >= r;
  RC_TAG(stadium_planes ? "planes: along it and across each end" : "planes: through its centroid");
  // The straight part as a box, the ends as cylinders, fused, taken from the block.
  std::array<double, 3> lo{}, ext{}, e1{}, e2{};
  lo[along] = c_along - (length / 2 - r), lo[across] = c_across - r, lo[2] = size.z - depth;
  ext[along] = length - width, ext[across] = width, ext[2] = depth + 0.5;
  e1 = lo, e2 = lo;
  e1[across] = e2[across] = c_across;
  e2[along] = lo[along] + (length - width);
  std::ostringstream g;
  g << std::setprecision(17) << "SetFactory(\"OpenCASCADE\");\n"
    << "Box(1) = {0, 0, 0, " << size.x << ", " << size.y << ", " << size.z << "};\n"
    << "Box(2) = {" << lo[0] << ", " << lo[1] << ", " << lo[2] << ", " << ext[0] << ", " << ext[1] << ", " << ext[2]
    << "};\n"
    << "Cylinder(3) = {" << e1[0] << ", " << e1[1] << ", " << e1[2] << ", 0, 0, " << depth + 0.5 << ", " << r << "};\n"
    << "Cylinder(4) = {" << e2[0] << ", " << e2[1] << ", " << e2[2] << ", 0, 0, " << depth + 0.5 << ", " << r << "};\n"
    << "BooleanUnion(5) = {Volume{2}; Delete;}{Volume{3, 4}; Delete;};\n"
    << "BooleanDifference(6) = {Volume{1}; Delete;}{Volume{5}; Delete;};\n";
  return g.str();
}

/// The half z >= 0 of a cylinder along x (radius 1.5-3, length 4-8) with a boss on its curved
/// top: radius 15-40 % of the cylinder's, its axis vertical, off the top's crest by up to 30 %
/// of the radius, 0.5 or more from the ends, standing 0.5-1.5 above the crest.
std::string boss_geo() {
  const double R = draw(1500, 3000), L = draw(4000, 8000);
  const double rb = draw(150, 400) * R;
  const double off = draw(-300, 300) * R;
  const double x = 0.5 + rb + draw(0, 1000) * (L - 1 - 2 * rb);
  const double top = R + draw(500, 1500);
  RC_TAG(std::abs(off) < 0.1 * R ? "boss: on the crest" : "boss: off the crest");
  RC_TAG(rb < 0.25 * R ? "boss radius: under 25 %" : "boss radius: 25 % or more");
  std::ostringstream g;
  g << std::setprecision(17) << "SetFactory(\"OpenCASCADE\");\n"
    << "Cylinder(1) = {0, 0, 0, " << L << ", 0, 0, " << R << "};\n"
    << "Box(2) = {-1, " << -R - 1 << ", " << -R - 1 << ", " << L + 2 << ", " << 2 * R + 2 << ", " << R + 1 << "};\n"
    << "BooleanDifference(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};\n"
    << "Cylinder(4) = {" << x << ", " << off << ", " << 0.5 * R << ", 0, 0, " << top - 0.5 * R << ", " << rb << "};\n"
    << "BooleanUnion(5) = {Volume{3}; Delete;}{Volume{4}; Delete;};\n";
  return g.str();
}

/// A box (sides x, y 2.5-4, height 1.5-2.5) with a blind hole (radius 12-25 % of the shorter
/// side, 0.3 or more from the sides; its floor at 40-70 % of the height) over a vee bottom: two
/// planes meeting along a line along y under the hole's wall continued down (within 80 % of
/// its radius of the axis, 0.1 or more off it: the plane planned through the axis is then not
/// on it), up 10-30 % of the floor's height at the sides, and steeper than 6 degrees each (a
/// crease under 5 degrees is a tangent join, one surface: CadOptions::tangent_angle_deg; drawn
/// at 5.0 degrees by seed 4903705537372608716); the wall's tube leaves through both
/// (ruled_extension.cpp). 9 surfaces, 17 curves, 10 vertices. Not drawn: a curved bottom, whose
/// tube had one triangle outside the model in the PLC at about 1 case in 150 (two exits 3e-7
/// apart), and a groove under part of the tube, whose PLC can have triangles flat in doubles
/// that TetGen crashes on; their corpus twins (corpus/cad/blind_hole_curved_bottom.geo,
/// blind_hole_over_groove.geo) are tested on their own (docs/models.md).
std::string hole_over_vee_geo() {
  const Vec3 size{draw(2500, 4000), draw(2500, 4000), draw(1500, 2500)};
  const double r = draw(120, 250) * std::min(size.x, size.y);
  const double cx = 0.3 + r + draw(0, 1000) * (size.x - 2 * r - 0.6);
  const double cy = 0.3 + r + draw(0, 1000) * (size.y - 2 * r - 0.6);
  const double floor = draw(400, 700) * size.z;
  const double off = (0.1 + draw(0, 1000) * (0.8 * r - 0.1)) * (draw(0, 1000) < 0.5 ? -1 : 1);
  const double ridge = cx + off;
  const double up = std::max(draw(100, 300) * floor, std::tan(6 * M_PI / 180) * std::max(ridge, size.x - ridge));
  RC_TAG(off < 0 ? "ridge: before the axis" : "ridge: after the axis");
  std::ostringstream g;
  g << std::setprecision(17) << "SetFactory(\"OpenCASCADE\");\n"
    << "Point(1) = {0, 0, " << up << "}; Point(2) = {" << ridge << ", 0, 0}; Point(3) = {" << size.x << ", 0, " << up
    << "};\n"
    << "Point(4) = {" << size.x << ", 0, " << size.z << "}; Point(5) = {0, 0, " << size.z << "};\n"
    << "Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 5}; Line(5) = {5, 1};\n"
    << "Curve Loop(1) = {1, 2, 3, 4, 5};\nPlane Surface(1) = {1};\n"
    << "Extrude {0, " << size.y << ", 0} { Surface{1}; }\n"
    << "Cylinder(10) = {" << cx << ", " << cy << ", " << floor << ", 0, 0, " << size.z - floor + 1 << ", " << r << "};\n"
    << "BooleanDifference(11) = {Volume{1}; Delete;}{Volume{10}; Delete;};\n";
  return g.str();
}

/// A box (x 2.5-5, y 2-4, z 1-3) with its four vertical edges rounded (radius 10-35 % of the
/// shorter side): its sides and fillets one surface, its rims rounded rectangles
/// (corpus/cad/rounded_box.geo).
std::string rounded_box_geo() {
  const Vec3 size{draw(2500, 5000), draw(2000, 4000), draw(1000, 3000)};
  const double r = draw(100, 350) * std::min(size.x, size.y);
  RC_TAG(size.x >= size.y ? "longer along x" : "longer along y");
  RC_TAG(r < 0.2 * std::min(size.x, size.y) ? "radius: under 20 % of the shorter side" : "radius: 20 % or more");
  std::ostringstream g;
  g << std::setprecision(17) << "SetFactory(\"OpenCASCADE\");\n"
    << "Box(1) = {0, 0, 0, " << size.x << ", " << size.y << ", " << size.z << "};\n"
    << "e() = Curve In BoundingBox{-0.1, -0.1, -0.1, " << size.x + 0.1 << ", " << size.y + 0.1 << ", " << size.z + 0.1
    << "};\nv() = {};\nFor i In {0:#e()-1}\n  bb() = BoundingBox Curve{e(i)};\n"
    << "  If (Fabs(bb(0) - bb(3)) < 1e-6 && Fabs(bb(1) - bb(4)) < 1e-6)\n    v() += e(i);\n  EndIf\nEndFor\n"
    << "r() = Fillet{1}{v()}{" << r << "};\n";
  return g.str();
}

}  // namespace

TEST(GenerateCadFamilies, RandomBoxesWithASlotWithRoundEndsGiveValidFundamentalBlocks) {
  // 6 box sides, the slot's wall (one face: flat sides and round ends, tangent) and floor
  // (8 surfaces), 12 box edges and the 2 rims (14 curves), 8 corners, genus 0. With a plane
  // along the slot and one across each round end: corpus/cad/slot.geo's 80 blocks, derived
  // there; with the two planes through the centroid of a short slot's rims: the blind hole's 58.
  // (Seed 9899789975913773194 drew a slot 3.9 long in a box 6.9 long, 0.31 from a side, whose
  // blocks at a round end folded with the centroid's planes: -0.57 after the block smoothing.)
  CaseFolders folders("funsheet_slots");
  test::check_covered(
      [&] {
        const fs::path dir = folders.next();
        bool stadium_planes = false;
        const std::string geo = slot_geo(stadium_planes);
        const BRep model = export_and_read(dir, geo, 8, 14, 0, 8, stadium_planes ? 3 : 2);
        assert_valid_fundamental_blocks(model, stadium_planes ? 80 : 58, false);
        fs::remove_all(dir);
      },
      {.default_cases = kFeatureCases});
}

TEST(GenerateCadFamilies, RandomHalfCylindersWithABossGiveValidFundamentalBlocks) {
  // The curved top, the bottom, the two ends, the boss's wall and top (6 surfaces), the 4
  // straight and 2 half-circle edges of the half cylinder, the boss's base and top rims (8
  // curves), 4 corners, genus 0: the corpus boss's 38 blocks.
  CaseFolders folders("funsheet_bosses");
  test::check_covered(
      [&] {
        const fs::path dir = folders.next();
        const BRep model = export_and_read(dir, boss_geo(), 6, 8, 0, 4);
        assert_valid_fundamental_blocks(model, 38);
        fs::remove_all(dir);
      },
      {.default_cases = kFeatureCases});
}

TEST(GenerateCadFamilies, RandomRoundedBoxesGiveTheCylindersBlocksAlongTheirSides) {
  // Top, bottom, and the sides with their fillets (3 surfaces), the two rims (2 curves), no
  // vertex, genus 0: the cylinder's 10 blocks, fundamental on the STEP file, with the two
  // planes through the centroid parallel to the box's sides (normal to the rims' longest
  // straight run; corpus/cad/rounded_box.geo).
  CaseFolders folders("funsheet_rounded_boxes");
  test::check_covered(
      [&] {
        const fs::path dir = folders.next();
        const BRep model = export_and_read(dir, rounded_box_geo(), 3, 2, 0, 0);
        for (const BRep::AxialPlane& a : model.axial_planes)
          RC_ASSERT(std::abs(std::abs(a.normal.x) - 1) < 1e-9 || std::abs(std::abs(a.normal.y) - 1) < 1e-9);
        assert_valid_fundamental_blocks(model, 10);
        fs::remove_all(dir);
      },
      {.default_cases = kFeatureCases});
}

TEST(GenerateCadFamilies, RandomBlindHolesOverAVeeBottomGiveValidFundamentalBlocks) {
  // The blind hole's curves, types and sheets, with the vee's ridge's (any count of blocks).
  // The blocks are fundamental by their labels; on the CAD, the block smoothing can slide a
  // corner of a bottom block face past the ridge, onto the other plane's side (Def. 8 then
  // finds the face on no surface; its refined mesh is fundamental on the CAD; docs/models.md).
  CaseFolders folders("funsheet_hole_vees");
  test::check_covered(
      [&] {
        const fs::path dir = folders.next();
        const BRep model = export_and_read(dir, hole_over_vee_geo(), 9, 17, 0, 10);
        assert_valid_fundamental_blocks(model, -1, false);
        fs::remove_all(dir);
      },
      {.default_cases = kFeatureCases});
}
