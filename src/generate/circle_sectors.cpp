// `generate`'s run on a model file, and its choice of circle sectors (generate.hpp,
// docs/models.md "Circles"): with 4 sectors, a block face along a circle turns 90 degrees;
// where the refined mesh then folds as placed, the model is read again with 8 (planned
// sheets through each circle's axis, 45 degrees apart) and the better result kept.
#include "generate/generate.hpp"
#include "generate/steps.hpp"
#include "model/brep.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

namespace funsheet::generate {

namespace {

/// Steps 1-6 on `model`: the default chain, or the given classification.
FileRun run_on(BRep model, const classify::ClassifyOptions* given, const GenerateOptions& opt) {
  FileRun f;
  f.chain = given == nullptr;
  if (f.chain) {
    ChainResult c = generate_with_chain(model, opt);
    f.plan = std::move(c.plan);
    f.result = std::move(c.result);
    f.used = c.used;
    f.attempts = std::move(c.attempts);
  } else {
    f.result = generate(model, *given, opt, &f.plan);
    f.used = *given;
    f.attempts.push_back({*given, "used", ""});
  }
  f.circle_sectors = model.circle_sectors;
  f.model = std::move(model);
  return f;
}

std::string list(const std::vector<int>& v) {
  std::string s;
  for (int x : v) s += (s.empty() ? "" : ", ") + std::to_string(x);
  return s;
}

SectorsTry summary_of(const FileRun& f, double wall_s) {
  return {f.circle_sectors, result_status(f.result), f.result.refined_run ? f.result.placed_quality.inverted : -1,
          f.result.refined_run ? f.result.refined_quality.min_scaled_jacobian : 0, wall_s, "", f.model.eight_sector_curves};
}

/// Whether b is better than a: ok first, then valid as placed (by construction), then the
/// higher refined minimum scaled Jacobian.
bool better(const SectorsTry& b, const SectorsTry& a) {
  if ((b.status == "ok") != (a.status == "ok")) return b.status == "ok";
  if ((b.placed_inverted == 0) != (a.placed_inverted == 0)) return b.placed_inverted == 0;
  return b.refined_min > a.refined_min;
}

/// The full circles (curve ids) beside the folds of r: of the axes that 8 sectors give four
/// planes, those with a circle on a curved surface that a block with a folded refined hex
/// has a face on, or a face on that surface's extension (a blind hole's tube under its floor).
/// Each block face along such a circle turns 90 degrees; 8 sectors halve that.
std::vector<int> circles_at_folds(const BRep& model, const Plan& plan, const GenerateResult& r) {
  std::set<int> at;  // curved surfaces of the folded blocks, or extended by their cuts
  const nlohmann::json& cuts = plan.classification.at("cuts");
  for (Index k : r.folded_blocks)
    for (int l : r.block_labels[k]) {
      int s = l;
      if (l >= kCutLabelBase) {
        const std::size_t c = static_cast<std::size_t>(l - kCutLabelBase);
        s = c < cuts.size() && cuts[c].value("kind", "") == "extension" ? cuts[c].value("surface", -1) : -1;
      }
      if (s >= 0 && s < static_cast<int>(model.surfaces.size()) && !model.surfaces[s].planar) at.insert(s);
    }
  BRep eight = model;
  eight.circle_sectors = 8;
  std::map<std::vector<int>, int> planes;  // per axis (its circles): planes with 8 sectors
  for (const BRep::AxialPlane& p : find_axial_planes(eight))
    if (p.arc_deg == 0 && !p.concave_half_turn) ++planes[p.curves];
  std::vector<int> out;
  for (const auto& [circles, n] : planes) {
    if (n != 4) continue;
    const bool beside = std::any_of(circles.begin(), circles.end(), [&](int c) {
      return at.count(model.curves[c].surfaces[0]) || at.count(model.curves[c].surfaces[1]);
    });
    if (beside) out.insert(out.end(), circles.begin(), circles.end());
  }
  return out;
}

}  // namespace

FileRun generate_file(const std::string& path, const classify::ClassifyOptions* given, const GenerateOptions& opt,
                      bool auto_sectors) {
  ModelOptions mo = opt.model;
  if (auto_sectors) mo.circle_sectors = 4, mo.eight_sector_curves.clear();
  detail::Stopwatch w4;
  FileRun first = run_on(read_model(path, mo), given, opt);
  first.sectors_tried.push_back(summary_of(first, detail::seconds_since(w4.wall0)));
  first.auto_sectors = auto_sectors;
  const GenerateResult& r = first.result;
  if (!auto_sectors || r.stop != Stop::none || !r.refined_run || r.folded_blocks.empty()) return first;
  mo.eight_sector_curves = circles_at_folds(first.model, first.plan, r);
  if (mo.eight_sector_curves.empty()) return first;
  detail::say(opt, "circle sectors: with 4, refined hexes of " + std::to_string(r.folded_blocks.size()) +
                       " blocks fold as placed, beside circles " + list(mo.eight_sector_curves) +
                       "; the model again with 8 sectors there (docs/models.md, \"Circles\")");
  detail::Stopwatch w8;
  std::optional<FileRun> second;
  std::string why;
  try {
    second = run_on(read_model(path, mo), given, opt);
  } catch (const Error& e) {
    why = e.what();
  }
  SectorsTry t8 = second ? summary_of(*second, detail::seconds_since(w8.wall0))
                         : SectorsTry{4, "error", -1, 0, detail::seconds_since(w8.wall0), why, {}};
  t8.eight_sector_curves = mo.eight_sector_curves;
  std::vector<SectorsTry> tried = first.sectors_tried;
  tried.push_back(t8);
  const bool take = second && better(t8, tried.front());
  detail::say(opt, "circle sectors: 8 there gives status " + t8.status +
                       (second ? ", " + std::to_string(t8.placed_inverted) + " hexes folded as placed, refined min " +
                                     std::to_string(t8.refined_min)
                               : " (" + why + ")") +
                       (take ? "; kept" : "; the first kept"));
  FileRun& kept = take ? *second : first;
  kept.sectors_tried = std::move(tried);
  kept.auto_sectors = true;
  return std::move(kept);
}

nlohmann::json sectors_report(const FileRun& f) {
  nlohmann::json tried = nlohmann::json::array();
  for (const SectorsTry& t : f.sectors_tried) {
    nlohmann::json j = {{"sectors", t.sectors},
                        {"eight_sector_circles", t.eight_sector_curves},
                        {"status", t.status},
                        {"wall_s", t.wall_s}};
    if (t.placed_inverted >= 0) j["placed_inverted"] = t.placed_inverted, j["refined_min_scaled_jacobian"] = t.refined_min;
    if (!t.error.empty()) j["error"] = t.error;
    tried.push_back(j);
  }
  return {{"circle_sectors", f.circle_sectors},
          {"eight_sector_circles", f.model.eight_sector_curves},
          {"circle_sectors_choice", f.auto_sectors ? "auto" : "explicit"},
          {"circle_sectors_tried", tried}};
}

}  // namespace funsheet::generate
