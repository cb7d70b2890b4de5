// Step 1 (paper Sect. 3, item 2 and Sect. 3.1-3.3): the classification of curves and
// vertices, and from it the plan: the cut polygons to embed and the fun sheets S1, S2, S3.
#include <sstream>

#include "classify/classify.hpp"
#include "classify/report.hpp"
#include "generate/generate.hpp"
#include "generate/steps.hpp"
#include "model/brep.hpp"

namespace funsheet::generate {

Plan plan_from_classification(const BRep& model, const classify::Classification& c) {
  const std::string src = model.source.empty() ? std::string("model") : model.source;
  Plan plan;
  plan.classification = classify::report_json(model, c, false);
  if (std::string why = classify::plan_problem(c); !why.empty()) throw Error(src + ": " + why);
  const classify::Decomposition& d = c.decomposition;
  for (size_t k = 0; k < d.cuts.size(); ++k) {
    const classify::Cut& cut = d.cuts[k];
    for (size_t i = 0; i < cut.polygons.size(); ++i)
      plan.cuts.push_back({cut.polygons[i], static_cast<int>(k),
                           cut.polygon_normals.empty() ? cut.normal : cut.polygon_normals[i], cut.faces_of});
  }
  for (size_t i = 0; i < d.fun_sheets.size(); ++i) {
    const classify::FunSheet& f = d.fun_sheets[i];
    FunSheetSpec s;
    s.level = f.level;
    s.surfaces = f.surfaces;
    int side = f.side == "-" ? -1 : 1;
    if (f.side == "inside") side = -1;  // a surface's extension: continued on its "-" side
    else if (f.side != "+" && f.side != "-")
      throw Error(src + ": fun sheet " + std::to_string(i) + " has an unknown side '" + f.side + "'");
    for (int k : f.cuts) s.cuts.push_back({k, side});
    std::ostringstream nm;
    nm << (f.level == 0 ? std::string("axial") : "L" + std::to_string(f.level)) << "#" << i << "{";
    for (size_t j = 0; j < f.surfaces.size(); ++j) nm << (j ? "," : "") << "s" << f.surfaces[j];
    for (size_t j = 0; j < f.cuts.size(); ++j) nm << ((j || !f.surfaces.empty()) ? "," : "") << "cut" << f.cuts[j];
    nm << "}" << (f.side == "inside" ? "" : f.side);
    s.name = nm.str();
    for (int k : f.cuts)
      if (!d.cuts[k].reason.empty()) s.reason = d.cuts[k].reason;
    plan.sheets.push_back(std::move(s));
  }
  return plan;
}

GenerateResult generate(const BRep& model, const classify::ClassifyOptions& copt, const GenerateOptions& opt,
                        Plan* plan_out) {
  detail::Stopwatch t0;
  classify::Classification c = classify::classify(model, copt);
  Plan plan = plan_from_classification(model, c);
  const double tc = detail::seconds_since(t0.wall0), cc = detail::cpu_seconds() - t0.cpu0;
  detail::say(opt, "step 1: classified; " + std::to_string(plan.cuts.size()) + " cut polygons, " +
                       std::to_string(plan.sheets.size()) + " fun sheets to insert");
  GenerateResult r = generate_from_plan(model, plan, opt);
  r.timings_s.insert(r.timings_s.begin(), {"classify", tc});
  r.timings_cpu_s.insert(r.timings_cpu_s.begin(), {"classify", cc});
  if (plan_out) *plan_out = std::move(plan);
  return r;
}

}  // namespace funsheet::generate
