// funsheet generate MODEL -o OUTDIR: the paper's algorithm (Sect. 3, steps 1-6), from a
// model to a fundamental mesh, a block-structured mesh (blocks.*) and a refined mesh
// (mesh.*), with report.json. Everything is computed first; files are written at the end,
// each atomically, so a failure leaves no partial output.
#include <filesystem>
#include <iostream>
#include <memory>

#include "classify/report.hpp"
#include "cli/command.hpp"
#include "cli/model_options.hpp"
#include "generate/generate.hpp"
#include "io/mesh_io.hpp"
#include "model/read_model.hpp"

namespace {
using namespace funsheet;
namespace fs = std::filesystem;

/// The command's arguments; the generator's options (and their defaults) are
/// GenerateOptions' own, parsed into it directly.
struct Args {
  std::string model, outdir, solver, rules, objective, format = "vtk";  // solver, rules: "" = default chain
  generate::GenerateOptions go;
  bool auto_sectors = false;  // --circle-sectors auto (the default)
  bool quiet = false;
};

std::string extension(const std::string& format) {
  if (format == "vtk") return ".vtk";
  if (format == "msh") return ".msh";
  if (format == "mesh") return ".mesh";
  if (format == "exo") return ".exo";
  throw Error("unknown --format '" + format + "' (vtk, msh, mesh or exo)");
}

void write_json(const std::string& path, const nlohmann::json& j) {
  io::atomic_write(path, [&](std::ostream& o) { o << j.dump(2) << "\n"; });
}

/// Why a written result is not ok, for the warning line: the status's reason (the step that
/// made it so), and when secondary sheets stay, that mesh.* is the block mesh.
std::string status_detail(const generate::GenerateResult& r, const std::string& ext) {
  std::string d = generate::status_reason(r);
  if (!r.refine_skipped.empty()) d += (d.empty() ? "" : "; ") + std::string("mesh") + ext + " is the block mesh, refined at k = 1 only";
  return d;
}

void run(const Args& a) {
  // Options first: an impossible option fails before any work.
  const std::string ext = extension(a.format);
  // Neither --solver nor --rules: the default chain. Either one: it, with the other at its
  // own default (greedy, paper).
  const bool chain = a.solver.empty() && a.rules.empty();
  classify::ClassifyOptions co;
  co.solver = classify::parse_solver(a.solver.empty() ? "greedy" : a.solver);
  co.rules = classify::parse_rules(a.rules.empty() ? "paper" : a.rules);
  if (!a.objective.empty()) {
    if (co.solver != classify::Solver::exact) throw Error("--objective needs --solver exact (the greedy has none)");
    co.objective = classify::parse_objective(a.objective);
  }
  generate::GenerateOptions go = a.go;
  if (go.refine < 1 || go.refine > generate::kMaxDivisions)
    throw Error("--refine must be between 1 and " + std::to_string(generate::kMaxDivisions) + " (got " +
                std::to_string(go.refine) + ")");
  if (go.tet_quality < 0 || (go.tet_quality > 0 && go.tet_quality < 1.0))
    throw Error("--tet-quality must be a radius-edge bound >= 1 (TetGen -q), got " + std::to_string(go.tet_quality));
  if (go.max_volume < 0) throw Error("--max-volume must be positive");
  if (fs::exists(a.outdir) && !fs::is_directory(a.outdir))
    throw Error(a.outdir + ": exists and is not a directory");
  if (!(go.hausdorff_tolerance >= 0))
    throw Error("--hausdorff-tolerance must be 0 (off) or a positive fraction of the bounding-box diagonal");
  if (!(go.max_refined_hexes >= 1)) throw Error("--max-refined-hexes must be at least 1");
  if (go.tetgen_time_limit_s < 0) throw Error("--tetgen-time-limit must be 0 (none) or positive seconds");
  if (!a.quiet) go.progress = [](const std::string& s) { std::cerr << "funsheet generate: " << s << "\n"; };

  generate::FileRun f = generate::generate_file(a.model, chain ? nullptr : &co, go, a.auto_sectors);
  const BRep& model = f.model;
  if (!model.imprint_problem.empty())
    std::cerr << "funsheet: warning: " << a.model << ": its axial planes could not be imprinted on its faces ("
              << model.imprint_problem << "): the axial cuts cross its facets\n";
  const generate::Plan& plan = f.plan;
  const generate::GenerateResult& r = f.result;
  co = f.used;
  nlohmann::json report = generate::make_report(plan, r, go);
  report["model"] = a.model;
  report.update(generate::chain_report(f.attempts, co, chain));
  report.update(generate::sectors_report(f));
  if (!a.quiet)
    std::cerr << "funsheet generate: classification " << classify::chain_name(co)
              << (chain ? " (default chain)" : " (--solver/--rules)") << "\n";

  // Output, at the end.
  std::error_code ec;
  fs::create_directories(a.outdir, ec);
  if (ec) throw Error(a.outdir + ": cannot create the output folder: " + ec.message());
  const fs::path out(a.outdir);
  if (go.keep_stages) {
    fs::create_directories(out / "steps", ec);
    if (ec) throw Error((out / "steps").string() + ": cannot create: " + ec.message());
    for (const generate::StageMesh& s : r.stages) {
      std::string p = (out / "steps" / (s.name + ".vtk")).string();
      if (s.is_tet) io::write_tet_mesh(p, s.tets, s.fields);
      else io::write_hex_mesh(p, s.hexes, s.fields);
    }
  }
  if (r.stop == generate::Stop::none) {
    // Both carry their boundary quads by model surface, each hex's block and (Exodus) the
    // node sets of the model's curves and vertices (docs/formats.md).
    std::vector<int> own(r.blocks.hexes.size());
    for (size_t h = 0; h < own.size(); ++h) own[h] = static_cast<int>(h);
    std::vector<int> parent(r.refined_block.begin(), r.refined_block.end());
    io::write_hex_mesh((out / ("blocks" + ext)).string(), r.blocks, {}, {},
                       generate::output_tags(model, r.blocks, r.block_labels, std::move(own)));
    io::write_hex_mesh((out / ("mesh" + ext)).string(), r.refined, {}, {},
                       generate::output_tags(model, r.refined, r.refined_labels, std::move(parent)));
  }
  write_json((out / "report.json").string(), report);
  if (r.stop != generate::Stop::none) {
    std::cerr << "funsheet: error: " << r.failure << " (report: "
              << (out / "report.json").string() << ")\n";
    throw cli::Exit{1};
  }
  if (!a.quiet)
    std::cerr << "funsheet generate: wrote " << (out / ("blocks" + ext)).string() << " (" << r.blocks.num_hexes()
              << " blocks), " << (out / ("mesh" + ext)).string() << " (" << r.refined.num_hexes()
              << " hexes), report.json\n";
  // Written but not acceptable: said on one line (even with --quiet), exit 3.
  const generate::Status status = generate::status(r);
  if (status != generate::Status::ok) {
    std::cerr << "funsheet: warning: " << a.model << ": the block mesh is written but its status is "
              << generate::to_string(status) << " (" << status_detail(r, ext) << ") (report: "
              << (out / "report.json").string() << ")\n";
    throw cli::Exit{3};
  }
}

cli::Command reg{"generate", "Generate a block-structured hex mesh (paper Sect. 3, steps 1-6)",
                 [](CLI::App& app) {
                   auto a = std::make_shared<Args>();
                   app.add_option("model", a->model, "model file (OFF/OBJ/STL/PLY, tet VTK/Medit, STEP/IGES/BREP)")->required();
                   app.add_option("-o,--output", a->outdir, "output folder")->required();
                   generate::GenerateOptions& go = a->go;
                   app.add_option("--refine", go.refine, "divide every sheet of the block mesh at least K times: each block into at least K^3 hexes")->capture_default_str();
                   app.add_option("--hausdorff-tolerance", go.hausdorff_tolerance, "divide the sheets along curved curves and surfaces further, until the refined mesh is within this fraction of the bounding-box diagonal of the model (0: K^3 per block)")->capture_default_str();
                   app.add_option("--max-refined-hexes", go.max_refined_hexes, "the further divisions for --hausdorff-tolerance stop at this many refined hexes")->capture_default_str();
                   app.add_option("--solver", a->solver, "classification: greedy (the paper's) or exact (Z3); with neither --solver nor --rules: the default chain greedy/paper, exact/paper, exact/derived, greedy/derived (docs/classification-default.md)");
                   app.add_option("--rules", a->rules, "vertex table: paper or derived (alone: with --solver greedy)");
                   app.add_option("--objective", a->objective, "with --solver exact: what the assignment minimizes: changes (curves whose type differs from the paper's initial one; the default), angles (how far each curve's dihedral angle is from type x 90 degrees) or none");
                   app.add_flag("--steps", go.keep_stages, "write one VTK per stage into OUTDIR/steps");
                   app.add_option("--format", a->format, "blocks/mesh format: vtk, msh, mesh or exo (Exodus II); docs/formats.md")->capture_default_str();
                   app.add_flag("--quiet", a->quiet, "no progress lines on stderr");
                   app.add_option("--tet-quality", go.tet_quality, "TetGen radius-edge bound (-q), e.g. 2; 0: none")->capture_default_str();
                   app.add_option("--max-volume", go.max_volume, "TetGen volume bound (-a); 0: none")->capture_default_str();
                   cli::add_model_options(app, go.model, &a->auto_sectors);
                   app.add_option("--tetgen-time-limit", go.tetgen_time_limit_s, "seconds TetGen may run before it is stopped and retried on the PLC turned by a rigid rotation (TetGen 1.5.0 can loop on nearly degenerate input); 0: no limit")->capture_default_str();
                   app.callback([a] { run(*a); });
                 }};
}  // namespace
