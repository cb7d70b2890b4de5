#pragma once
// The paper's classification of curves and vertices (Sect. 3.1, 3.3): initial types, vertex
// validity, the paper's greedy and an exact solver (Z3).
#include <string>
#include <vector>

#include "classify/types.hpp"
#include "model/brep.hpp"

namespace funsheet::classify {

/// One curve type per BRep curve (1, 2 or 3).
using CurveTypes = std::vector<int>;

/// Sect. 3.3 step 1: Type 1 if convex, Type 3 if concave.
CurveTypes initial_types(const BRep& brep);

/// Types a curve may take: {1, 2, 3} for a convex curve; {2, 3} for a concave one (one
/// hexahedron cannot fill a reflex dihedral angle, its corner angles are < 180 degrees).
std::vector<int> allowed_types(const BRep& brep, int curve);

/// The types a curve may take when the assignment must be buildable by the generator:
/// {1, 2} for a convex curve, {2, 3} for a concave one. Type 3 asks for the curve's two
/// surfaces to be continued into the solid (extension cuts, level 2 sheets, Sect. 3.2); at a
/// convex curve the surfaces' continuations leave the solid at once (its dihedral angle is
/// below 180 degrees), so a Type 3 convex curve has no cut (classify/cycles.cpp: "the
/// surface's plane does not enter the solid").
std::vector<int> buildable_types(const BRep& brep, int curve);

/// The set of types a solver searches: `table` is the paper's (allowed_types), `buildable`
/// only what the generator can build (buildable_types; the exact solver's default).
enum class Domain { table, buildable };
std::vector<int> curve_domain(const BRep& brep, int curve, Domain domain);
const char* domain_name(Domain d);
Domain parse_domain(const std::string& name);  // "table" | "buildable"; Error otherwise

/// Whether every curve's type lies in `domain`.
bool in_domain(const BRep& brep, const CurveTypes& types, Domain domain);

/// The types of a vertex's curves, in the vertex's cyclic order.
std::vector<int> vertex_pattern(const BRep& brep, int vertex, const CurveTypes& types);

/// The vertex type matched by `vertex` under `types`, or nullptr (invalid vertex).
const VertexType* vertex_type(const BRep& brep, int vertex, const CurveTypes& types, Rules rules);

/// Vertices (BRep ids) not matching any type of the table.
std::vector<int> invalid_vertices(const BRep& brep, const CurveTypes& types, Rules rules);

/// Geometric cost of a curve with t hexahedra around it: |dihedral / t - 90| degrees (the
/// deviation of the hexahedra's corner angle at the curve from a right angle), rounded to
/// 0.001 degree so that equal geometries compare equal.
long angle_cost_milli(const BRep& brep, int curve, int t);

enum class Objective {
  none,     // any valid assignment (with --all: every valid assignment)
  changes,  // fewest curves whose type differs from initial_types
  angles,   // least sum over curves of angle_cost (degrees)
};
/// The objective's value of an assignment (changes: a count; angles: degrees).
double objective_cost(const BRep& brep, const CurveTypes& types, Objective objective);

/// One step of the greedy: the vertex fixed and the curve types changed.
struct GreedyStep {
  struct Change {
    int curve, from, to;
  };
  int vertex = -1;                 // BRep vertex id
  std::vector<int> before;         // its pattern before the step
  std::vector<Change> changes;     // sorted by curve (ends' input indices)
  std::string type;                // the type it matches afterwards
  int newly_invalid = 0;           // valid vertices this step made invalid
  std::vector<int> queue;          // the invalid-vertex list afterwards (the paper's Vi)
};

struct GreedyResult {
  CurveTypes types;
  std::vector<int> initial_queue;  // Vi after step 2 (the paper's first list)
  std::vector<GreedyStep> trace;
  bool ended = false;              // all vertices valid
  std::string failure;             // why it stopped, when !ended
};

/// The paper's greedy (Sect. 3.3 steps 1-3), made deterministic:
///  - Vi starts as the invalid vertices in input-point order;
///  - the vertex fixed next is the front of Vi; after a fix, the other ends of the changed
///    curves that are now invalid move to the front of Vi (in the order of those curves),
///    so the greedy follows the constraints it has just propagated (this reproduces the
///    paper's lists Vi = {b, d, c, e} and {a, e} on Fig. 15);
///  - a vertex is fixed by re-typing some of its curves (within allowed_types) so that it
///    matches the table; among all such fixes it takes the one with, in this order:
///    (1) fewest curves changed, (2) fewest valid vertices made invalid, (3) least angle
///    cost of the changed curves, (4) the lexicographically smallest list of changed curves
///    (each named by its ends' input indices, then its new type);
///  - it stops with a failure when a vertex has no fix, when an assignment repeats (a loop),
///    or after 10 * (curves + vertices) steps.
GreedyResult solve_greedy(const BRep& brep, Rules rules);

struct ExactResult {
  bool satisfiable = false;
  CurveTypes types;                        // one optimal assignment
  double cost = 0;                         // its objective value
  std::vector<CurveTypes> solutions;       // with all: every optimal assignment
  bool truncated = false;                  // more than max_solutions optimal assignments
  std::vector<int> conflict;               // unsatisfiable: a minimal set of conflicting vertices
};

/// The "global topology constraint satisfaction system" (Sect. 3 step 2), solved exactly
/// with Z3: one integer per curve in curve_domain(domain), one disjunction per vertex (its table's
/// patterns, every rotation/reflection); minimises the objective (Z3 Optimize). With
/// `all`, enumerates every assignment of optimal cost (at most max_solutions). When no
/// assignment exists, `conflict` is a minimal unsatisfiable set of vertex constraints
/// (Z3's unsat core over per-vertex assumptions, then shrunk one vertex at a time).
ExactResult solve_exact(const BRep& brep, Rules rules, Objective objective, bool all = false,
                        Domain domain = Domain::buildable, int max_solutions = 1000);

/// Curves whose type differs between two assignments.
int count_changes(const CurveTypes& a, const CurveTypes& b);

/// "V4A", "V3(1,1,3)" or "invalid (1,1,1,1)".
std::string describe_vertex(const BRep& brep, int vertex, const CurveTypes& types, Rules rules);

/// Name of a curve by its ends' input indices: "[0,1]" (closed curves: "[p]" of its first point).
std::string curve_name(const BRep& brep, int curve);

}  // namespace funsheet::classify
