// funsheet extract MESH --sheet ID -o OUT: sheet extraction (Borden et al. 2002; paper
// Sect. 3 step 5). ID is a primal sheet id (as `funsheet sheets --json` numbers them). When
// the extraction is refused, the reason is printed, nothing is written, and the exit code
// is 1.
// funsheet extract MESH --sheets IDS|--secondary [--model FILE] -o OUT: extracts a SET of
// sheets at once (ops/extract_sheets.hpp: the contraction of all their edges, validated
// once); --secondary is every sheet that is not a fun sheet of the checker (Defs. 11-13, on
// the mesh's face labels, else on --model, else on surfaces inferred by the feature angle).
// With --model, merged nodes are projected onto their curve or surface of the model. When
// refused, every defect of the quotient is printed (--json lists them) and nothing is
// written.
// funsheet extract MESH --all -o OUT: extracts every sheet that can be extracted (passes
// over the sheets by id until a pass extracts none) on the incremental DynamicHexMesh, and
// times each attempt in CPU time (--json lists them: the benchmark of scripts/bench-ops).
#include <time.h>

#include <iostream>
#include <optional>
#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/labelled_mesh.hpp"
#include "dual/sheets.hpp"
#include "fundamental/analysis.hpp"
#include "fundamental/association.hpp"
#include "fundamental/fundamental.hpp"
#include "io/face_labels.hpp"
#include "mesh/topology.hpp"
#include "model/brep.hpp"
#include "model/read_model.hpp"
#include "ops/extract.hpp"
#include "ops/extract_sheets.hpp"
#include "ops/projection.hpp"

namespace {
struct ExtractArgs {
  std::string in, out, model;
  funsheet::Index sheet = -1;
  std::vector<funsheet::Index> sheets, protect;
  double feature_angle = 30.0;
  bool json = false, binary = false, all = false, secondary = false;
};

double cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/// --all: every extractable sheet, incrementally; one record per attempt.
void extract_all(const ExtractArgs& a) {
  using namespace funsheet;
  io::format_from_path(a.out);
  cli::LabelledMesh m = cli::read_labelled_mesh(a.in, a.feature_angle);
  const Index hexes_before = m.mesh.num_hexes();
  double c0 = cpu_seconds();
  DynamicHexMesh d = make_dynamic(m.mesh, m.labels);
  double c1 = cpu_seconds();
  const Index sheets_before = d.live_sheets;
  ExtractOptions opt;
  opt.protected_sheets = a.protect;
  nlohmann::json attempts = nlohmann::json::array();
  Index extracted = 0;
  int passes = 0;
  double extract_cpu = 0;
  for (bool progress = true; progress; ++passes) {
    progress = false;
    for (Index s = 0; s < d.num_sheet_ids(); ++s) {
      if (!d.sheet_alive(s)) continue;
      const Index size = static_cast<Index>(d.sheet_hexes[s].size());
      const Index live = d.live_hexes;
      double t0 = cpu_seconds();
      ExtractResult r = extract_sheet(d, s, opt);
      double t = cpu_seconds() - t0;
      extract_cpu += t;
      if (r.ok()) {
        ++extracted;
        progress = true;
      }
      attempts.push_back({{"pass", passes}, {"sheet", s}, {"sheet_hexes", size},
                          {"mesh_hexes", live},
                          {"neighbourhood_hexes", r.neighbourhood_hexes}, {"extracted", r.ok()},
                          {"refusal", to_string(r.refusal)}, {"cpu_seconds", t}});
    }
  }
  double c2 = cpu_seconds();
  FaceLabels labels;
  HexMesh out = compact(d, &labels);
  double c3 = cpu_seconds();
  cli::write_labelled_mesh(a.out, out, labels, {}, a.binary);
  if (a.json) {
    nlohmann::json j{{"input", a.in},
                     {"output", a.out},
                     {"hexes_before", hexes_before},
                     {"hexes_after", out.num_hexes()},
                     {"sheets_before", sheets_before},
                     {"sheets_after", d.live_sheets},
                     {"extracted", extracted},
                     {"passes", passes},
                     {"build_cpu_seconds", c1 - c0},
                     {"extract_cpu_seconds", extract_cpu},
                     {"loop_cpu_seconds", c2 - c1},
                     {"compact_cpu_seconds", c3 - c2},
                     {"attempts", attempts}};
    std::cout << j.dump(1) << "\n";
  } else {
    std::cerr << a.out << ": extracted " << extracted << " of " << sheets_before << " sheets in "
              << passes << " passes, " << out.num_hexes() << " hexahedra\n";
  }
}

/// --sheets IDS / --secondary: one contraction of the whole set.
void extract_set(const ExtractArgs& a) {
  using namespace funsheet;
  io::format_from_path(a.out);
  // The mesh and its labels: the file's face labels, else the model's surfaces, else the
  // surfaces inferred by the feature angle.
  io::Warnings warnings;
  io::Fields fields;
  HexMesh mesh = io::read_hex_mesh(a.in, &warnings, &fields);
  for (const auto& w : warnings) std::cerr << "funsheet: warning: " << w << "\n";
  const Topology t = build_topology(mesh);
  FaceLabels labels = io::labels_from_fields(fields, mesh, a.in);
  std::optional<BRep> model;
  if (!a.model.empty()) model = read_model(a.model);
  std::string source = "face_labels";
  if (labels.empty()) {
    const Association as = model ? associate_with_model(mesh, t, *model) : infer_association(mesh, t, a.feature_angle);
    labels = no_labels(mesh);
    for (Index f : t.boundary_faces) labels[t.face_hexes[f][0].hex][t.face_hexes[f][0].local] = as.face_surface[f];
    source = model ? "model" : "feature_angle";
  }
  const Sheets S = primal_sheets(mesh, t);
  std::vector<Index> set = a.sheets;
  if (a.secondary) {
    const MeshAnalysis x(mesh, labels);
    const FunSheetLevels levels = fun_sheet_levels(x.on_model);
    set.clear();
    for (Index s = 0; s < S.count(); ++s)
      if (!levels.sheets[s].fun()) set.push_back(s);
  }
  std::optional<Projector> targets;
  if (model) {
    try {
      targets = Projector::from_brep(*model);
    } catch (const Error& e) {
      throw Error(a.model + ": " + e.what());
    }
  }
  ExtractSetOptions opt;
  opt.protected_sheets = a.protect;
  if (targets)
    opt.contract.place = [&](const std::vector<int>& e, const Vec3& p) {
      if (e.size() == 1 && targets->has_surface(e[0])) return targets->project_to_surface(e[0], p);
      if (e.size() == 2 && targets->has_curve(e[0], e[1])) return targets->project_to_curve(e[0], e[1], p);
      return p;
    };
  const Index hexes_before = mesh.num_hexes(), sheets_before = S.count();
  ExtractSetResult r = extract_sheets(mesh, labels, t, S, set, opt);
  if (r.ok()) cli::write_labelled_mesh(a.out, mesh, labels, {}, a.binary);
  if (a.json) {
    nlohmann::json defects = nlohmann::json::array();
    for (const QuotientDefect& d : r.defects) defects.push_back({{"code", to_string(d.code)}, {"message", d.message}});
    nlohmann::json j{{"input", a.in},
                     {"sheets", set},
                     {"labels", source},
                     {"extracted", r.ok()},
                     {"refusal", to_string(r.refusal)},
                     {"message", r.message},
                     {"defects", defects},
                     {"hexes_before", hexes_before},
                     {"sheets_before", sheets_before},
                     {"hexes_after", r.ok() ? mesh.num_hexes() : hexes_before}};
    if (r.ok()) j["output"] = a.out;
    std::cout << j.dump(2) << "\n";
  }
  if (!r.ok()) {
    std::cerr << "funsheet: " << a.in << ": " << r.message << "\n";
    if (!a.json && r.defects.size() > 1)
      std::cerr << "funsheet: " << a.in << ": " << r.defects.size() << " defects in all; --json lists them\n";
    throw cli::Exit{1};
  }
  if (!a.json)
    std::cerr << a.out << ": extracted " << set.size() << " sheets at once (" << r.quotient.removed_hexes
              << " hexes removed), " << mesh.num_hexes() << " hexahedra\n";
}

funsheet::cli::Command reg{
    "extract", "Extract (collapse) a sheet of a hex mesh", [](CLI::App& app) {
      auto a = std::make_shared<ExtractArgs>();
      app.add_option("MESH", a->in, "hex mesh (.vtk with face_label_0..5, or tagged boundary quads in .vtk, .msh, .mesh, .exo)")->required();
      auto* sheet = app.add_option("--sheet", a->sheet, "primal sheet id");
      auto* sheets = app.add_option("--sheets", a->sheets, "primal sheet ids, extracted at once (one contraction)")
                         ->delimiter(',')
                         ->excludes(sheet);
      auto* secondary = app.add_flag("--secondary", a->secondary,
                                     "extract every sheet that is not a fun sheet (Defs. 11-13) at once")
                            ->excludes(sheet)
                            ->excludes(sheets);
      app.add_flag("--all", a->all, "extract every sheet that can be extracted (incrementally)")
          ->excludes(sheet)
          ->excludes(sheets)
          ->excludes(secondary);
      app.add_option("--model", a->model, "model (OFF/OBJ/STL/PLY) for --sheets/--secondary: labels when MESH has none, "
                                          "and merged nodes projected onto its curves and surfaces");
      app.add_option("--protect", a->protect, "sheet ids that must not be extracted");
      app.add_option("--feature-angle", a->feature_angle,
                     "degrees, for surfaces when MESH has no face_label_0..5 arrays (default 30)");
      app.add_option("-o,--output", a->out, "output hex mesh")->required();
      app.add_flag("--binary", a->binary, "write binary VTK");
      app.add_flag("--json", a->json, "print a JSON result on stdout");
      app.callback([a, sheet] {
        using namespace funsheet;
        if (a->all) return extract_all(*a);
        if (a->secondary || !a->sheets.empty()) return extract_set(*a);
        if (!a->model.empty()) throw Error("extract: --model goes with --sheets or --secondary");
        if (sheet->count() == 0) throw Error("extract: give --sheet ID, --sheets IDS, --secondary or --all");
        io::format_from_path(a->out);
        cli::LabelledMesh m = cli::read_labelled_mesh(a->in, a->feature_angle);
        const Index hexes_before = m.mesh.num_hexes();
        ExtractOptions opt;
        opt.protected_sheets = a->protect;
        // The mesh's topology and sheets (O(mesh), needed to name the sheet), then the
        // extraction on them (the dynamic mesh built, the sheet extracted, the result
        // compacted: O(mesh) too; `--all` shows the cost of one extraction alone).
        double t0 = cpu_seconds();
        Topology t = build_topology(m.mesh);
        Sheets s = primal_sheets(m.mesh, t);
        Index sheet_hexes = a->sheet >= 0 && a->sheet < s.count()
                                ? static_cast<Index>(s.sheet_hexes[a->sheet].size())
                                : 0;
        double t1 = cpu_seconds();
        ExtractResult r = extract_sheet(m.mesh, m.labels, t, s, a->sheet, opt);
        double analysis = t1 - t0, seconds = cpu_seconds() - t1;  // CPU time
        if (r.ok()) cli::write_labelled_mesh(a->out, m.mesh, m.labels, {}, a->binary);
        nlohmann::json j;
        if (a->json)
          j = nlohmann::json{{"input", a->in},
                             {"sheet", a->sheet},
                             {"sheet_hexes", sheet_hexes},
                             {"hexes_before", hexes_before},
                             {"extracted", r.ok()},
                             {"refusal", to_string(r.refusal)},
                             {"message", r.message},
                             {"hexes_after", m.mesh.num_hexes()},
                             {"topology_seconds", analysis},
                             {"extract_seconds", seconds}};
        cli::finish_operation(a->json ? &j : nullptr, r.ok(), a->in, a->out, r.message);
        if (!a->json)
          std::cerr << a->out << ": extracted sheet " << a->sheet << " (" << r.removed_hexes
                    << " hexes removed), " << m.mesh.num_hexes() << " hexahedra\n";
      });
    }};
}  // namespace
