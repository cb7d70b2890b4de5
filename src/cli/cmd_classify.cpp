// funsheet classify MODEL: the paper's classification of curves and vertices (Sect. 3.1,
// 3.3), cycles, cuts and the fun sheets to insert.
#include <iostream>
#include <optional>

#include "classify/report.hpp"
#include "cli/command.hpp"
#include "cli/model_options.hpp"
#include "model/read_model.hpp"

namespace {
using namespace funsheet;

struct Args {
  std::string model, solver, objective = "changes", rules;  // solver, rules: "" = default chain
  std::string domain = "buildable";
  bool all = false, json = false, trace = false;
  ModelOptions model_options;
};

void run(const Args& a) {
  // Neither --solver nor --rules: the default chain (classify::default_chain), the first
  // link whose classification gives a buildable plan; either one alone: the other at its
  // own default (greedy, paper).
  const bool chain = a.solver.empty() && a.rules.empty();
  classify::ClassifyOptions o;
  o.solver = classify::parse_solver(a.solver.empty() ? "greedy" : a.solver);
  o.objective = classify::parse_objective(a.objective);
  o.rules = classify::parse_rules(a.rules.empty() ? "paper" : a.rules);
  o.all = a.all;
  o.domain = classify::parse_domain(a.domain);
  if (a.all && o.solver != classify::Solver::exact) throw Error("--all needs --solver exact");
  BRep b = read_model(a.model, a.model_options);
  std::vector<classify::ChainAttempt> attempts;
  classify::Classification c;
  if (!chain) {
    c = classify::classify(b, o);
    attempts.push_back({o, "used", ""});
  } else {
    // When no link gives a plan, the first link's (the paper's) classification is shown.
    std::optional<classify::Classification> first;
    classify::DecompositionMemo memo;
    for (classify::ClassifyOptions l : classify::default_chain()) {
      l.objective = o.objective;
      l.domain = o.domain;
      classify::Classification t = classify::classify(b, l, &memo);
      std::string why = classify::plan_problem(t);
      attempts.push_back({l, why.empty() ? "used" : "no_plan", why});
      if (!first) first = t;
      if (why.empty()) {
        c = std::move(t);
        break;
      }
    }
    if (attempts.back().outcome != "used") c = std::move(*first);
    o = c.options;
  }
  if (a.json) {
    nlohmann::json j = classify::report_json(b, c, a.trace);
    j["classification_choice"] = chain ? "default chain" : "explicit";
    j["classification_chain"] = classify::chain_json(attempts);
    j["solver_used"] = classify::solver_name(o.solver);
    j["rule_used"] = classify::rules_name(o.rules);
    std::cout << j.dump(2) << "\n";
  } else {
    if (chain) {
      std::cout << "classification: " << classify::chain_name(o) << " (default chain";
      for (const auto& t : attempts)
        if (t.outcome != "used") std::cout << "; " << classify::chain_name(t.options) << ": " << t.reason;
      std::cout << ")\n";
    }
    if (a.trace && o.solver == classify::Solver::greedy) std::cout << classify::trace_text(b, c);
    for (std::size_t v = 0; v < b.vertices.size(); ++v)
      std::cout << "vertex " << b.vertices[v].point << ": "
                << classify::describe_vertex(b, static_cast<int>(v), c.types, o.rules) << "\n";
    for (std::size_t k = 0; k < b.curves.size(); ++k)
      std::cout << "curve " << classify::curve_name(b, static_cast<int>(k)) << ": Type " << c.types[k]
                << (b.curves[k].convex ? " (convex, " : " (concave, ") << b.curves[k].dihedral_deg << " deg)\n";
    if (!c.valid) {
      if (o.solver == classify::Solver::greedy) {
        std::cout << "invalid: " << c.greedy.failure << "\n";
      } else {
        std::cout << (c.only_unbuildable ? "no buildable assignment (Type 3 only on concave curves; "
                                           "--domain table finds valid ones); conflicting vertices:"
                                         : "no valid assignment; conflicting vertices:");
        for (int v : c.exact.conflict) std::cout << " " << b.vertices[v].point;
        std::cout << "\n";
      }
    } else {
      std::cout << "valid, " << classify::count_changes(c.types, c.initial) << " curve(s) changed";
      if (o.solver == classify::Solver::exact) std::cout << ", cost " << c.exact.cost;
      std::cout << "\n";
      for (const auto& cy : c.decomposition.cycles) {
        std::cout << (cy.closed ? "closed" : "open") << " cycle";
        for (int v : cy.vertices) std::cout << " " << b.vertices[v].point;
        std::cout << "\n";
      }
      for (const auto& f : c.decomposition.fun_sheets) {
        std::cout << "fun sheet level " << f.level << ":";
        for (int s : f.surfaces) std::cout << " surface " << s;
        for (int k : f.cuts) std::cout << " cut " << k;
        std::cout << " side " << f.side << "\n";
      }
      for (const auto& p : c.decomposition.problems) std::cout << "problem: " << p << "\n";
      if (o.all) std::cout << c.exact.solutions.size() << " optimal assignment(s)\n";
    }
  }
  if (!c.valid) throw cli::Exit{1};
}

cli::Command reg{"classify", "Classify a model's curves and vertices (paper Sect. 3.1-3.3)",
                 [](CLI::App& app) {
                   auto a = std::make_shared<Args>();
                   app.add_option("model", a->model, "model file (OFF/OBJ/STL/PLY)")->required();
                   app.add_option("--solver", a->solver, "greedy (the paper's) or exact (Z3); with neither --solver nor --rules: the default chain greedy/paper, exact/paper, exact/derived, greedy/derived: the first that gives a plan");
                   app.add_option("--objective", a->objective, "exact: changes, angles or none");
                   app.add_flag("--all", a->all, "exact: list every optimal assignment");
                   app.add_option("--domain", a->domain, "exact: the types a curve may take: buildable (Type 1 or 2 on a convex curve, 2 or 3 on a concave one: what the generator builds; the default) or table (the paper's: Type 3 on convex curves too)");
                   app.add_option("--rules", a->rules, "vertex table: paper or derived");
                   app.add_flag("--json", a->json, "print one JSON object");
                   app.add_flag("--trace", a->trace, "print the greedy's steps");
                   cli::add_model_options(app, a->model_options);
                   app.callback([a] { run(*a); });
                 }};
}  // namespace
