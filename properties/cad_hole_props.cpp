// CAD parts from Gmsh's OpenCASCADE: random boxes with one cylindrical through or blind hole, written
// as a .geo and exported to STEP by the gmsh executable (as corpus/cad/*.step are), read back
// (model/cad.hpp) and generated in-process with the default classification chain. Each must
// give 24 valid blocks that are fundamental with respect to the CAD model itself (Def. 14,
// associated with the exact surfaces and curves: what `funsheet check blocks.vtk --model
// X.step` checks): the plate with a hole's decomposition (corpus/cad/plate_hole.geo), the
// hole's O-grid from its two axial cuts (docs/models.md, "CAD parts"); a blind hole gives the
// blind hole's 58 (corpus/cad/blind_hole.geo).
#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <iomanip>
#include <sstream>

#include "cad_parts.hpp"
#include "coverage.hpp"

using namespace funsheet;
using namespace funsheet::test;
namespace fs = std::filesystem;

namespace {

/// A box [0, size] with a cylindrical hole of radius r along `axis` (0, 1, 2), centred at
/// (u, v) in the two other coordinates (in axis order), as Gmsh's OpenCASCADE .geo. depth <= 0:
/// through the box (the cylinder sticks out 0.1 on both sides); else a blind hole of that
/// depth, drilled from the box's side at 0 (`from_top` false) or at size[axis].
std::string box_with_hole_geo(const Vec3& size, int axis, double u, double v, double r, double depth = 0,
                              bool from_top = false) {
  std::array<double, 3> from{}, along{0, 0, 0};
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  from[axis] = depth > 0 && from_top ? size[axis] + 0.1 : -0.1;
  from[std::min(a, b)] = a < b ? u : v;
  from[std::max(a, b)] = a < b ? v : u;
  along[axis] = depth <= 0 ? size[axis] + 0.2 : (from_top ? -1 : 1) * (depth + 0.1);
  std::ostringstream g;
  g << std::setprecision(17) << "SetFactory(\"OpenCASCADE\");\n"
    << "Box(1) = {0, 0, 0, " << size.x << ", " << size.y << ", " << size.z << "};\n"
    << "Cylinder(2) = {" << from[0] << ", " << from[1] << ", " << from[2] << ", " << along[0] << ", " << along[1]
    << ", " << along[2] << ", " << r << "};\n"
    << "BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };\n";
  return g.str();
}

/// The hole families' default case count (each case exports a STEP file and runs the whole
/// pipeline, ~3-5 s); RC_PARAMS="max_success=N" raises it.
constexpr int kHoleCases = 10;

/// A random box with a hole: sides 2-5, radius 15-35 % of the smaller cross side, axis x, y or
/// z, the hole min_gap (0.2) or more from the sides (with near_side, also within 0.4 of the
/// side at 0 along the first cross axis); tagged by axis, radius band and nearness to a side.
struct Hole {
  Vec3 size;
  int axis = 0;
  double r = 0, u = 0, v = 0;
};
Hole draw_hole(double min_gap = 0.2, bool near_side = false) {
  Hole h;
  h.axis = *rc::gen::resize(rc::kNominalSize, rc::gen::inRange(0, 3));
  h.size = {draw(2000, 5000), draw(2000, 5000), draw(2000, 5000)};
  const int a = (h.axis + 1) % 3, b = (h.axis + 2) % 3;
  const double cross_side = std::min(h.size[a], h.size[b]);
  const double fraction = draw(150, 350);
  h.r = fraction * cross_side;
  // The hole at least min_gap from the sides: its centre in [r + min_gap, side - r - min_gap].
  h.u = h.r + min_gap + draw(0, 1000) * (near_side ? 0.4 - min_gap : h.size[a] - 2 * h.r - 2 * min_gap);
  h.v = h.r + min_gap + draw(0, 1000) * (h.size[b] - 2 * h.r - 2 * min_gap);
  const double gap = std::min({h.u - h.r, h.size[a] - h.u - h.r, h.v - h.r, h.size[b] - h.v - h.r});
  RC_TAG(std::string("axis: ") + "xyz"[h.axis]);
  const int bin = std::min(3, static_cast<int>((fraction - 0.15) / 0.05));
  RC_TAG("radius: " + std::to_string(15 + 5 * bin) + "-" + std::to_string(20 + 5 * bin) +
         " % of the smaller cross side");
  RC_TAG(gap < 0.4 ? "hole: within 0.4 of a side" : "hole: 0.4 or more from the sides");
  return h;
}

}  // namespace

TEST(GenerateCadFamilies, RandomBoxesWithOneCylindricalThroughHoleGiveValidFundamentalBlocks) {
  // 6 box sides and the hole's wall (7 surfaces), 12 box edges and the 2 circles (14 curves),
  // the 8 corners, genus 1. As for the plate with a hole (docs/models.md): 7 level 1 sheets
  // and 2 axial cuts, each cut in two by the hole: 24 blocks.
  CaseFolders folders("funsheet_holes");
  test::check_covered(
      [&] {
        const Hole h = draw_hole();
        const fs::path dir = folders.next();
        const BRep model = export_and_read(dir, box_with_hole_geo(h.size, h.axis, h.u, h.v, h.r), 7, 14, 1);
        assert_valid_fundamental_blocks(model, 24);
        fs::remove_all(dir);
      },
      {.default_cases = kHoleCases});
}

TEST(GenerateCadFamilies, RandomBoxesWithOneCylindricalBlindHoleGiveValidFundamentalBlocks) {
  // 6 box sides, the hole's wall and floor (8 surfaces), 12 box edges and 2 circles (14
  // curves), 8 corners, genus 0. The floor circle is concave: Type 3, the floor's plane and the
  // wall's cylinder continued to the opposite side (a tube, classify/ruled_extension.cpp).
  // As for corpus/cad/blind_hole.geo: around the hole and around the tube the plate's 24
  // blocks each, inside the tube the cylinder's 10-block O-grid: 58 blocks.
  CaseFolders folders("funsheet_blind");
  test::check_covered(
      [&] {
        const Hole h = draw_hole();
        // Depth 25-75 % of the side along the axis, from either side.
        const double depth = draw(250, 750) * h.size[h.axis];
        const bool from_top = *rc::gen::resize(rc::kNominalSize, rc::gen::arbitrary<bool>());
        RC_TAG(from_top ? "drilled from the far side" : "drilled from the near side");
        const fs::path dir = folders.next();
        const BRep model =
            export_and_read(dir, box_with_hole_geo(h.size, h.axis, h.u, h.v, h.r, depth, from_top), 8, 14, 0);
        assert_valid_fundamental_blocks(model, 58);
        fs::remove_all(dir);
      },
      {.default_cases = kHoleCases});
}

TEST(GenerateCadFamilies, RandomThroughHolesNearASideRefineWithoutPoorHexes) {
  // Issue 20's bar for holes, at the default refinement (at least 4 divisions per sheet, more
  // until within 1e-3 of the diagonal): the hole 0.15 or more from the sides, one of them
  // within 0.15-0.4 (where a block face's arc bulges towards the side, docs/generator.md
  // "Step 6"). Status ok, no inverted refined hex, refined min scaled Jacobian at least 0.3.
  CaseFolders folders("funsheet_holes_refined");
  test::check_covered(
      [&] {
        const Hole h = draw_hole(0.15, true);
        const fs::path dir = folders.next();
        const BRep model = export_and_read(dir, box_with_hole_geo(h.size, h.axis, h.u, h.v, h.r), 7, 14, 1);
        const generate::ChainResult c = generate::generate_with_chain(model, generate::GenerateOptions{});
        const generate::GenerateResult& res = c.result;
        RC_ASSERT(generate::result_status(res) == "ok");
        RC_ASSERT(res.refined_quality.inverted == 0);
        RC_ASSERT(res.refined_quality.min_scaled_jacobian >= 0.3);
        fs::remove_all(dir);
      },
      {.default_cases = 6});
}
