// The default classification chain of `generate` (generate.hpp, docs/classification-default.md):
// the paper's greedy with the paper's table (Sect. 3.3), then the exact solver with the
// paper's table, then the exact solver with the derived table, then the greedy with the
// derived table (classify::default_chain); each link runs steps 1-5 and the block smoothing,
// the first whose blocks are ok (block_status) is used, and step 6 refines its blocks once.
#include "classify/report.hpp"
#include "generate/generate.hpp"
#include "generate/steps.hpp"
#include "model/brep.hpp"

#include <algorithm>
#include <optional>

namespace funsheet::generate {

namespace {

/// A link that ran steps 2-5 and was not ok: its curve types and how it ended.
struct Tried {
  classify::CurveTypes types;
  std::string name, outcome, reason;
};

/// "; " between the links' reasons, for the final error.
void add_reason(std::string& all, const std::string& name, const std::string& why) {
  all += (all.empty() ? "" : "; ") + name + ": " + why;
}

/// No link is ok: the fallback is used (and refined once), and every attempt is listed as it
/// went, the one used marked so.
ChainResult use_fallback(ChainResult fallback, std::vector<classify::ChainAttempt> attempts, const BRep& model,
                         const GenerateOptions& opt) {
  refine_blocks(model, opt, fallback.result);
  fallback.attempts = std::move(attempts);
  for (classify::ChainAttempt& a : fallback.attempts)
    if (a.options.solver == fallback.used.solver && a.options.rules == fallback.used.rules) {
      a.reason = a.reason + "; used, since no link gives status ok";
      a.outcome = "used";
    }
  return fallback;
}

}  // namespace

ChainResult generate_with_chain(const BRep& model, const GenerateOptions& opt) {
  const std::string src = model.source.empty() ? std::string("model") : model.source;
  ChainResult out;
  std::optional<ChainResult> fallback;  // the first link that wrote blocks, or that stopped
  std::string no_plan;                  // every link's step 1 problem or error, for the final error
  std::vector<Tried> tried;
  classify::DecompositionMemo memo;  // the links' decompositions, by curve types
  for (const classify::ClassifyOptions& o : classify::default_chain()) {
    const std::string name = classify::chain_name(o);
    classify::ChainAttempt attempt{o, "", ""};
    detail::say(opt, "step 1: classification " + name + " (default chain)");
    detail::Stopwatch t0;
    classify::Classification c = classify::classify(model, o, &memo);
    if (std::string why = classify::plan_problem(c); !why.empty()) {
      out.attempts.push_back({o, "no_plan", why});
      add_reason(no_plan, name, why);
      detail::say(opt, "step 1: " + name + " gives no plan (" + why + "); next in the chain");
      continue;
    }
    // The same curve types as an earlier link's give the same cuts and sheets (the vertex
    // table only judges them), so the same steps 2-5: that link's outcome, not a second run.
    if (auto same = std::find_if(tried.begin(), tried.end(), [&](const Tried& t) { return t.types == c.types; });
        same != tried.end()) {
      out.attempts.push_back({o, same->outcome, "the same curve types as " + same->name + " (" + same->reason + ")"});
      if (same->outcome == "error") add_reason(no_plan, name, out.attempts.back().reason);
      detail::say(opt, "step 1: " + name + " gives the curve types of " + same->name + "; next in the chain");
      continue;
    }
    Plan plan = plan_from_classification(model, c);  // cannot throw now: plan_problem is empty
    const double tc = detail::seconds_since(t0.wall0), cc = detail::cpu_seconds() - t0.cpu0;
    detail::say(opt, "step 1: classified (" + name + "); " + std::to_string(plan.cuts.size()) +
                         " cut polygons, " + std::to_string(plan.sheets.size()) + " fun sheets to insert");
    GenerateResult r;
    try {
      r = generate_blocks(model, plan, opt);
    } catch (const Error& e) {
      // Steps 2-5 refused this link's plan (e.g. its cuts make an invalid PLC): the next.
      out.attempts.push_back({o, "error", e.what()});
      tried.push_back({c.types, name, "error", e.what()});
      add_reason(no_plan, name, e.what());
      detail::say(opt, "steps 2-5: " + name + " fails (" + std::string(e.what()) + "); next in the chain");
      continue;
    }
    r.timings_s.insert(r.timings_s.begin(), {"classify", tc});
    r.timings_cpu_s.insert(r.timings_cpu_s.begin(), {"classify", cc});
    const Status blocks = block_status(r);
    if (blocks == Status::ok) {
      attempt.outcome = "used";
      out.attempts.push_back(attempt);
      out.used = o;
      out.plan = std::move(plan);
      out.result = std::move(r);
      refine_blocks(model, opt, out.result);
      return out;
    }
    const std::string status = to_string(blocks);
    attempt.outcome = status;
    attempt.reason = !r.failure.empty() ? r.failure : "status " + status;
    out.attempts.push_back(attempt);
    tried.push_back({c.types, name, attempt.outcome, attempt.reason});
    detail::say(opt, "step 1: " + name + "'s blocks have status " + status + "; next in the chain");
    // Among links that are not ok, one that wrote blocks beats one whose pipeline stopped.
    if (!fallback || (fallback->result.stop != Stop::none && r.stop == Stop::none)) {
      fallback = ChainResult{};
      fallback->used = o;
      fallback->plan = std::move(plan);
      fallback->result = std::move(r);
    }
  }
  if (!fallback)
    throw Error(src + ": no link of the default classification chain gives blocks (" + no_plan +
                "); see docs/classification-default.md");
  return use_fallback(std::move(*fallback), std::move(out.attempts), model, opt);
}

nlohmann::json chain_report(const std::vector<classify::ChainAttempt>& attempts, const classify::ClassifyOptions& used,
                            bool default_chain) {
  return {{"classification_choice", default_chain ? "default chain" : "explicit"},
          {"classification_chain", classify::chain_json(attempts)},
          {"solver_used", classify::solver_name(used.solver)},
          {"rule_used", classify::rules_name(used.rules)}};
}

}  // namespace funsheet::generate
