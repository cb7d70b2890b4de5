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

/// A stage mesh with its association (face labels, as `extract` and `pillow` read them),
/// and per edge group its sheet ids, level masks and (with `fun`) inserted fun sheet index:
/// so a stage shows "the sheet pillowed along cut 0" (Fig. 16b) by what the generator
/// inserted rather than by geometry.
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

GenerateResult generate_blocks(const BRep& model, const Plan& plan, const GenerateOptions& opt) {
  using namespace detail;
  const std::string src = model.source.empty() ? std::string("model") : model.source;
  if (opt.refine < 1) throw Error(src + ": --refine must be at least 1");
  GenerateResult R;
  const Stages stages = opt.keep_stages ? &R.stages : nullptr;

  Tetrahedralized tets = timed(R, "tetrahedralize", [&] { return tetrahedralize_step(model, plan, opt, src, stages); });
  static_cast<TetStage&>(R) = std::move(tets.stage);

  Working thex = timed(R, "thex", [&] { return thex_step(tets.mesh, plan, src); });
  tets.mesh = {};
  R.thex_hexes = thex.mesh.num_hexes();
  say(opt, "step 3: THex: " + std::to_string(R.thex_hexes) + " hexes");
  if (stages) stages->push_back(hex_stage("02_thex", thex.mesh, thex.labels));

  Pillowed fun = timed(R, "pillow", [&] { return pillow_step(std::move(thex), plan, opt, src, stages); });
  static_cast<FundamentalStage&>(R) = std::move(fun.stage);
  if (R.stop != Stop::none) return R;

  const Projector targets = timed(R, "targets", [&] { return Projector::from_brep(model); });
  Extracted blocks = timed(R, "extract", [&] { return extract_step(model, R, fun.inserted, targets, opt, stages); });
  static_cast<ExtractStage&>(R) = blocks.stage;
  static_cast<BlockStage&>(R) =
      timed(R, "smooth_blocks", [&] { return smooth_blocks_step(model, std::move(blocks), targets, opt, stages); });
  return R;
}

void refine_blocks(const BRep& model, const GenerateOptions& opt, GenerateResult& R) {
  using namespace detail;
  if (R.stop != Stop::none) return;
  const Projector targets = Projector::from_brep(model);
  static_cast<RefinedStage&>(R) = timed(R, "refine_smooth", [&] {
    return refine_step(model, R, R, targets, opt, opt.keep_stages ? &R.stages : nullptr);
  });
}

GenerateResult generate_from_plan(const BRep& model, const Plan& plan, const GenerateOptions& opt) {
  GenerateResult R = generate_blocks(model, plan, opt);
  refine_blocks(model, opt, R);
  return R;
}

}  // namespace funsheet::generate
