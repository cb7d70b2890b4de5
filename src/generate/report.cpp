// The generator's checks and report.json (generate.hpp; docs/generator.md).
#include "dual/sheets.hpp"
#include "fundamental/analysis.hpp"
#include "fundamental/association.hpp"
#include "fundamental/fundamental.hpp"
#include "generate/generate.hpp"
#include "mesh/topology.hpp"

namespace funsheet::generate {

FundamentalSummary summarize_fundamental(const HexMesh& mesh, const FaceLabels& labels) {
  FundamentalSummary out;
  const MeshAnalysis a(mesh, labels);
  const Sheets& sh = a.sheets;
  FundamentalReport rep = is_fundamental(a.on_model);
  out.fundamental = rep.fundamental;
  out.fun.assign(sh.count(), 0);
  out.lowest_level.assign(sh.count(), 0);
  out.level_mask.assign(sh.count(), 0);
  for (Index s = 0; s < sh.count(); ++s) {
    const SheetLevels& l = rep.levels.sheets[s];
    if (!l.level1.empty()) ++out.levels[0];
    if (!l.level2.empty()) ++out.levels[1];
    if (!l.level3.empty()) ++out.levels[2];
    out.fun[s] = l.fun();
    out.lowest_level[s] = !l.level1.empty() ? 1 : !l.level2.empty() ? 2 : !l.level3.empty() ? 3 : 0;
    out.level_mask[s] = (l.level1.empty() ? 0 : 1) | (l.level2.empty() ? 0 : 2) | (l.level3.empty() ? 0 : 4);
    if (!out.fun[s] && (sh.self_intersecting[s] || sh.self_touching[s])) ++out.dead_secondary;
  }
  for (const Violation& v : rep.violations) out.violations.push_back(v.definition + ", " + v.entity + ": " + v.reason);
  out.sheets = sh;
  out.sheet_levels = std::move(rep.levels);
  return out;
}

namespace {
nlohmann::json quality_json(const QualitySummary& q) {
  return {{"hexes", q.hexes},
          {"min_scaled_jacobian", q.min_scaled_jacobian},
          {"mean_scaled_jacobian", q.mean_scaled_jacobian},
          {"max_scaled_jacobian", q.max_scaled_jacobian},
          {"inverted", q.inverted}};
}
/// report.json's "refined"; when step 6 was skipped (kept sheets), its reason and no
/// Hausdorff distance (null).
nlohmann::json refined_json(const GenerateResult& r, const GenerateOptions& opt) {
  const bool measured = r.refine_skipped.empty();
  nlohmann::json j = {{"k", r.refine_k},
                      {"hexes", r.refined.num_hexes()},
                      {"min_scaled_jacobian", r.refined_quality.min_scaled_jacobian},
                      {"mean_scaled_jacobian", r.refined_quality.mean_scaled_jacobian},
                      {"inverted", r.refined_quality.inverted},
                      {"hausdorff", measured ? nlohmann::json(r.hausdorff) : nlohmann::json()},
                      {"hausdorff_tolerance", opt.hausdorff_tolerance},
                      {"hausdorff_within_tolerance",
                       measured ? nlohmann::json(r.hausdorff_bound <= 0 || r.hausdorff <= r.hausdorff_bound)
                                : nlohmann::json()},
                      {"placed", quality_json(r.placed_quality)},
                      {"rounds", r.refine_rounds},
                      {"sheet_divisions", r.sheet_divisions}};
  if (!measured) j["skipped_reason"] = r.refine_skipped;
  return j;
}
}  // namespace

std::string to_string(Status s) {
  switch (s) {
    case Status::ok: return "ok";
    case Status::kept_sheets: return "kept_sheets";
    case Status::inverted: return "inverted";
    case Status::not_fundamental: return "not_fundamental";
    case Status::pillow_refused: return "pillow_refused";
  }
  return "?";
}

namespace {
bool positive(const QualitySummary& q) { return q.inverted == 0 && q.min_scaled_jacobian > 0; }
}  // namespace

Status block_status(const GenerateResult& r) {
  switch (r.stop) {
    case Stop::pillow_refused: return Status::pillow_refused;
    case Stop::not_fundamental: return Status::not_fundamental;
    case Stop::none: break;
  }
  if (!r.blocks_fundamental) return Status::not_fundamental;
  if (!r.kept.empty() && r.blocks_smoothing_skipped) return Status::kept_sheets;  // its quality is the raw quotient's
  if (!positive(r.blocks_quality)) return Status::inverted;
  if (!r.kept.empty()) return Status::kept_sheets;
  return Status::ok;
}

Status status(const GenerateResult& r) {
  const Status b = block_status(r);
  if (b == Status::ok && r.refined_run && !positive(r.refined_quality)) return Status::inverted;
  return b;
}

std::string result_status(const GenerateResult& r) { return to_string(status(r)); }

std::string status_reason(const GenerateResult& r) {
  const Status s = status(r);
  switch (s) {
    case Status::ok: return "";
    case Status::pillow_refused:
    case Status::not_fundamental:
      if (r.stop != Stop::none) return r.failure;
      return "step 5: the block mesh is not fundamental: " +
             (r.block_violations.empty() ? std::string("?") : r.block_violations.front());
    case Status::kept_sheets:
      return "step 5: " + std::to_string(r.kept.size()) + " secondary sheets kept (first: " + r.kept.front().reason + ")";
    case Status::inverted:
      if (!positive(r.blocks_quality))
        return "step 6: " + std::to_string(r.blocks_quality.inverted) + " of " + std::to_string(r.blocks_quality.hexes) +
               " blocks inverted after smoothing (min scaled Jacobian " +
               std::to_string(r.blocks_quality.min_scaled_jacobian) + ")";
      return "step 6: the blocks are valid (min scaled Jacobian " + std::to_string(r.blocks_quality.min_scaled_jacobian) +
             "), but " + std::to_string(r.refined_quality.inverted) + " of " + std::to_string(r.refined_quality.hexes) +
             " refined hexes are inverted (min scaled Jacobian " + std::to_string(r.refined_quality.min_scaled_jacobian) +
             ")";
  }
  return "";
}

nlohmann::json make_report(const Plan& plan, const GenerateResult& r, const GenerateOptions& opt) {
  using nlohmann::json;
  json j;
  j["classification"] = plan.classification;
  j["status"] = result_status(r);
  j["status_reason"] = status_reason(r);
  if (!r.failure.empty()) j["failure"] = r.failure;
  json cuts = json::array();
  for (const CutPolygon& c : plan.cuts) {
    json pts = json::array();
    for (const Vec3& p : c.points) pts.push_back({p.x, p.y, p.z});
    cuts.push_back({{"id", c.id}, {"label", cut_label(c.id)}, {"points", pts}});
  }
  j["cuts"] = cuts;
  json sheets = json::array();
  for (const FunSheetSpec& s : plan.sheets) {
    json cs = json::array();
    for (auto& c : s.cuts) cs.push_back({{"cut", c.cut}, {"side", c.side}});
    sheets.push_back({{"name", s.name}, {"level", s.level}, {"surfaces", s.surfaces}, {"cuts", cs}});
    if (!s.reason.empty()) sheets.back()["reason"] = s.reason;
  }
  j["fun_sheets"] = {{"level1", r.inserted[0]}, {"level2", r.inserted[1]}, {"level3", r.inserted[2]}, {"planned", r.planned},
                     {"inserted", sheets}};
  j["plc"] = {{"triangles", r.plc.triangles.size()},
              {"points", r.plc.points.size()},
              {"intersection_points", r.plc.intersection_points}};
  j["tets"] = {{"count", r.tets}, {"tetgen_switches", "pQ" + r.tetgen_switches}};
  j["thex"] = {{"hexes", r.thex_hexes}};
  j["fundamental_mesh"] = {{"hexes", r.fundamental.num_hexes()},
                           {"fundamental", r.is_fundamental},
                           {"sheets_per_level", {{"level1", r.fun_levels[0]}, {"level2", r.fun_levels[1]}, {"level3", r.fun_levels[2]}}},
                           {"violations", r.violations}};
  if (r.stop == Stop::none) {
    json kept = json::array();
    for (const KeptSheet& k : r.kept) kept.push_back({{"sheet", k.sheet}, {"hexes", k.hexes}, {"reason", k.reason}});
    json rounds = json::array();
    for (const ExtractionRound& rd : r.rounds) {
      json defects = json::array();
      for (const auto& [code, message] : rd.defects) defects.push_back({{"code", code}, {"message", message}});
      rounds.push_back({{"contracted", rd.contracted}, {"hexes", rd.hexes}, {"defects", defects}, {"kept", rd.kept}});
    }
    j["extraction"] = {{"method", "set"}, {"secondary", r.secondary}, {"extracted", r.extracted},
                       {"kept", kept},      {"rounds", rounds}};
    if (!r.subset_stages.empty()) {
      json subsets = json::array();
      for (const SubsetStage& s : r.subset_stages)
        subsets.push_back({{"stage", s.name}, {"sheets", s.sheets}, {"valid", s.valid}, {"defect", s.defect}});
      j["extraction"]["subsets"] = subsets;
    }
    j["blocks"] = r.blocks.num_hexes();
    j["block_mesh"] = {{"fundamental", r.blocks_fundamental},
                       {"violations", r.block_violations},
                       {"min_scaled_jacobian", r.blocks_quality.min_scaled_jacobian},
                       {"mean_scaled_jacobian", r.blocks_quality.mean_scaled_jacobian},
                       {"inverted", r.blocks_quality.inverted},
                       {"smoothed", !r.blocks_smoothing_skipped},
                       {"before_smoothing", quality_json(r.blocks_quality_before_smoothing)}};
    j["refined"] = refined_json(r, opt);
  }
  for (const auto* times : {&r.timings_s, &r.timings_cpu_s}) {
    json t = json::object();
    double total = 0;
    for (auto& [k, v] : *times) {
      t[k] = v;
      total += v;
    }
    t["total"] = total;
    j[times == &r.timings_s ? "timings_s" : "timings_cpu_s"] = t;
  }
  return j;
}

}  // namespace funsheet::generate
