#pragma once
// Helpers of the CAD part families (cad_*_props.cpp): parts written as Gmsh OpenCASCADE .geo,
// exported to STEP by the gmsh executable (as corpus/cad/*.step are), read back
// (model/cad.hpp) and generated in-process with the default classification chain.
#include <rapidcheck.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "dual/sheets.hpp"
#include "fundamental/association.hpp"
#include "fundamental/fundamental.hpp"
#include "generate/generate.hpp"
#include "mesh/topology.hpp"
#include "mesh/validity.hpp"
#include "model/read_model.hpp"

namespace funsheet::test {
namespace fs = std::filesystem;

/// Uniform in [lo, hi) thousandths, whatever the case size.
inline double draw(int lo_milli, int hi_milli) {
  return *rc::gen::resize(rc::kNominalSize, rc::gen::inRange(lo_milli, hi_milli)) / 1000.0;
}

/// The .geo exported to STEP by the gmsh executable (`gmsh X.geo -0 -o X.step`) in `dir`;
/// the STEP file's path, empty (with gmsh's output in `log`) when it failed.
inline std::string export_step(const fs::path& dir, const std::string& geo, std::string& log) {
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
inline std::string fundamental_on_model(const HexMesh& m, const BRep& model) {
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

inline std::string first_combinatorial_problem(const HexMesh& m) {
  Topology t = build_topology(m);
  for (const auto& d : validate(m, t, 1))
    if (is_combinatorial(d.problem)) return d.message;
  return "";
}

/// A folder per case under one temporary root, removed with the root at the end (a failing
/// case's folder stays until then, for its part.geo and part.step).
struct CaseFolders {
  fs::path root;
  int n = 0;
  explicit CaseFolders(const std::string& name)
      : root(fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()))) {}
  ~CaseFolders() { fs::remove_all(root); }
  fs::path next() { return root / std::to_string(n++); }
};

/// The part exported to STEP in a fresh directory under root, read back with its expected
/// topology (surfaces, curves, vertices, genus) and imprinted axial planes (two by default).
inline BRep export_and_read(const fs::path& dir, const std::string& geo, size_t surfaces, size_t curves, int genus,
                            size_t vertices = 8, size_t planes = 2) {
  RC_LOG() << geo;
  fs::create_directories(dir);
  std::string log;
  const std::string step = export_step(dir, geo, log);
  if (step.empty()) RC_LOG() << "gmsh: " << log;
  RC_ASSERT(step != "");  // (gmsh is installed by scripts/install-deps)
  BRep model = read_model(step);
  RC_ASSERT(model.imprint_problem == "");
  RC_ASSERT(model.surfaces.size() == surfaces);
  RC_ASSERT(model.curves.size() == curves);
  RC_ASSERT(model.vertices.size() == vertices);
  RC_ASSERT(model.genus == genus);
  RC_ASSERT(model.axial_planes.size() == planes);
  return model;
}

/// Generates the part with the default classification chain and asserts its blocks: status
/// ok, `blocks` valid blocks (any number when negative), none inverted, fundamental by their
/// labels and on the CAD.
/// The blocks' own status: `refine` 1 without the Hausdorff tolerance (the refined mesh is
/// the block mesh). At the default refinement a through hole of this family (3.706 x 4.097 x
/// 3.996, r 1.086 along z) takes a sheet to 64 divisions and min SJ 0.19: open, docs/models.md.
/// `on_cad` false: fundamental by their labels only (a slot's blocks: the block smoothing
/// slides their corners along the wall until a block face spans a whole round end, 180
/// degrees, beyond what Def. 8's association admits of a chord; docs/models.md).
inline void assert_valid_fundamental_blocks(const BRep& model, Index blocks, bool on_cad = true) {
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
  if (blocks >= 0) RC_ASSERT(res.blocks.num_hexes() == blocks);
  RC_ASSERT(first_combinatorial_problem(res.blocks) == "");
  RC_ASSERT(res.blocks_quality.inverted == 0);
  RC_ASSERT(res.blocks_fundamental);
  if (on_cad) RC_ASSERT(fundamental_on_model(res.blocks, model) == "");
}

}  // namespace funsheet::test
