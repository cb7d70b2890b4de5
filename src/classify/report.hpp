#pragma once
// The classification as one JSON object (funsheet classify --json; embedded in the
// generator's report.json). Schema: README "Classification".
#include <nlohmann/json.hpp>
#include <string>

#include "classify/cycles.hpp"

namespace funsheet::classify {

enum class Solver { greedy, exact };

struct ClassifyOptions {
  Solver solver = Solver::greedy;
  Objective objective = Objective::changes;  // exact solver
  bool all = false;                          // exact solver: every optimal assignment
  Rules rules = Rules::paper;
};

struct Classification {
  ClassifyOptions options;
  CurveTypes initial, types;
  bool valid = false;             // every vertex matches the table
  GreedyResult greedy;            // solver greedy
  ExactResult exact;              // solver exact
  Decomposition decomposition;    // only when valid
};

/// Runs the chosen solver and, when the assignment is valid, the cycles/cuts/fun sheets.
Classification classify(const BRep& brep, const ClassifyOptions& options);

/// The JSON object; `trace` adds the greedy's steps.
nlohmann::json report_json(const BRep& brep, const Classification& c, bool trace);

/// The greedy's steps as text lines ("fix a (1,1,1,1): [a,b] 1->2 ... -> V4A; Vi = {...}"),
/// vertices and curves named by input point indices.
std::string trace_text(const BRep& brep, const Classification& c);

Objective parse_objective(const std::string& s);  // throws Error on an unknown name
Rules parse_rules(const std::string& s);
Solver parse_solver(const std::string& s);

}  // namespace funsheet::classify
