// The generator's pipeline (generate.hpp): steps 2-6 for a plan, each in its own file
// (steps.hpp), and the stage meshes that --steps writes.
#include "dual/sheets.hpp"
#include "generate/generate.hpp"
#include "generate/steps.hpp"
#include "io/face_labels.hpp"
#include "mesh/topology.hpp"
#include "mesh/validity.hpp"
#include "model/brep.hpp"
#include "ops/projection.hpp"

#include <set>

namespace funsheet::generate {
namespace detail {
namespace {

io::Field int_field(std::string name, std::vector<double> v) {
  io::Field f;
  f.name = std::move(name);
  f.values = std::move(v);
  f.integer = true;
  return f;
}

}  // namespace

/// cut 0" (Fig. 16b) by what the generator inserted rather than by geometry.
StageMesh hex_stage(std::string name, const HexMesh& m, const FaceLabels& labels,
                    const std::vector<std::array<Index, 3>>* fun) {
  StageMesh s;
  s.name = std::move(name);
  s.hexes = m;
  s.fields.cell = io::face_label_fields(labels);  // the association, as `extract`/`pillow` read it
  Topology t = build_topology(m);
  bool valid = true;
  for (const Diagnostic& d : validate(m, t, 1)) valid = valid && !is_combinatorial(d.problem);
  if (!valid) return s;  // an invalid quotient (step 5's subsets): its dual means nothing
  Sheets sh = primal_sheets(m, t);
  FundamentalSummary fs = summarize_fundamental(m, labels);
  std::vector<double> fun_of_sheet(sh.count(), -1);
  if (fun)
    for (const auto& [h, g, k] : *fun) fun_of_sheet[sh.hex_sheet[h][g]] = static_cast<double>(k);
  for (int g = 0; g < 3; ++g) {
    std::vector<double> id(m.hexes.size()), lev(m.hexes.size()), fs_id(m.hexes.size());
    for (size_t h = 0; h < m.hexes.size(); ++h) {
      id[h] = sh.hex_sheet[h][g];
      lev[h] = fs.level_mask[sh.hex_sheet[h][g]];  // as `check --vtk` writes level_g
      fs_id[h] = fun_of_sheet[sh.hex_sheet[h][g]];
    }
    s.fields.cell.push_back(int_field("sheet" + std::to_string(g), std::move(id)));
    s.fields.cell.push_back(int_field("level" + std::to_string(g), std::move(lev)));
    if (fun) s.fields.cell.push_back(int_field("fun_sheet" + std::to_string(g), std::move(fs_id)));
  }
  std::vector<double> sj(m.hexes.size());
  for (size_t h = 0; h < m.hexes.size(); ++h) sj[h] = scaled_jacobian(m, static_cast<Index>(h));
  s.fields.cell.push_back({"scaled_jacobian", std::move(sj), 1, false});
  return s;
}

}  // namespace detail

GenerateResult generate_from_plan(const BRep& model, const Plan& plan, const GenerateOptions& opt) {
  using namespace detail;
  const std::string src = model.source.empty() ? std::string("model") : model.source;
  if (opt.refine < 1) throw Error(src + ": --refine must be at least 1");
  GenerateResult R;

  // Step 2: PLC and TetGen.
  Stopwatch t0;
  R.plc = build_plc(model, plan.cuts);
  R.tetgen_switches = tetgen_switches(opt);
  std::string used_switches;  // the requested ones, or those of TetGen's retry (ops/tetgen.hpp)
  TetMesh tm = tetrahedralize(R.plc, R.tetgen_switches, src, &used_switches, opt.tetgen_time_limit_s);
  R.tetgen_switches = used_switches;
  R.tets = static_cast<Index>(tm.tets.size());
  {
    std::set<int> seen(tm.triangle_tags.begin(), tm.triangle_tags.end());
    for (const CutPolygon& c : plan.cuts)
      if (!seen.count(cut_label(c.id)))
        throw Error(src + ": cut " + std::to_string(c.id) + " has no triangle in TetGen's mesh");
  }
  lap(R, "tetrahedralize", t0);
  say(opt, "step 2: PLC of " + std::to_string(R.plc.triangles.size()) + " triangles (" +
               std::to_string(plan.cuts.size()) + " cuts, " + std::to_string(R.plc.intersection_points) +
               " intersection points); TetGen -pQ" + R.tetgen_switches + ": " + std::to_string(R.tets) + " tets");
  if (opt.keep_stages) {
    StageMesh s;
    s.name = "01_tets";
    s.is_tet = true;
    s.tets = tm;
    R.stages.push_back(std::move(s));
  }

  // Step 3: THex with labels.
  t0 = Stopwatch{};
  Working w = thex_step(tm, plan, src);
  R.thex_hexes = w.mesh.num_hexes();
  lap(R, "thex", t0);
  say(opt, "step 3: THex: " + std::to_string(w.mesh.num_hexes()) + " hexes");
  if (opt.keep_stages) R.stages.push_back(hex_stage("02_thex", w.mesh, w.labels));

  // Step 4: pillow every fun sheet, level 1, then 2, then 3; then Def. 14.
  t0 = Stopwatch{};
  std::vector<Inserted> inserted = pillow_step(w, plan, opt, src, R);
  lap(R, "pillow", t0);
  if (!R.failure.empty()) return R;

  // Step 5: the secondary set extracted at once; step 6: smoothing and refinement.
  t0 = Stopwatch{};
  Projector targets = Projector::from_brep(model);
  lap(R, "targets", t0);
  extract_step(inserted, targets, opt, R);
  refine_step(model, targets, opt, R);
  return R;
}

}  // namespace funsheet::generate
