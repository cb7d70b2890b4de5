// CAD parts from Gmsh's OpenCASCADE: random boxes with one cylindrical through hole, written
// as a .geo and exported to STEP by the gmsh executable (as corpus/cad/*.step are), read back
// (model/cad.hpp) and generated in-process with the default classification chain. Each must
// give 24 valid blocks that are fundamental with respect to the CAD model itself (Def. 14,
// associated with the exact surfaces and curves: what `funsheet check blocks.vtk --model
// X.step` checks): the plate with a hole's decomposition (corpus/cad/plate_hole.geo), the
// hole's O-grid from its two axial cuts (docs/models.md, "CAD parts").
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "coverage.hpp"
#include "dual/sheets.hpp"
#include "fundamental/association.hpp"
#include "fundamental/fundamental.hpp"
#include "generate/generate.hpp"
#include "mesh/topology.hpp"
#include "mesh/validity.hpp"
#include "model/read_model.hpp"

using namespace funsheet;
namespace fs = std::filesystem;

namespace {

/// Uniform in [lo, hi) thousandths, whatever the case size.
double draw(int lo_milli, int hi_milli) {
  return *rc::gen::resize(rc::kNominalSize, rc::gen::inRange(lo_milli, hi_milli)) / 1000.0;
}

/// A box [0, size] with a cylindrical hole of radius r through it along `axis` (0, 1, 2),
/// centred at (u, v) in the two other coordinates (in axis order), as Gmsh's OpenCASCADE
/// .geo; the cylinder sticks out 0.1 on both sides.
std::string box_with_hole_geo(const Vec3& size, int axis, double u, double v, double r) {
  std::array<double, 3> from{}, along{0, 0, 0};
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  from[axis] = -0.1;
  from[std::min(a, b)] = a < b ? u : v;
  from[std::max(a, b)] = a < b ? v : u;
  along[axis] = size[axis] + 0.2;
  std::ostringstream g;
  g << std::setprecision(17) << "SetFactory(\"OpenCASCADE\");\n"
    << "Box(1) = {0, 0, 0, " << size.x << ", " << size.y << ", " << size.z << "};\n"
    << "Cylinder(2) = {" << from[0] << ", " << from[1] << ", " << from[2] << ", " << along[0] << ", " << along[1]
    << ", " << along[2] << ", " << r << "};\n"
    << "BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };\n";
  return g.str();
}

/// The .geo exported to STEP by the gmsh executable (`gmsh X.geo -0 -o X.step`) in `dir`;
/// the STEP file's path, empty (with gmsh's output in `log`) when it failed.
std::string export_step(const fs::path& dir, const std::string& geo, std::string& log) {
  const fs::path g = dir / "part.geo", s = dir / "part.step", l = dir / "gmsh.log";
  std::ofstream(g) << geo;
  const std::string cmd = "gmsh '" + g.string() + "' -0 -o '" + s.string() + "' > '" + l.string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(l);
  log.assign(std::istreambuf_iterator<char>(in), {});
  return rc == 0 && fs::exists(s) ? s.string() : "";
}

/// Def. 14 for a hex mesh associated with the model (its exact surfaces and curves for a CAD
/// part): the first violation, empty when fundamental (cli/analysis.cpp's `check --model`).
std::string fundamental_on_model(const HexMesh& m, const BRep& model) {
  Topology t = build_topology(m);
  Sheets sheets = primal_sheets(m, t);
  Chords chords = primal_chords(m, t, sheets);
  Association assoc = associate_with_model(m, t, model);
  MeshOnModel g(m, t, sheets, chords, assoc);
  FundamentalReport r = is_fundamental(g);
  if (r.fundamental) return "";
  if (r.violations.empty()) return "not fundamental";
  const Violation& v = r.violations.front();
  return v.definition + ", " + v.entity + ": " + v.reason;
}

std::string first_combinatorial_problem(const HexMesh& m) {
  Topology t = build_topology(m);
  for (const auto& d : validate(m, t, 1))
    if (is_combinatorial(d.problem)) return d.message;
  return "";
}

/// The hole family's default case count (each case exports a STEP file and runs the whole
/// pipeline, ~3-5 s); RC_PARAMS="max_success=N" raises it.
constexpr int kHoleCases = 10;

}  // namespace

TEST(GenerateCadFamilies, RandomBoxesWithOneCylindricalThroughHoleGiveValidFundamentalBlocks) {
  // 6 box sides and the hole's wall (7 surfaces), 12 box edges and the 2 circles (14 curves),
  // the 8 corners, genus 1. As for the plate with a hole (docs/models.md): 7 level 1 sheets
  // and 2 axial cuts, each cut in two by the hole: 24 blocks.
  const fs::path root = fs::temp_directory_path() / ("funsheet_holes_" + std::to_string(::getpid()));
  int n = 0;
  test::check_covered(
      [&] {
        const int axis = *rc::gen::resize(rc::kNominalSize, rc::gen::inRange(0, 3));
        const Vec3 size{draw(2000, 5000), draw(2000, 5000), draw(2000, 5000)};
        const int a = (axis + 1) % 3, b = (axis + 2) % 3;
        const double cross_side = std::min(size[a], size[b]);
        const double fraction = draw(150, 350), r = fraction * cross_side;
        // The hole at least 0.2 from the sides: its centre in [r + 0.2, side - r - 0.2].
        const double u = r + 0.2 + draw(0, 1000) * (size[a] - 2 * r - 0.4);
        const double v = r + 0.2 + draw(0, 1000) * (size[b] - 2 * r - 0.4);
        const double gap = std::min({u - r, size[a] - u - r, v - r, size[b] - v - r});
        RC_TAG(std::string("axis: ") + "xyz"[axis]);
        const int bin = std::min(3, static_cast<int>((fraction - 0.15) / 0.05));
        RC_TAG("radius: " + std::to_string(15 + 5 * bin) + "-" + std::to_string(20 + 5 * bin) +
               " % of the smaller cross side");
        RC_TAG(gap < 0.4 ? "hole: within 0.4 of a side" : "hole: 0.4 or more from the sides");
        const std::string geo = box_with_hole_geo(size, axis, u, v, r);
        RC_LOG() << geo;

        const fs::path dir = root / std::to_string(n++);
        fs::create_directories(dir);
        std::string log;
        const std::string step = export_step(dir, geo, log);
        if (step.empty()) RC_LOG() << "gmsh: " << log;
        RC_ASSERT(step != "");  // (gmsh is installed by scripts/install-deps)
        BRep model = read_model(step);
        RC_ASSERT(model.imprint_problem == "");
        RC_ASSERT(model.surfaces.size() == 7u);
        RC_ASSERT(model.curves.size() == 14u);
        RC_ASSERT(model.vertices.size() == 8u);
        RC_ASSERT(model.genus == 1);
        RC_ASSERT(model.axial_planes.size() == 2u);

        // The blocks' own status: --refine 1 without the Hausdorff tolerance (the refined mesh is
        // the block mesh). At the default refinement a part of this family (3.706 x 4.097 x 3.996,
        // r 1.086 along z) takes a sheet to 64 divisions and min SJ 0.19: open, docs/models.md.
        generate::GenerateOptions go;
        go.refine = 1;
        go.hausdorff_tolerance = 0;
        generate::ChainResult c;
        std::string error;
        try {
          c = generate::generate_with_chain(model, go);
        } catch (const Error& e) {
          error = e.what();
        }
        RC_ASSERT(error == "");
        const generate::GenerateResult& res = c.result;
        RC_ASSERT(res.failure == "");
        RC_ASSERT(generate::result_status(res) == "ok");
        RC_ASSERT(res.blocks.num_hexes() == 24);
        RC_ASSERT(first_combinatorial_problem(res.blocks) == "");
        RC_ASSERT(res.blocks_quality.inverted == 0);
        RC_ASSERT(res.blocks_fundamental);
        RC_ASSERT(fundamental_on_model(res.blocks, model) == "");
        fs::remove_all(dir);
      },
      {.default_cases = kHoleCases});
  fs::remove_all(root);
}
