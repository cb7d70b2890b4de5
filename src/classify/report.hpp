#pragma once
// The classification as one JSON object (funsheet classify --json; embedded in the
// generator's report.json). Schema: docs/classification.md.
#include <nlohmann/json.hpp>
#include <map>
#include <string>

#include "classify/cycles.hpp"

namespace funsheet::classify {

enum class Solver { greedy, exact };

struct ClassifyOptions {
  Solver solver = Solver::greedy;
  Objective objective = Objective::changes;  // exact solver
  bool all = false;                          // exact solver: every optimal assignment
  Rules rules = Rules::paper;
  Domain domain = Domain::buildable;         // exact solver: the types it searches
};

struct Classification {
  ClassifyOptions options;
  CurveTypes initial, types;
  bool valid = false;             // every vertex matches the table
  GreedyResult greedy;            // solver greedy
  ExactResult exact;              // solver exact
  Decomposition decomposition;    // only when valid
  bool only_unbuildable = false;  // exact, buildable domain: none, but the table domain has one
};

/// The decompositions already computed, by curve types: a decomposition follows from the types
/// alone (the vertex table only judges them), so the links of the default chain that give one
/// assignment share it (trimesh's featuretype: 13 s each).
using DecompositionMemo = std::map<CurveTypes, Decomposition>;

/// Runs the chosen solver and, when the assignment is valid, the cycles/cuts/fun sheets.
Classification classify(const BRep& brep, const ClassifyOptions& options, DecompositionMemo* memo = nullptr);

/// The classification with the given types (the solver's part done): valid when every
/// vertex matches the table; then the cycles, cuts and fun sheets (decompose) and the closure
/// of Sect. 3.3 step 4. `classify` runs a solver and then this.
Classification classification_of(const BRep& brep, const CurveTypes& types, const ClassifyOptions& options,
                                 DecompositionMemo* memo = nullptr);

/// The JSON object; `trace` adds the greedy's steps.
nlohmann::json report_json(const BRep& brep, const Classification& c, bool trace);

/// The greedy's steps as text lines ("fix a (1,1,1,1): [a,b] 1->2 ... -> V4A; Vi = {...}"),
/// vertices and curves named by input point indices.
std::string trace_text(const BRep& brep, const Classification& c);

/// Why a classification gives no buildable plan (the checks of the generator's step 1,
/// generate::plan_from_classification): "" when it does, else one line, "classification
/// failed: ..." (invalid vertices left, with the greedy's reason, or a decomposition
/// problem) or "cut K: ..." (a cut's problem), the first one found.
std::string plan_problem(const Classification& c);

/// The default chain (docs/classification-default.md), used by `classify` and `generate`
/// when neither --solver nor --rules is given: the paper's greedy with the paper's table,
/// then the exact solver (Z3) with the paper's table, then the exact solver with the
/// derived table, then the greedy with the derived table (house_corner: the exact solver's
/// fewest-changes assignment under the derived table asks a convex curve's surface to be
/// extended into the solid, where the greedy's does not). The first whose classification
/// gives a buildable plan is taken.
std::vector<ClassifyOptions> default_chain();

/// "greedy/paper", "exact/derived", ...
std::string chain_name(const ClassifyOptions& o);
const char* solver_name(Solver s);
const char* rules_name(Rules r);

/// One link of the chain as tried: its options, whether it was used, and why not.
struct ChainAttempt {
  ClassifyOptions options;
  std::string outcome;  // "used", "no_plan" (plan_problem), or a later stage's refusal
  std::string reason;   // empty for "used"
};
/// report.json's "classification_chain": [{solver, rules, outcome, reason}].
nlohmann::json chain_json(const std::vector<ChainAttempt>& attempts);

Objective parse_objective(const std::string& s);  // throws Error on an unknown name
Rules parse_rules(const std::string& s);
Solver parse_solver(const std::string& s);

}  // namespace funsheet::classify
